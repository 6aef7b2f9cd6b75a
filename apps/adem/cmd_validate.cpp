// adem validate: the named validation cases (validation/cases.cpp): a table on stdout, JSON + Markdown in --out,
// a non-zero exit when any check fails.
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "validation/runner.hpp"

namespace adem::cli {

namespace {

struct ValidateOptions {
  bool quick = false;
  std::string only;
  std::string out;
  bool list = false;
};

void run_validate(const ValidateOptions& o) {
  if (o.list) {
    for (const auto& c : validation::cases())
      std::printf("%-26s %s%s\n", c.name.c_str(), c.description.c_str(), c.quick ? "" : " (full only)");
    return;
  }
  // Without --quick, a line on stderr as each case starts and ends: the deposition cases take minutes each (the
  // quick set, a fraction of a second in all, prints only its table).
  const auto progress = [](const std::string& name, const validation::CaseResult* r, std::size_t k, std::size_t n) {
    if (r == nullptr) {
      std::fprintf(stderr, "[%zu/%zu] %s ...\n", k, n, name.c_str());
    } else {
      std::size_t passed = 0;
      for (const auto& c : r->checks) passed += c.pass ? 1 : 0;
      std::fprintf(stderr, "[%zu/%zu] %s: %zu of %zu checks pass (%.1f s)\n", k, n, name.c_str(), passed,
                   r->checks.size(), r->seconds);
    }
  };
  const auto results = validation::run(o.quick, o.only, o.quick ? validation::Progress{} : progress);
  std::cout << validation::table(results);
  std::size_t checks = 0, failed = 0;
  double seconds = 0.0;
  for (const auto& r : results) {
    seconds += r.seconds;
    for (const auto& c : r.checks) {
      ++checks;
      failed += c.pass ? 0 : 1;
    }
  }
  if (!o.out.empty()) validation::write_reports(results, o.quick, o.out);
  std::printf("%zu passed, %zu failed  (%zu cases, %.1f s)%s\n", checks - failed, failed, results.size(), seconds,
              o.out.empty() ? "" : ("; reports in " + o.out + "/validation.{json,md}").c_str());
  if (failed > 0) throw std::runtime_error("validation failed: " + std::to_string(failed) + " of " +
                                           std::to_string(checks) + " checks");
}

void register_validate(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* c = app.add_subcommand("validate", "Run the validation cases: table, JSON and Markdown report");
  c->add_flag("--quick", o->quick, "The reduced set that runs in CI");
  c->add_option("--case", o->only, "Run one case (see --list)");
  c->add_option("--out", o->out, "Directory for validation.json and validation.md");
  c->add_flag("--list", o->list, "List the cases");
  c->callback([o] { run_validate(*o); });
}

const Registration registration(40, "validate", register_validate);

}  // namespace

}  // namespace adem::cli
