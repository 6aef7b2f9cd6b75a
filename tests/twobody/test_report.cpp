// The reports of `adem contact` and `adem demo` (dem/twobody/report.hpp): each record carries what the experiment
// measured, in the units its name says, and each text line the state the record holds.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "dem/common/error.hpp"
#include "dem/twobody/report.hpp"

using namespace adem;
using namespace adem::twobody;
using Catch::Matchers::WithinRel;
using Catch::Matchers::Contains;

namespace {
// The smallest value of one CSV column (by header name) over the rows of one branch.
double column_min(const std::string& csv, const std::string& column, const std::string& branch) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  int index = -1, k = 0;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++k)
    if (name == column) index = k;
  REQUIRE(index >= 0);
  double lo = INFINITY;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell, first;
    for (int c = 0; std::getline(row, cell, ','); ++c) {
      if (c == 0) first = cell;
      if (c == index && first == branch) lo = std::min(lo, std::stod(cell));
    }
  }
  return lo;
}
}  // namespace

TEST_CASE("the curve CSV is scaled by the JKR constants only when the pair is adhesive", "[output]") {
  PairSetup jkr;
  const contact::PairConstants pc = pair_constants(jkr);
  const std::string a = curve_csv(curve(jkr, -1.5 * pc.delta_C, 4.0 * pc.delta_C, 801), pc);
  CHECK_THAT(a, Contains("force_over_fc"));
  // The retraction reaches the pull-off force -F_C, the tension maximum of the JKR law (docs/physics.md).
  CHECK_THAT(column_min(a, "force_over_fc", "retract"), WithinRel(-1.0, 1e-3));

  PairSetup hertz;
  hertz.model = contact::NormalModel::hertz;
  hertz.material.work_of_adhesion = 0.0;
  const contact::PairConstants ph = pair_constants(hertz);
  const std::string h = curve_csv(curve(hertz, -1e-9, 1e-8, 101), ph);
  CHECK_THAT(h, !Contains("force_over_fc"));
  CHECK(column_min(h, "force_n", "approach") >= 0.0);  // no tension without adhesion
}

TEST_CASE("a collision's record and text tell a sticking impact from a rebound", "[output]") {
  const PairSetup s;
  const CollisionResult slow = collide(s, 0.01), fast = collide(s, 2.5);
  const auto js = collision_json(s, slow), jf = collision_json(s, fast);
  CHECK(js["stuck"] == true);
  CHECK(jf["stuck"] == false);
  CHECK(jf["outcome"] == "rebound");
  // Without adhesion the record's restitution is the requested e (Marshall's damping fit, docs/physics.md).
  PairSetup hertz;
  hertz.model = contact::NormalModel::hertz;
  hertz.material.work_of_adhesion = 0.0;
  CHECK_THAT(collision_json(hertz, collide(hertz, 1.0))["restitution"].get<double>(),
             WithinRel(hertz.material.restitution, 0.02));
  CHECK(jf["restitution"].get<double>() < hertz.material.restitution);  // adhesion takes energy at 2.5 m/s too
  CHECK_THAT(collision_text(s, slow), Contains("(stuck)"));
  CHECK_THAT(collision_text(s, fast), !Contains("(stuck)"));
  CHECK_THAT(collision_text(s, fast), Contains("sphere-sphere"));
}

TEST_CASE("the pull-off record gives F_C = 3/2 pi w R and the measured tension in its units", "[output]") {
  const PairSetup s;  // equal spheres: R = r_p / 2
  const PulloffResult r = pulloff(s, 0.0, 2.0, 1e-3, true);
  const auto j = pulloff_json(s, r);
  const double R = s.sphere_i.radius / 2.0;
  CHECK_THAT(j["critical_force"].get<double>(), WithinRel(1.5 * contact::pi * s.material.work_of_adhesion * R, 1e-12));
  // The JKR pull-off force is F_C: the measured peak tension, in newtons, is 3/2 π ω R.
  CHECK_THAT(j["peak_tension"].get<double>(), WithinRel(1.5 * contact::pi * s.material.work_of_adhesion * R, 5e-3));
  CHECK_THAT(pulloff_text(s, r), Contains("peak tension / F_C"));
  const std::string csv = pulloff_curve_csv(s, r);
  CHECK_THAT(column_min(csv, "force_over_fc", "retract"), WithinRel(-r.peak_tension_over_fc, 1e-9));
}

TEST_CASE("a threshold's text says held below the limit and slipped above it", "[output]") {
  const PairSetup s;
  const ThresholdResult below = threshold(s, ThresholdMode::sliding, 0.9);
  const ThresholdResult above = threshold(s, ThresholdMode::sliding, 1.1);
  CHECK_THAT(threshold_text(below), Contains("(0.9 x limit): held"));
  CHECK_THAT(threshold_text(above), Contains("(1.1 x limit): slipped"));
  CHECK(threshold_json(s, above, 1.1)["held"] == false);
}

TEST_CASE("the restitution sweep spans its speeds logarithmically and finds the sticking speed", "[output]") {
  const PairSetup s;
  const auto rows = restitution_sweep(s, 0.01, 10.0, 13);
  REQUIRE(rows.size() == 13);
  CHECK_THAT(rows.front().speed, WithinRel(0.01, 1e-12));
  CHECK_THAT(rows.back().speed, WithinRel(10.0, 1e-12));
  CHECK_THAT(rows[6].speed, WithinRel(std::sqrt(0.01 * 10.0), 1e-12));  // the middle row: the geometric mean
  const double v_stick = largest_sticking_speed(rows);
  // Below it every impact stuck (restitution 0), above it every one rebounded; the non-adhesive pair rebounds at e.
  for (const auto& r : rows) {
    INFO("v = " << r.speed);
    CHECK(r.jkr_sphere_stuck == (r.speed <= v_stick));
    CHECK_THAT(r.hertz_sphere, WithinRel(s.material.restitution, 0.02));
    CHECK(r.jkr_sphere <= r.hertz_sphere);  // adhesion only takes energy
  }
  CHECK(v_stick > undamped_sticking_speed(pair_constants(s)));  // the dashpot raises it (docs/physics.md)
  CHECK(v_stick < 10.0);
  CHECK_THROWS_AS(restitution_sweep(s, 0.01, 10.0, 1), InputError);
  CHECK_THROWS_AS(restitution_sweep(s, 0.0, 10.0, 5), InputError);
}
