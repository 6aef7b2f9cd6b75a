#pragma once
// Named validation cases (docs/validation.md): each runs real physics through the project's own code and returns checks
// of a measured value against an expected one, with a tolerance and the reason for it.
#include <functional>
#include <string>
#include <vector>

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

struct Case {
  std::string name;
  std::string description;
  bool quick = true;                                   // part of --quick
  std::function<std::vector<Check>(bool quick)> run;   // quick: the reduced version
};

// Every case, in the order of docs/validation.md.
const std::vector<Case>& cases();

}  // namespace adem::validation
