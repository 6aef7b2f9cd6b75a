// adem figure NAME|all [--quick] [--min-ad X] --out DIR: the paper's figures and tables (figures/figures.hpp).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/error.hpp"
#include "figures/figures.hpp"

namespace adem::cli {

namespace {

struct FigureOptions {
  figures::Options run;
  std::string out;
  std::string plans = default_plans_dir();
  bool list = false;
  int jobs = 0;
};

void run_figure(FigureOptions& o) {
  if (o.list || o.run.name.empty()) {
    for (const auto& f : figures::list()) std::printf("%-16s %s\n", f.name, f.what);
    if (!o.list) throw InputError("", "a figure name is required: one of the names above, or all");
    return;
  }
  o.run.out = o.out;
  o.run.plans = o.plans;
  o.run.jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  figures::make(o.run);
}

void register_figure(CLI::App& app) {
  auto o = std::make_shared<FigureOptions>();
  CLI::App* c = app.add_subcommand("figure", "Reproduce the paper's figures and tables (data CSV + PNG)");
  c->add_option("NAME", o->run.name, "Figure name (see --list) or all");
  c->add_option("--out", o->out, "Results folder: one subfolder per figure, runs/ for the depositions");
  c->add_flag("--quick", o->run.quick, "The plans' reduced variants (minutes instead of hours)");
  c->add_option("--plans", o->plans, "Folder of the sweep plans (default: the source tree's validation/plans)");
  c->add_option("--jobs", o->jobs, "Depositions run at once (0 = one per core)");
  c->add_option("--min-ad", o->run.min_ad, "Leave out the cases below this Ad (partial figures; default 0: all)");
  c->add_option("--profile", o->run.profile,
                "Profile of the paper's readings the plans run under (default: the plans' paper-profile.toml; a file, "
                "or none: the built-in defaults, DESIGN's literal reading)");
  c->add_option("--set", o->run.sets, "key=value set in every case over the plans' keys (repeatable)");
  c->add_flag("--list", o->list, "List the figures");
  c->callback([o] { run_figure(*o); });
}

const Registration registration(45, "figure", register_figure);

}  // namespace

}  // namespace adem::cli
