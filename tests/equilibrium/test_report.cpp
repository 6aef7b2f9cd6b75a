// The reports of `adem equilibrium` (equilibrium/report.hpp): a point's record and text carry the assessment's
// verdict, margins and largest load (null where a limit or F_C does not exist), the verification's tally sums
// its mechanisms, and the diagram's summary has a line per radius.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "dem/common/error.hpp"
#include "equilibrium/report.hpp"

using namespace adem::equilibrium;
using adem::contact::pi;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
constexpr double deg = pi / 180.0;
}  // namespace

TEST_CASE("a point's record says whether it holds, by which limit, and how far the load could grow", "[output]") {
  const adem::twobody::PairSetup s;  // JKR, r_p = 1 µm, equal spheres
  const Problem p = make_problem(s);
  const double theta = 30.0;
  const double f_max = assess_point(p, theta * deg, 0.0).max_force;
  REQUIRE(std::isfinite(f_max));
  for (double share : {0.5, 1.5}) {
    CAPTURE(share);
    const PointQuery q{theta, share * f_max, 0.0};
    const PointAssessment a = assess_point(p, theta * deg, q.force);
    const auto j = point_json(s, p, q, a);
    const bool holds = share < 1.0;
    CHECK(j["holds"] == holds);
    CHECK(j["closest_limit"] == to_string(a.binding));  // the limit that binds at F_max is the closest one
    CHECK_THAT(j["load_factor"].get<double>(), WithinRel(1.0 / share, 1e-6));
    CHECK(j["geometry"] == "rigid");
    CHECK((j["margins"][to_string(a.binding)].get<double>() >= 0.0) == holds);
    const std::string t = point_text(s, p, q, a);
    CHECK_THAT(t, Contains(holds ? "HOLDS: closest limit" : "FAILS: closest limit"));
    CHECK_THAT(t, Contains(std::string("(") + to_string(a.binding) + " binds)"));
  }
}

TEST_CASE("without adhesion a point has no F_C: no largest load, and the text says why rolling is free", "[output]") {
  adem::twobody::PairSetup s;
  s.model = adem::contact::NormalModel::hertz;
  s.material.work_of_adhesion = 0.0;
  const Problem p = make_problem(s);
  const PointQuery q{60.0, 1e-9, 0.0};
  const PointAssessment a = assess_point(p, q.theta_deg * deg, q.force);
  const auto j = point_json(s, p, q, a);
  CHECK(j["max_force"].is_null());
  CHECK(j["max_force_by_limit"].empty());
  CHECK(j["load_factor"].is_null());
  const std::string t = point_text(s, p, q, a);
  CHECK_THAT(t, Contains("without adhesion the DEM's rolling resistance"));
  CHECK_THAT(t, !Contains("largest load"));
  CHECK_THAT(t, !Contains("F_C)"));  // the load is not given in units of a force that does not exist
}

TEST_CASE("the compliant geometry is named and its loaded angle reported", "[output]") {
  const adem::twobody::PairSetup s;
  Problem p = make_problem(s);
  p.compliant = parse_compliant_geometry("geometry", "compliant");
  const PointQuery q{30.0, 1e-9, 0.0};
  const PointAssessment a = assess_point(p, q.theta_deg * deg, q.force);
  const auto j = point_json(s, p, q, a);
  CHECK(j["geometry"] == "compliant");
  CHECK(j["loaded_angle_deg"].get<double>() != q.theta_deg);  // the springs turn the pair under load
  CHECK_THAT(point_text(s, p, q, a), Contains("turned by the springs"));
  CHECK_THROWS_AS(parse_compliant_geometry("geometry", "soft"), adem::InputError);
}

TEST_CASE("the verification report sums the agreements of its mechanisms and lists every point", "[output]") {
  const adem::twobody::PairSetup s;
  std::vector<VerificationPoint> pts(3);
  pts[0].mechanism = Mechanism::sliding;
  pts[0].expect_hold = true;
  pts[0].outcome.held = true;  // agrees
  pts[1].mechanism = Mechanism::sliding;
  pts[1].expect_hold = false;
  pts[1].outcome.held = true;  // disagrees
  pts[2].mechanism = Mechanism::rolling;
  pts[2].expect_hold = false;
  pts[2].outcome.held = false;  // agrees
  for (auto& v : pts) v.line_force = 1e-8;
  const VerificationReport r = report_verification(pts, {Mechanism::sliding, Mechanism::rolling}, 1.0);
  CHECK(r.agree == 2);
  const auto j = verification_json(s, r, 0.1, false);
  CHECK(j["points"] == 3);
  CHECK(j["by_mechanism"]["sliding"]["agree"] == 1);
  CHECK(j["by_mechanism"]["sliding"]["held"] == 2);
  CHECK(j["by_mechanism"]["rolling"]["agree"] == 1);
  const std::string t = verification_text(r, "v.csv");
  CHECK_THAT(t, Contains("2 of 3 points agree with the solver"));
  CHECK_THAT(t, Contains("sliding: 2 points, 2 held, 1 agree"));
  CHECK_THAT(t, Contains("rolling: 1 points, 0 held, 1 agree"));
}

TEST_CASE("the diagram summary has a line per radius and its forces at 90 degrees in F_C", "[output]") {
  DiagramOptions o;
  o.radii = {1e-6, 10e-6};
  o.points = 41;
  o.angles = 11;
  validate(o);
  const Diagram d = compute_diagram(o);
  const auto j = diagram_json(d, o, 0.1, 0.2);
  REQUIRE(j["lines"].size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    CAPTURE(k);
    const auto& l = j["lines"][k];
    CHECK(l["radius"] == o.radii[k]);
    // F_C = 3/2 π ω R, R = r_p / 2 for equal spheres.
    CHECK_THAT(l["critical_force"].get<double>(),
               WithinRel(1.5 * pi * o.setup.material.work_of_adhesion * o.radii[k] / 2.0, 1e-12));
    CHECK(l["sliding_force_at_90deg_over_fc"].get<double>() > 0.0);
  }
  // θ_crit·R: the rolling line in F_C is the same for every size (docs/equilibrium.md).
  CHECK_THAT(j["lines"][0]["rolling_force_at_90deg_over_fc"].get<double>(),
             WithinRel(j["lines"][1]["rolling_force_at_90deg_over_fc"].get<double>(), 1e-6));
  CHECK_THAT(diagram_text(d, o, 0.1, 0.2), Contains("2 radii"));
}
