// adem deposit: the paper's deposition scene → packing.h5 (+ .xdmf) and summary.json.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "adem_version.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/input_file.hpp"
#include "dem/scene/deposition.hpp"
#include "dem/scene/packing_file.hpp"
#include "workflow/run_summary.hpp"

namespace adem::cli {

namespace {

namespace fs = std::filesystem;

struct DepositOptions {
  std::string config;
  std::vector<std::string> sets;
  std::string out;
  bool dry_run = false;
  bool list_keys = false;
  bool resume = false;
  bool force = false;
  bool quiet = false;
  double until = 0.0;  // 0 = no stop before the packing is at rest (or run.max_time)
  double log_interval = 60.0;  // stderr not a terminal: a progress line every this many wall seconds (0 = none)
};

scene::SceneConfig build_config(const DepositOptions& o) {
  scene::SceneConfig cfg;
  if (!o.config.empty()) {
    io::require_file("config", o.config, "the scene file");
    scene::load_toml(cfg, o.config);
  }
  for (const auto& s : o.sets) scene::apply_override(cfg, s);
  scene::resolve(cfg);
  return cfg;
}

void run_deposit(const DepositOptions& o) {
  if (o.list_keys) {
    for (const auto& [k, help] : scene::key_descriptions()) std::printf("%-34s %s\n", k.c_str(), help.c_str());
    return;
  }
  const scene::SceneConfig cfg = build_config(o);
  if (o.dry_run) {
    std::cout << scene::to_toml(cfg);
    return;
  }
  if (o.out.empty()) throw InputError("out", "is required (the output directory)");
  if (!(std::isfinite(o.until) && o.until >= 0.0))
    throw InputError("until", "must be a simulated time >= 0 s (0 = run to the end)");
  if (!(std::isfinite(o.log_interval) && o.log_interval >= 0.0))
    throw InputError("log-interval", "must be a wall time >= 0 s (0 = no progress lines)");
  const fs::path dir = o.out;
  const fs::path ckpt = dir / "checkpoint.bin";
  // A finished run is not overwritten by accident: its summary.json marks it (a folder with only a checkpoint or a
  // case.toml is a run in progress, which --resume continues and a sweep fills).
  if (!o.resume && !o.force && fs::exists(dir / "summary.json"))
    throw InputError("out", dir.string() + " holds a finished run (summary.json); --force replaces it");

  scene::Deposition dep(cfg);  // validates the time step before anything is written
  if (o.resume) {
    if (!fs::exists(ckpt)) throw InputError("resume", "no checkpoint in " + dir.string() + " to resume from");
    dep.load(ckpt);
  }
  if (o.until > 0.0) dep.stop_at(o.until);
  const double du = scene::gravity_velocity_increment(cfg.deposition);
  if (!o.quiet && du > scene::paper_velocity_increment_max)
    std::fprintf(stderr,
                 "adem: note: falling H = %.3g m raises the impact speed by dU = %.1f %% over U0 (the paper keeps dU < "
                 "4 %%; deposition.release_height <= %.3g m would)\n",
                 cfg.deposition.release_height, 100.0 * du,
                 scene::release_height_for_increment(cfg.deposition.velocity, cfg.deposition.gravity,
                                                        scene::paper_velocity_increment_max));
  fs::create_directories(dir);
  const bool tty = !o.quiet && ::isatty(STDERR_FILENO);
  // A log (batch job, redirected stderr) gets a plain line now and then instead of the rewritten one.
  const bool log = !o.quiet && !tty && o.log_interval > 0.0;
  const auto wall0 = std::chrono::steady_clock::now();
  double last_log = 0.0;
  constexpr double first_log = 10.0;  // s
  auto progress = [&](const scene::Progress& p) {
    if (!tty && !log) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (log) {
      // The first line early (after at most 10 s), so a long job does not start silently; then every interval.
      const double interval = last_log == 0.0 ? std::min(first_log, o.log_interval) : o.log_interval;
      if (wall - last_log < interval) return;
      last_log = wall;
      std::fprintf(stderr, "adem: progress: released %lld/%lld  t = %.6g s  active %lld  asleep %lld  wall %.0f s\n",
                   static_cast<long long>(p.released), static_cast<long long>(p.total), p.time,
                   static_cast<long long>(p.active), static_cast<long long>(p.sleeping), wall);
      return;
    }
    const double rate = wall > 0 ? static_cast<double>(p.released) / wall : 0.0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.released) / rate : 0.0;
    std::fprintf(stderr, "\r  released %lld/%lld  t = %.4g s  active %lld  asleep %lld  %.0f/s  ETA %.0f s   ",
                 static_cast<long long>(p.released), static_cast<long long>(p.total), p.time,
                 static_cast<long long>(p.active), static_cast<long long>(p.sleeping), rate, eta);
  };
  auto checkpoint = [&](const scene::Deposition& d) { d.save(ckpt); };
  bool converged = false;
  try {
    converged = dep.run(progress, checkpoint);
  } catch (...) {
    if (tty) std::fprintf(stderr, "\n");
    throw;  // a blow-up leaves no packing behind (the last checkpoint, if any, stays for diagnosis)
  }
  if (tty) std::fprintf(stderr, "\r%*s\r", 100, "");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  scene::write_packing(dir / "packing.h5", dep, {ADEM_VERSION, ADEM_GIT_REVISION});
  const nlohmann::json summary = workflow::run_summary(dep, wall, {ADEM_VERSION, ADEM_GIT_REVISION});
  io::write_text_atomically(dir / "summary.json", summary.dump(2) + "\n");
  std::error_code ec;
  fs::remove(ckpt, ec);
  if (!o.quiet) workflow::print_run_summary(summary, dir);
  if (!converged && dep.stopped_by() == scene::Deposition::Stop::stop_time)
    std::fprintf(stderr, "adem: note: stopped at --until %g s before the packing came to rest\n", o.until);
  else if (!converged)
    throw IncompleteRun("run.max_time = " + check::format_value(cfg.run.max_time) + " s reached with " +
                        std::to_string(dep.released()) + " of " + std::to_string(cfg.deposition.count) +
                        " particles released, not at rest (" + dir.string() +
                        " holds the packing so far, converged: false)");
}

void register_deposit(CLI::App& app) {
  auto o = std::make_shared<DepositOptions>();
  CLI::App* c = app.add_subcommand("deposit", "Deposit N adhesive spheres one after another (the paper's packings)");
  c->add_option("--config", o->config, "TOML scene file (keys: adem deposit --list-keys)");
  c->add_option("--set", o->sets, "Override one key: --set deposition.velocity=2 (repeatable)");
  c->add_option("--out", o->out, "Output directory: packing.h5, packing.xdmf, summary.json");
  c->add_flag("--dry-run", o->dry_run, "Print the resolved scene (TOML) and exit");
  c->add_flag("--list-keys", o->list_keys, "List every scene key with its meaning");
  c->add_flag("--resume", o->resume, "Continue from OUT/checkpoint.bin (written with run.checkpoint_interval)");
  c->add_flag("--force", o->force, "Replace a finished run in OUT (without it, a folder with a summary.json is refused)");
  c->add_flag("--quiet", o->quiet, "No progress line and no summary on the terminal");
  c->add_option("--log-interval", o->log_interval,
                "When stderr is not a terminal: a progress line every S wall seconds (default 60, the first after at "
                "most 10 s; 0 = none)");
  c->add_option("--until", o->until,
                "Stop once the simulated time passes T [s], at rest or not (e.g. to take a resumed run to a moment)");
  c->callback([o] { run_deposit(*o); });
}

const Registration registration(10, "deposit", register_deposit);

}  // namespace

}  // namespace adem::cli
