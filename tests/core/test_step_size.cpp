// The adaptive time step (dem/core/step_size.hpp) and the time scales it reads (contact::time_scales with a contact
// radius): the fixed step at an impact's demand, the resting contact's longer step, the bounds that cap it.
#include <cmath>

#include <catch2/catch.hpp>

#include "dem/contact/pair.hpp"
#include "dem/contact/timescales.hpp"
#include "dem/core/step_size.hpp"

using namespace adem::contact;
using adem::core::StepDemand;
using adem::core::StepSize;
using Catch::Matchers::WithinRel;

namespace {
// The random-close corner's material: r_p = 50 µm, ω = 0.1 mJ/m² (F_C ≈ mg), the default E = 1e8 Pa.
struct Corner {
  Material m;
  Sphere s{5e-5, 2500.0};
  PairConstants pp, pw;
  Corner() {
    m.work_of_adhesion = 1e-4;
    pp = make_pair(m, s, s);
    pw = make_plane_pair(m, s);
  }
};
// The Hertz contact radius of an impact at v: a² = R·δ_max, δ_max = (15 m* v²/(16 E sqrt(R)))^(2/5).
double impact_radius(const PairConstants& pc, double v) {
  return std::sqrt(pc.R * std::pow(15.0 * pc.m_eff * v * v / (16.0 * pc.E * std::sqrt(pc.R)), 0.4));
}
}  // namespace

TEST_CASE("time scales at a contact radius are those of the impact that presses the contact that wide",
          "[timestep][adaptive]") {
  const Corner c;
  const double v = 2.0, a = impact_radius(c.pp, v);
  const TimeScales impact = time_scales(c.pp, NormalModel::jkr, v), pressed = time_scales(c.pp, NormalModel::jkr, 0.0, a);
  CHECK_THAT(pressed.normal, WithinRel(impact.normal, 1e-12));
  CHECK_THAT(pressed.sliding, WithinRel(impact.sliding, 1e-12));
  CHECK_THAT(pressed.rolling, WithinRel(impact.rolling, 1e-12));
  CHECK_THAT(pressed.twisting, WithinRel(impact.twisting, 1e-12));
  CHECK(std::isinf(pressed.collision));  // no impact, no impact duration
  // A radius below the impact's changes nothing, to the bit; a wider one shortens the periods (T ∝ a^(-1/2)).
  const TimeScales same = time_scales(c.pp, NormalModel::jkr, v, 0.5 * a), wider = time_scales(c.pp, NormalModel::jkr, v, 4.0 * a);
  CHECK(same.sliding == impact.sliding);
  CHECK(same.collision == impact.collision);
  CHECK_THAT(wider.sliding, WithinRel(0.5 * impact.sliding, 1e-12));
  // At rest the JKR contact keeps a ≥ a0: its periods are finite and longer than the impact's.
  const TimeScales rest = time_scales(c.pp, NormalModel::jkr, 0.0);
  CHECK(std::isfinite(rest.shortest()));
  CHECK(rest.shortest() > 4.0 * impact.shortest());
}

TEST_CASE("the adaptive step: dt0 at the impact, a longer step at rest, bounded by the ratio and the skin",
          "[timestep][adaptive]") {
  const Corner c;
  const double fraction = 0.04, v_impact = 5.0;
  const double dt0 = fraction * std::min(time_scales(c.pp, NormalModel::jkr, v_impact).shortest(),
                                         time_scales(c.pw, NormalModel::jkr, v_impact).shortest());
  const double skin = 0.05 * c.s.radius;
  const StepSize fixed(c.pp, c.pw, NormalModel::jkr, fraction, dt0, 1.0, skin);
  const StepSize step(c.pp, c.pw, NormalModel::jkr, fraction, dt0, 8.0, skin);
  const StepDemand rest{};
  CHECK_FALSE(fixed.adaptive());
  CHECK(fixed.horizon() == 0.0);  // (the pass then measures no demand)
  CHECK(fixed.next(rest) == dt0);
  REQUIRE(step.adaptive());
  CHECK(step.horizon() == 2.0 * 8.0 * dt0);
  // At rest: the same fraction of the resting contacts' shortest period (pairs and floor), above dt0, below 8 dt0.
  const double at_rest = fraction * std::min(time_scales(c.pp, NormalModel::jkr, 0.0).shortest(),
                                             time_scales(c.pw, NormalModel::jkr, 0.0).shortest());
  CHECK_THAT(step.next(rest), WithinRel(at_rest, 1e-14));
  CHECK(at_rest > 4.0 * dt0);
  CHECK(at_rest < 8.0 * dt0);
  // An impact in progress, by its rate or by the width it has pressed, pair or floor: dt0.
  CHECK(step.next({v_impact, 0.0, 0.0, 0.0, 0.0}) == dt0);
  CHECK(step.next({0.0, impact_radius(c.pp, v_impact), 0.0, 0.0, 0.0}) == dt0);
  CHECK(step.next({0.0, 0.0, v_impact, 0.0, 0.0}) == dt0);
  // (at the turning point of a floor impact, dδ/dt = 0: the floor contact's periods at the width it pressed)
  const double a_floor = impact_radius(c.pw, v_impact);
  const TimeScales pressed = time_scales(c.pw, NormalModel::jkr, 0.0, a_floor);
  CHECK_THAT(step.next({0.0, 0.0, 0.0, a_floor, 0.0}),
             WithinRel(std::min(fraction * pressed.shortest(), pressed.stability_limit), 1e-14));
  CHECK(step.next({0.0, 0.0, 0.0, a_floor, 0.0}) < 1.5 * dt0);
  // In between, the step falls as the speed grows (T_H ∝ v^(-1/5), T(a_max) ∝ v^(-1/5)).
  const double slow = step.next({0.01, 0.0, 0.0, 0.0, 0.0}), faster = step.next({0.3, 0.0, 0.0, 0.0, 0.0});
  CHECK(slow > faster);
  CHECK(faster > dt0);
  // A fast particle moves at most a quarter skin a step.
  const double s = 0.25 * skin / (2.0 * dt0);
  CHECK_THAT(step.next({0.0, 0.0, 0.0, 0.0, s}), WithinRel(2.0 * dt0, 1e-14));
  CHECK(step.next({0.0, 0.0, 0.0, 0.0, 100.0 * s}) == dt0);  // (never below dt0)
  // Without adhesion nothing at rest bounds the step: the ratio does.
  const StepSize hertz(c.pp, c.pw, NormalModel::hertz, fraction, dt0, 8.0, skin);
  CHECK(hertz.next(rest) == 8.0 * dt0);
}
