#pragma once
// Recorded run costs of sweep cases and the estimate of a run from them (docs/sweeps.md, "Estimates"). A case's
// cost is the wall time its deposition took (summary.json wall_time_s), keyed by the digest of its scene identity
// (scene::scene_identity: every key that makes the scene, the seed included), so that the same scene in any plan or
// folder knows its cost before it starts. The project ships the costs measured on its own runs in
// validation/plans/costs.json; every sweep and figure run writes the costs of its finished cases to OUT/costs.json.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dem/scene/config.hpp"
#include "workflow/sweep.hpp"

namespace adem::workflow {

// Work expected to take less than this is started without an estimate [s].
inline constexpr double estimate_worth_saying_s = 60.0;

// A duration as an estimate reads it: "45 s", "12 min", "2.5 h".
std::string duration_text(double seconds);

// 16 hex digits: FNV-1a (64 bit) of the scene identity of a resolved configuration.
std::string case_key(const scene::SceneConfig& resolved);

struct CaseCost {
  double wall_time_s = 0.0;
  std::string plan, case_folder, label;  // where it was measured (for a reader of the file)
};

struct CostRecord {
  std::map<std::string, CaseCost> cases;  // by case_key
  const CaseCost* find(const SweepCase& c) const;
};

// A missing file gives an empty record; one that is not a cost record is an InputError naming the file.
CostRecord read_costs(const std::filesystem::path& file);
// Adds (or replaces) the cost of every finished case of the plan in the sweep folder `out`.
void add_finished(CostRecord& record, const SweepPlan& plan, const std::filesystem::path& out);
// Written atomically.
void write_costs(const CostRecord& record, const std::filesystem::path& file);
// The three above: the finished cases of the sweep folder `out` added to the record in `file` (created if missing).
void record_finished(const SweepPlan& plan, const std::filesystem::path& out, const std::filesystem::path& file);

// The expected cost of running `todo` in this order on `jobs` processes: each case starts on the first process to
// become free (as run_cases starts them), cases without a recorded cost counted as taking no time.
struct Estimate {
  std::size_t cases = 0, recorded = 0;
  double summed_s = 0.0;  // the recorded cases' wall times added up
  double wall_s = 0.0;    // the schedule's end
  std::vector<std::pair<const SweepCase*, double>> longest;  // up to three, longest first
};
Estimate estimate(const std::vector<const SweepCase*>& todo, const CostRecord& record, int jobs);
// Runs one after another (the plans of a figure command): the cases and times added, the longest three of all.
Estimate one_after_another(const std::vector<Estimate>& parts);
// Whether an estimate is worth a line before the run: above a minute, or some case without a record.
bool worth_saying(const Estimate& e);
// One line: "estimate from recorded costs: 42 min on 2 jobs (78 min summed over 15 of 21 cases; the longest 0113
// (28 min), 0119 (25 min), 0089 (12 min)); 6 cases without a recorded cost, not counted".
std::string describe(const Estimate& e, int jobs);

}  // namespace adem::workflow
