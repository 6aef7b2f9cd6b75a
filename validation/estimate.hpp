#pragma once
// The estimate of an `adem validate` run from the recorded costs of its depositions, and the record it leaves
// (docs/validation.md, "Estimates"; the record of workflow/costs.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "validation/cases.hpp"
#include "workflow/costs.hpp"

namespace adem::validation {

// The expected wall time of a run from the recorded costs of its depositions (workflow/costs.hpp: the same scene
// in a figure plan or an earlier validation has the same key). A case deposits two at a time, so each pair takes
// as long as its longer run; a deposition without a record counts as taking no time. The cases without
// depositions take seconds and are not counted.
struct CaseEstimate {
  const Case* c = nullptr;
  std::size_t depositions = 0, recorded = 0;
  double wall_s = 0.0;
};
struct RunEstimate {
  std::vector<CaseEstimate> cases;  // the cases that deposit, in the order of the run
  std::size_t depositions = 0, recorded = 0;
  double wall_s = 0.0;
};
RunEstimate estimate(const std::vector<const Case*>& chosen, bool quick, const workflow::CostRecord& record);
// Above a minute, or a deposition without a record.
bool worth_saying(const RunEstimate& e);
// "estimate from recorded costs: 52 min (24 of 29 depositions recorded; the longest paper-tables (40 min), regimes
// (9 min), equal-ad (2 min)); 5 depositions without a recorded cost, not counted", or with none recorded "no
// recorded costs for its 4 depositions (no estimate)".
std::string describe(const RunEstimate& e);
// A deposition's wall time added to the cost record in `file` (created if missing; labelled plan "validate" and
// the case's name), as it ends.
void record_deposition(const std::string& case_name, const scene::SceneConfig& resolved, double wall_time_s,
                       const std::filesystem::path& file);

}  // namespace adem::validation
