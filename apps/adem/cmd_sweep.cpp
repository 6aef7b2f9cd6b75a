// adem sweep: run the cases of a plan (validation/sweep.hpp), one `adem deposit` process per case.
//
// Parallelism, all through existing engines (no home-made protocol):
//   - local: --jobs K cases at once (default: one per core);
//   - MPI: under `mpirun -n K adem sweep ...` every rank reads its rank and size from the launcher's environment
//     (OpenMPI OMPI_COMM_WORLD_RANK/SIZE, or PMI_RANK/PMI_SIZE of MPICH/Intel MPI) and runs the cases with
//     index % size == rank; the binary needs no MPI library;
//   - job arrays: --case-index I runs that one case (e.g. --case-index $SLURM_ARRAY_TASK_ID).
// Resumable: a case whose summary.json exists is skipped; an interrupted case is rerun (from its checkpoint
// when it has one). Whoever finishes the last case writes the merged summary (summary.csv, summary.json); the
// file is written atomically, so two ranks finishing together write the same table without a torn file.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.hpp"
#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"
#include "workflow/costs.hpp"
#include "workflow/sweep_runner.hpp"
#include "workflow/sweep.hpp"

namespace adem::cli {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string plan;
  std::string out;
  int jobs = 0;
  int case_index = -1;
  bool list = false;
  bool merge = false;
  bool partial = false;
  bool quick = false;
  std::string record_costs;
  workflow::PlanSettings settings;  // --profile, --set
};

// The costs of the folder's finished cases to OUT/costs.json, and with --record-costs into that file too
// (docs/sweeps.md, "Estimates").
void record(const workflow::SweepPlan& plan, const fs::path& out, const std::string& also) {
  workflow::record_finished(plan, out, out / "costs.json");
  if (!also.empty()) workflow::record_finished(plan, out, also);
}

void run_sweep(const SweepOptions& o) {
  if (o.plan.empty()) throw InputError("plan", "is required (a sweep plan, e.g. validation/plans/smoke.toml)");
  const workflow::SweepPlan plan = workflow::load_plan(o.plan, o.quick, o.settings);
  const int total = static_cast<int>(plan.cases.size());
  if (o.list) {
    std::printf("plan %s: %d cases%s%s\n", plan.name.c_str(), total, plan.description.empty() ? "" : " — ",
                plan.description.c_str());
    std::printf("profile: %s\n", workflow::describe(plan.profile).c_str());
    for (const auto& c : plan.cases) {
      std::printf("%s %-8s seed %-4lld", workflow::case_folder(c.index).c_str(), c.label.c_str(),
                  static_cast<long long>(c.seed));
      for (const auto& k : plan.varied_keys) std::printf(" %s=%s", k.c_str(), workflow::case_value(c, k).c_str());
      std::printf("\n");
    }
    return;
  }
  if (o.out.empty()) throw InputError("out", "is required (the sweep's output directory)");
  if (o.case_index >= total) throw InputError("case-index", "must be in [0, " + std::to_string(total - 1) + "]");
  if (o.jobs < 0) throw InputError("jobs", "must be >= 1 (0 = one per core)");
  const fs::path out = o.out;

  const workflow::Rank rank = workflow::launcher_rank();
  const std::string prefix = rank.size > 1 ? "rank " + std::to_string(rank.rank) + ": " : "";
  std::vector<const workflow::SweepCase*> mine;
  if (!o.merge)
    for (const auto& c : plan.cases) {
      if (o.case_index >= 0 ? c.index != o.case_index : c.index % rank.size != rank.rank) continue;
      mine.push_back(&c);
    }
  // The estimate from the costs recorded beside the plan (validation/plans/costs.json for the project's plans);
  // both records are read before anything is written.
  const workflow::CostRecord known = workflow::read_costs(fs::path(o.plan).parent_path() / "costs.json");
  if (!o.record_costs.empty()) workflow::read_costs(o.record_costs);
  workflow::read_costs(out / "costs.json");
  fs::create_directories(out);
  if (rank.rank == 0 && o.case_index < 0) {
    std::ifstream plan_in(o.plan);
    std::ostringstream text;
    text << plan_in.rdbuf();
    io::write_text_atomically(out / "plan.toml", text.str());
    if (!plan.profile.none()) {  // the readings the cases ran under, beside the plan (their case.toml hold them too)
      std::ifstream profile_in(plan.profile.file);
      std::ostringstream profile_text;
      profile_text << profile_in.rdbuf();
      io::write_text_atomically(out / "profile.toml", profile_text.str());
    }
    if (!o.merge) std::printf("profile: %s\n", workflow::describe(plan.profile).c_str());
  }

  if (o.partial) {  // --merge --partial: the table of what is finished so far, under its own name
    const auto missing = workflow::write_partial_summary(plan, out);
    std::string list;
    for (std::size_t k = 0; k < missing.size() && k < 20; ++k) list += (k ? " " : "") + workflow::case_folder(missing[k]);
    if (missing.size() > 20) list += " ...";
    std::printf("merged %zu of %d cases into %s/summary-partial.{csv,json}%s%s\n", plan.cases.size() - missing.size(),
                total, out.c_str(), missing.empty() ? "" : "; not finished: ", list.c_str());
    record(plan, out, o.record_costs);
    return;
  }
  const int jobs = o.jobs > 0 ? o.jobs
                              : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / rank.size);
  const workflow::CaseRun run = workflow::run_cases(plan, mine, out, o.merge ? 1 : jobs, prefix, !o.merge, &known);
  record(plan, out, o.record_costs);
  const auto missing = workflow::write_summary(plan, out);
  if (missing.empty()) {
    workflow::print_table(plan, out);
    std::printf("%smerged %d cases into %s/summary.{csv,json}\n", prefix.c_str(), total, out.c_str());
  } else {
    std::printf("%s%zu of %d cases not finished yet (%s); the merged table is written when the last one is\n",
                prefix.c_str(), missing.size(), total, rank.size > 1 || o.case_index >= 0 ? "other ranks or tasks" : "rerun to finish them");
  }
  if (!run.failed.empty())
    throw std::runtime_error(std::to_string(run.failed.size()) + " case(s) failed; rerun the same command to retry them");
  if (!run.not_at_rest.empty()) {
    std::string list;
    for (int i : run.not_at_rest) list += " " + workflow::case_folder(i);
    throw IncompleteRun(std::to_string(run.not_at_rest.size()) + " case(s) not at rest at run.max_time (converged: " +
                        "false in summary.csv):" + list);
  }
}

void register_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* c = app.add_subcommand("sweep", "Parameter study: run a plan's cases (resumable, parallel, MPI ranks)");
  c->add_option("--plan", o->plan, "Sweep plan (TOML; e.g. validation/plans/smoke.toml, format in docs/sweeps.md)");
  c->add_option("--out", o->out, "Output directory: cases/NNNN/ and summary.{csv,json}");
  c->add_option("--jobs", o->jobs, "Cases run at once on this machine (0 = one per core, shared between ranks)");
  c->add_option("--case-index", o->case_index, "Run only this case (scheduler job arrays)");
  c->add_flag("--list", o->list, "List the expanded cases and exit");
  c->add_flag("--quick", o->quick, "The plan's reduced variant (its [quick] table)");
  c->add_option("--profile", o->settings.profile,
                "Profile of readings under the plan's keys, replacing the plan's [plan] profile (a file, or none: the "
                "built-in defaults; docs/sweeps.md)");
  c->add_option("--set", o->settings.sets, "key=value set in every case over the plan's keys (repeatable)");
  CLI::Option* merge = c->add_flag("--merge", o->merge, "Only merge the finished cases into the summary (no runs)");
  c->add_flag("--partial", o->partial,
              "With --merge: write the cases finished so far to summary-partial.{csv,json} (whatever is missing)")
      ->needs(merge);
  c->add_option("--record-costs", o->record_costs,
                "Also add the wall times of the finished cases to this cost record (e.g. validation/plans/costs.json)");
  c->callback([o] { run_sweep(*o); });
}

const Registration registration(50, "sweep", register_sweep);

}  // namespace

}  // namespace adem::cli
