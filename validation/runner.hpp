#pragma once
// Runs validation cases and reports them: a table for people, JSON for machines, Markdown for the docs.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "validation/cases.hpp"
#include "workflow/costs.hpp"

namespace adem::validation {

// One deposition of a case: the cost-record key of its scene (workflow::case_key) and its wall time.
struct DepositionTime {
  std::string key;
  double wall_time_s = 0.0;
};

struct CaseResult {
  std::string name, description;
  Kind kind = Kind::verification;
  std::vector<Check> checks;
  double seconds = 0.0;
  std::vector<DepositionTime> depositions;
  bool pass() const;  // every check ok (Check::ok: agrees, or a known difference within its reference)
};

// The counts of a run: checks, the failed ones (fails or regressed), the known differences within their
// references, and those that agree with the paper now.
struct Tally {
  std::size_t checks = 0, failed = 0, known = 0, unexpected = 0;
  double seconds = 0.0;
};
Tally tally(const std::vector<CaseResult>& results);

// The cases a run does: only this one (an InputError naming the known cases if there is none), or all of the mode.
std::vector<const Case*> select(bool quick, const std::string& only);

// only: run just this case (empty = all of the mode). Throws InputError for an unknown case name. `progress` is
// told of each case as it starts (result null) and as it ends, with its position k of n; `deposited` of each
// deposition as it ends.
using Progress = std::function<void(const std::string& name, const CaseResult* result, std::size_t k, std::size_t n)>;
std::vector<CaseResult> run(bool quick, const std::string& only, const Progress& progress = {},
                            const Deposited& deposited = {});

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

std::string table(const std::vector<CaseResult>& r);
// One line per known difference of the results: its status, the paper's and our value, the reference, the reason.
std::string known_list(const std::vector<CaseResult>& r);
void write_reports(const std::vector<CaseResult>& r, bool quick, const std::filesystem::path& dir);

}  // namespace adem::validation
