// adem validate: the named validation cases (validation/cases.cpp): a table on stdout, JSON + Markdown (and the
// depositions' costs) in --out, a non-zero exit when any check fails; before a long run, its estimate.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/scene/config.hpp"
#include "validation/estimate.hpp"
#include "validation/runner.hpp"
#include "workflow/heartbeat.hpp"

namespace adem::cli {

namespace {

struct ValidateOptions {
  bool quick = false;
  std::string only;
  std::string out;
  bool list = false;
  std::string costs = (std::filesystem::path(default_plans_dir()) / "costs.json").string();
  std::string record_costs;
};

void run_validate(const ValidateOptions& o) {
  if (o.list) {
    for (const auto& c : validation::cases())
      std::printf("%-26s %s%s\n", c.name.c_str(), c.description.c_str(), c.quick ? "" : " (full only)");
    return;
  }
  const auto chosen = validation::select(o.quick, o.only);
  // Every cost record is read before anything runs: a file that is not one is an error line, not a late surprise.
  const workflow::CostRecord known = workflow::read_costs(o.costs);
  if (!o.record_costs.empty()) workflow::read_costs(o.record_costs);
  if (!o.out.empty()) workflow::read_costs(std::filesystem::path(o.out) / "costs.json");
  const validation::RunEstimate e = validation::estimate(chosen, o.quick, known);
  if (validation::worth_saying(e)) std::fprintf(stderr, "%s\n", validation::describe(e).c_str());

  // Without --quick, a line on stderr as each case starts and ends, as each deposition ends and every minute while
  // a case runs (the deposition cases take minutes each). In both modes each deposition's cost is recorded as it
  // ends (OUT/costs.json, --record-costs), so an interrupted run keeps what it measured.
  std::optional<workflow::Heartbeat> heartbeat;
  std::string current;
  const auto progress = [&](const std::string& name, const validation::CaseResult* r, std::size_t k, std::size_t n) {
    current = name;
    if (o.quick) return;
    if (r == nullptr) {
      std::fprintf(stderr, "[%zu/%zu] %s ...\n", k, n, name.c_str());
      heartbeat.emplace(std::chrono::minutes(1), [name](double elapsed_s) {
        std::fprintf(stderr, "    running: %s (%.0f min)\n", name.c_str(), elapsed_s / 60.0);
      });
      return;
    }
    heartbeat.reset();
    std::size_t passed = 0;
    for (const auto& c : r->checks)
      if (c.ok()) ++passed;
    std::fprintf(stderr, "[%zu/%zu] %s: %zu of %zu checks pass (%.1f s)\n", k, n, name.c_str(), passed,
                 r->checks.size(), r->seconds);
  };
  const auto deposited = [&](const scene::SceneConfig& cfg, double wall_s) {
    if (!o.out.empty()) validation::record_deposition(current, cfg, wall_s, std::filesystem::path(o.out) / "costs.json");
    if (!o.record_costs.empty()) validation::record_deposition(current, cfg, wall_s, o.record_costs);
    if (o.quick) return;
    std::fprintf(stderr, "    deposition done: r_p = %.3g um, U0 = %.3g m/s, Ad = %.3g, N = %lld, seed %lld (%.0f s)\n",
                 cfg.particle.radius * 1e6, cfg.deposition.velocity, scene::adhesion_parameter(cfg),
                 static_cast<long long>(cfg.deposition.count), static_cast<long long>(cfg.run.seed), wall_s);
  };
  if (!o.out.empty()) std::filesystem::create_directories(o.out);
  const auto results = validation::run(o.quick, o.only, progress, deposited);
  std::cout << validation::table(results);
  const validation::Tally t = validation::tally(results);
  if (t.known + t.unexpected > 0)
    std::cout << "known differences from the paper (not failures while within their reference):\n"
              << validation::known_list(results);
  if (!o.out.empty()) validation::write_reports(results, o.quick, o.out);
  std::printf("%zu passed, %zu failed  (%zu cases, %.1f s)%s%s\n", t.checks - t.failed, t.failed, results.size(),
              t.seconds,
              t.known > 0 ? ("; " + std::to_string(t.known) + " of the passed are known differences").c_str() : "",
              o.out.empty() ? "" : ("; reports in " + o.out + "/validation.{json,md}").c_str());
  if (t.failed > 0)
    throw std::runtime_error("validation failed: " + std::to_string(t.failed) + " of " + std::to_string(t.checks) +
                             " checks");
}

void register_validate(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* c = app.add_subcommand("validate", "Run the validation cases: table, JSON and Markdown report");
  c->add_flag("--quick", o->quick, "The reduced set that runs in CI");
  c->add_option("--case", o->only, "Run one case (see --list)");
  c->add_option("--out", o->out, "Directory for validation.json and validation.md");
  c->add_flag("--list", o->list, "List the cases");
  c->add_option("--costs", o->costs, "Cost record the estimate is read from")->capture_default_str();
  c->add_option("--record-costs", o->record_costs,
                "Also add the wall times of the depositions to this cost record (e.g. validation/plans/costs.json)");
  c->callback([o] { run_validate(*o); });
}

const Registration registration(40, "validate", register_validate);

}  // namespace

}  // namespace adem::cli
