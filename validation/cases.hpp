#pragma once
// Named validation cases (docs/validation.md): each runs real physics through the project's own code and returns checks
// of a measured value against an expected one, with a tolerance and the reason for it.
#include <functional>
#include <string>
#include <vector>

#include "dem/scene/config.hpp"

namespace adem::validation {

struct Check {
  std::string quantity;
  double expected = 0.0;
  double measured = 0.0;
  double tolerance = 0.0;
  std::string kind;    // "rel" (|m/e - 1| <= tol), "abs" (|m - e| <= tol), "bool" (1 = yes, 0 = no)
  std::string reason;  // why this tolerance
  bool pass = false;
};

Check relative(std::string quantity, double expected, double measured, double tol, std::string reason);
Check absolute(std::string quantity, double expected, double measured, double tol, std::string reason);
Check boolean(std::string quantity, bool expected, bool measured, std::string reason);

// A case that deposits tells each finished deposition, its resolved scene and wall time, to this (for the cost
// record of docs/validation.md, "Estimates"); it is called from one thread at a time.
using Deposited = std::function<void(const scene::SceneConfig& resolved, double wall_time_s)>;

struct Case {
  std::string name;
  std::string description;
  bool quick = true;                                                     // part of --quick
  std::function<std::vector<Check>(bool quick, const Deposited&)> run;  // quick: the reduced version
  // The resolved scenes the case deposits (none for the two-body and analytic cases).
  std::function<std::vector<scene::SceneConfig>(bool quick)> scenes = [](bool) {
    return std::vector<scene::SceneConfig>{};
  };
};

// The scenes in their order with repeats dropped (equal workflow::case_key: the same scene): what a case deposits,
// since a scene it lists twice runs once.
std::vector<scene::SceneConfig> distinct_scenes(const std::vector<scene::SceneConfig>& scenes);

// Every case, in the order of docs/validation.md.
const std::vector<Case>& cases();

}  // namespace adem::validation
