// The tally and the CSV of an equilibrium verification (adem equilibrium verify), on points made by hand.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "equilibrium/dynamics.hpp"

using namespace adem::equilibrium;

namespace {
VerificationPoint point(Mechanism m, double fraction, bool held, bool flagged = false, double flag_load = 0.0) {
  VerificationPoint v;
  v.mechanism = m;
  v.theta = 0.5;
  v.line_force = 2.0;
  v.fraction = fraction;
  v.expect_hold = fraction < 1.0;
  v.outcome.held = held;
  v.outcome.flagged = flagged;
  v.outcome.flag_load = flag_load;
  return v;
}
}  // namespace

TEST_CASE("verification tally: points, holds, agreement and the flag's onset over the failures, per mechanism",
          "[equilibrium][verify]") {
  // Sliding: a hold that held, a failure that failed with the flag at 0.9 and 1.05 of the line (onsets -0.1, +0.05),
  // and a failure that held (disagrees; flagged at 1.5 of the line, which counts: it is expected to fail). A flag on a
  // point expected to hold is not an onset.
  const std::vector<VerificationPoint> pts = {
      point(Mechanism::sliding, 0.9, true, true, 1.0),  point(Mechanism::sliding, 1.1, false, true, 1.8),
      point(Mechanism::sliding, 1.1, false, true, 2.1), point(Mechanism::sliding, 1.1, true, true, 3.0),
      point(Mechanism::rolling, 0.9, false)};
  const VerificationTally s = tally(pts, Mechanism::sliding);
  CHECK(s.points == 4);
  CHECK(s.held == 2);
  CHECK(s.agree == 3);
  CHECK(s.flagged_failures == 3);
  CHECK(s.onset_min == Approx(-0.1));
  CHECK(s.onset_max == Approx(0.5));
  const VerificationTally r = tally(pts, Mechanism::rolling);
  CHECK(r.points == 1);
  CHECK(r.agree == 0);  // expected to hold, did not
  CHECK(r.flagged_failures == 0);

  // The CSV: a header and one row per point, θ in degrees, the onset as flag load over line.
  std::istringstream csv(verification_csv(pts, 1.0));
  std::string line;
  int rows = -1;
  std::string second;
  while (std::getline(csv, line)) {
    if (rows == 1) second = line;
    ++rows;
  }
  CHECK(rows == 5);
  CHECK(second.rfind("sliding,28.6478897", 0) == 0);  // 0.5 rad
  CHECK(second.find(",fail,failed,1,1,0.9,") != std::string::npos);
}
