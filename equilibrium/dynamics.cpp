#include "equilibrium/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "dem/common/check.hpp"
#include "dem/contact/jkr.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/sliding.hpp"
#include "dem/twobody/two_body.hpp"
#include "equilibrium/solver.hpp"

namespace adem::equilibrium {

using contact::pi;

const char* to_string(Mechanism m) { return m == Mechanism::sliding ? "sliding" : "rolling"; }

DemOutcome run_dem(const twobody::PairSetup& s0, Mechanism mech, double theta, double force, const DemOptions& o) {
  twobody::PairSetup s = s0;
  if (mech == Mechanism::rolling) s.material.friction = o.rolling_friction;
  twobody::validate(s);
  if (!contact::adhesive(s.model, s.material))
    throw InputError("model", "the dynamic check needs the jkr model with work of adhesion > 0");
  check::in_range("theta", theta, 0.0, pi / 2.0);
  check::non_negative("force", force, "N");
  const contact::PairConstants pc = twobody::pair_constants(s);
  const double r1 = s.sphere_i.radius;

  // Slowest mode of the isolated mechanism at the unloaded contact (x = 1, a = a0).
  const double m1 = s.sphere_i.mass(), I1 = s.sphere_i.moment_of_inertia();
  const double period =
      mech == Mechanism::sliding
          ? 2.0 * pi * std::sqrt(m1 / contact::sliding::stiffness(pc.G, pc.a0))
          : 2.0 * pi * std::sqrt((I1 + m1 * r1 * r1) / (contact::rolling::stiffness(pc.F_C, 1.0) * pc.R));
  const double x_target = contact::jkr::contact_radius_ratio_from_load(force * std::cos(theta) / pc.F_C);
  const double dt = twobody::time_step(s, 1e-3) / std::sqrt(std::max(1.0, x_target));
  const double t_ramp = o.ramp * period, t_end = t_ramp + o.hold * period;

  // p1 at the JKR zero-load equilibrium overlap, along the normal at θ from the vertical.
  const double delta0 = contact::jkr::overlap_ratio(1.0) * pc.delta_C;
  const Vec3 up(std::sin(theta), 0.0, std::cos(theta));  // from p2 (or the plane) towards p1, spheres
  Vec3 load_dir(0.0, 0.0, -1.0);                         // vertical force on p1
  twobody::Body b1;
  twobody::TwoBody sim = [&] {
    if (s.plane) {
      b1 = twobody::make_body(s.sphere_i, Vec3(0.0, 0.0, r1 - delta0));
      load_dir = Vec3(std::sin(theta), 0.0, -std::cos(theta));  // the plane cannot tilt: tilt the force
      b1.lock_rotation = mech == Mechanism::sliding;
      return twobody::TwoBody(twobody::contact_law(s), pc, b1);
    }
    const double r2 = s.sphere_j.radius;
    b1 = twobody::make_body(s.sphere_i, (r1 + r2 - delta0) * up);
    b1.lock_rotation = mech == Mechanism::sliding;
    twobody::Body b2 = twobody::make_body(s.sphere_j, Vec3::Zero());
    b2.fixed = true;
    return twobody::TwoBody(twobody::contact_law(s), pc, b1, b2);
  }();
  const Vec3 x0 = sim.body_i().x;
  const Vec3 n0 = s.plane ? Vec3(0.0, 0.0, 1.0) : up;

  DemOutcome out;
  out.time_step = dt;
  auto tangential_displacement = [&] {
    const Vec3 dx = sim.body_i().x - x0;
    return (dx - dx.dot(n0) * n0).norm();
  };
  while (sim.time() < t_end) {
    const double F = force * std::min(1.0, sim.time() / t_ramp);
    sim.body_i().force_ext = F * load_dir;
    sim.step(dt);
    ++out.steps;
    const auto& c = sim.contact();
    if (!c.in_contact) {
      out.broken = true;
      break;
    }
    const bool flag = mech == Mechanism::sliding ? c.sliding : c.rolling_plastic;
    if (flag && !out.flagged) {
      out.flagged = true;
      out.flag_load = F;
    }
    if (tangential_displacement() > o.motion_threshold * r1) {
      out.moved = true;
      break;
    }
  }
  out.displacement = tangential_displacement();
  out.final_speed = sim.body_i().v.norm();
  const Vec3 rel = sim.body_i().x - sim.body_j().x;
  out.final_angle = s.plane ? theta : std::atan2(std::hypot(rel.x(), rel.y()), rel.z());
  out.held = !(out.flagged || out.moved || out.broken);
  return out;
}

std::vector<double> verification_angles(const twobody::PairSetup& s, Mechanism m, int count, double lower) {
  if (count < 2) throw InputError("angles", "must be >= 2, got " + std::to_string(count));
  double lo = 5.0 * pi / 180.0;
  if (!std::isnan(lower)) {
    check::in_range("min_angle", lower, 0.0, pi / 2.0, true, true);
    lo = lower;
  } else if (m == Mechanism::sliding) {
    // sinθ - μ·cosθ = 2μF_C/F at F = 4F_C:  sqrt(1 + μ²)·sin(θ - atan μ) = μ/2.
    const double mu = s.material.friction;
    lo = std::atan(mu) + std::asin(std::min(1.0, 0.5 * mu / std::sqrt(1.0 + mu * mu)));
  }
  std::vector<double> out;
  for (int k = 0; k < count; ++k) out.push_back(lo + (pi / 2.0 - lo) * k / (count - 1));
  return out;
}

std::vector<VerificationPoint> verify_line(const twobody::PairSetup& s, Mechanism m, const std::vector<double>& thetas,
                                           double margin, bool compliant, const DemOptions& o) {
  check::in_range("margin", margin, 0.0, 1.0, true, true);
  Problem p = make_problem(s, 0.0, Lever::contact_point, RollingModel::dem);
  p.sliding = m == Mechanism::sliding;
  p.rolling = m == Mechanism::rolling;
  p.compliant = compliant;
  std::vector<VerificationPoint> out;
  for (double theta : thetas) {
    const Solution line = max_force(p, theta);
    if (line.unlimited) continue;  // nothing to verify: the mechanism never limits at this angle
    for (double f : {1.0 - margin, 1.0 + margin}) {
      VerificationPoint v;
      v.mechanism = m;
      v.theta = theta;
      v.line_force = line.force;
      v.fraction = f;
      v.expect_hold = f < 1.0;
      v.outcome = run_dem(s, m, theta, f * line.force, o);
      out.push_back(v);
    }
  }
  return out;
}

VerificationTally tally(const std::vector<VerificationPoint>& points, Mechanism m) {
  VerificationTally t;
  for (const auto& v : points) {
    if (v.mechanism != m) continue;
    ++t.points;
    t.held += v.outcome.held ? 1 : 0;
    t.agree += v.agrees() ? 1 : 0;
    if (!v.expect_hold && v.outcome.flagged) {
      const double onset = v.outcome.flag_load / v.line_force - 1.0;
      t.onset_min = t.flagged_failures == 0 ? onset : std::min(t.onset_min, onset);
      t.onset_max = t.flagged_failures == 0 ? onset : std::max(t.onset_max, onset);
      ++t.flagged_failures;
    }
  }
  return t;
}

std::string verification_csv(const std::vector<VerificationPoint>& points, double r1) {
  constexpr double deg = std::numbers::pi / 180.0;
  std::ostringstream csv;
  csv.precision(10);
  csv << "mechanism,theta_deg,line_force_n,fraction,expected,outcome,agrees,flagged,flag_load_over_line,moved,broken,"
         "displacement_over_r1,final_angle_deg,final_speed_m_s,steps\n";
  for (const auto& v : points) {
    const auto& o = v.outcome;
    csv << to_string(v.mechanism) << ',' << v.theta / deg << ',' << v.line_force << ',' << v.fraction << ','
        << (v.expect_hold ? "hold" : "fail") << ',' << (o.held ? "held" : "failed") << ',' << (v.agrees() ? 1 : 0)
        << ',' << o.flagged << ',' << (o.flagged ? o.flag_load / v.line_force : 0.0) << ',' << o.moved << ','
        << o.broken << ',' << o.displacement / r1 << ',' << o.final_angle / deg << ',' << o.final_speed << ','
        << o.steps << "\n";
  }
  return csv.str();
}

}  // namespace adem::equilibrium
