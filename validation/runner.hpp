#pragma once
// Runs validation cases and reports them: a table for people, JSON for machines, Markdown for the docs.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "validation/cases.hpp"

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

std::string table(const std::vector<CaseResult>& r);
// One line per known difference of the results: its status, the paper's and our value, the reference, the reason.
std::string known_list(const std::vector<CaseResult>& r);
void write_reports(const std::vector<CaseResult>& r, bool quick, const std::filesystem::path& dir);

}  // namespace adem::validation
