#pragma once
// The known differences of our packings from the paper (docs/validation.md, "Verification and comparison"): each
// a comparison check that disagrees with the paper for a reason measured and documented, with our own measured value
// as the regression reference. A check listed here that moves off its reference fails the suite (a regression); one
// that comes to agree with the paper is reported (the difference is gone and its entry should go too).
#include <string>
#include <vector>

#include "validation/cases.hpp"

namespace adem::validation {

struct KnownDifference {
  std::string case_name, quantity;  // the check, as the case names it
  double reference = 0.0;           // our measured value (full size, the case's seeds)
  double tolerance = 0.0;           // absolute: how far a rerun may move before it is a regression
  std::string reason;               // why we differ from the paper, and where it is measured
};

const std::vector<KnownDifference>& known_differences();

// Marks the checks of a case that the list names (Check::known, reference, reason); the others are left as they are.
// An entry of the case that names no check of it (a renamed quantity: a stale entry) is added as a failing check.
void apply_known_differences(const std::string& case_name, std::vector<Check>& checks,
                             const std::vector<KnownDifference>& known = known_differences());

}  // namespace adem::validation
