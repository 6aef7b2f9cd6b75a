#pragma once
// Named validation cases (docs/validation.md): each runs real physics through the project's own code and returns checks
// of a measured value against an expected one, with a tolerance and the reason for it.
#include <functional>
#include <string>
#include <vector>

#include "dem/scene/config.hpp"

namespace adem::validation {

// What a check's measurement says (docs/validation.md, "Verification and comparison"):
//   agrees      within the tolerance of the expected value
//   fails       outside it, and no known difference explains it: the suite fails
//   differs     a known difference from the paper: outside the paper's tolerance, within the regression tolerance of
//               our own measured reference value (the expected-failure convention: it does not fail the suite)
//   regressed   a known difference that moved off our reference: the suite fails
//   unexpected  a known difference that now agrees with the paper: reported, not a failure
enum class Status { agrees, fails, differs, regressed, unexpected };
const char* to_string(Status s);

struct Check {
  std::string quantity;
  double expected = 0.0;
  double measured = 0.0;
  double tolerance = 0.0;
  std::string kind;    // "rel" (|m/e - 1| <= tol), "abs" (|m - e| <= tol), "bool" (1 = yes, 0 = no)
  std::string reason;  // why this tolerance
  bool pass = false;   // agrees with the expected value
  // A known difference (validation/known_differences.cpp): our reference value, its tolerance (absolute) and why.
  bool known = false;
  double reference = 0.0, reference_tolerance = 0.0;
  std::string known_reason;
  Status status() const;
  bool ok() const { return status() != Status::fails && status() != Status::regressed; }
};

Check relative(std::string quantity, double expected, double measured, double tol, std::string reason);
Check absolute(std::string quantity, double expected, double measured, double tol, std::string reason);
Check boolean(std::string quantity, bool expected, bool measured, std::string reason);

// A case that deposits tells each finished deposition, its resolved scene and wall time, to this (for the cost
// record of docs/validation.md, "Estimates"); it is called from one thread at a time.
using Deposited = std::function<void(const scene::SceneConfig& resolved, double wall_time_s)>;

// A verification case tests our laws against analytic values, or a skip against a full run: it must pass. A
// comparison case sets our packings against the paper's numbers; where they differ for a reason we measured, the
// difference is a known one with our value as the regression reference.
enum class Kind { verification, comparison };

struct Case {
  std::string name;
  std::string description;
  bool quick = true;                                                     // part of --quick
  std::function<std::vector<Check>(bool quick, const Deposited&)> run;  // quick: the reduced version
  // The resolved scenes the case deposits (none for the two-body and analytic cases).
  std::function<std::vector<scene::SceneConfig>(bool quick)> scenes = [](bool) {
    return std::vector<scene::SceneConfig>{};
  };
  Kind kind = Kind::verification;
};

// The scenes in their order with repeats dropped (equal workflow::case_key: the same scene): what a case deposits,
// since a scene it lists twice runs once.
std::vector<scene::SceneConfig> distinct_scenes(const std::vector<scene::SceneConfig>& scenes);

// Every case, in the order of docs/validation.md.
const std::vector<Case>& cases();

}  // namespace adem::validation
