// The rigid flight of a bound cluster (dem/core/rigid_body.hpp) against closed forms: the rigid fit of a
// cluster state, uniform rotation about a principal axis, the conserved energy of a tumbling asymmetric body,
// and the centre of mass on its parabola.
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "dem/core/rigid_body.hpp"

using adem::Vec3;
using adem::core::fit_rigid_motion;
using adem::core::RigidBody;

namespace {
const Vec3 g(0.0, 0.0, -9.81);
constexpr double r = 1e-6, m = 1e-14;

// Members moving rigidly with centre velocity vc and angular velocity om about their centre of mass.
struct State {
  std::vector<Vec3> x, v, w;
  std::vector<double> mass, radius;
};
State rigid_state(const std::vector<Vec3>& x, const Vec3& vc, const Vec3& om) {
  State s{x, {}, {}, std::vector<double>(x.size(), m), std::vector<double>(x.size(), r)};
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : x) c += p / static_cast<double>(x.size());
  for (const Vec3& p : x) {
    s.v.push_back(vc + om.cross(p - c));
    s.w.push_back(om);
  }
  return s;
}
}  // namespace

TEST_CASE("rigid fit: recovers a rigid motion exactly, and drops only relative kinetic energy", "[rigid]") {
  const std::vector<Vec3> x{{0, 0, 0}, {2 * r, 0, 0}, {r, 1.7 * r, 0.2 * r}};
  const Vec3 vc(0.1, -0.2, 0.3), om(1e4, -3e4, 2e4);
  State s = rigid_state(x, vc, om);
  auto f = fit_rigid_motion(s.x, s.v, s.w, s.mass, s.radius);
  CHECK((f.omega - om).norm() < 1e-9 * om.norm());
  CHECK((f.v_c - vc).norm() < 1e-12);
  CHECK(f.residual < 1e-9 * om.norm() * r);
  CHECK(f.rigid_kinetic_energy == Approx(f.kinetic_energy).epsilon(1e-12));

  // Add a relative motion with zero momentum: the fit keeps the momentum, has less energy, and the residual
  // shows the relative speed.
  s.v[0] += Vec3(1e-3, 0, 0);
  s.v[1] -= Vec3(1e-3, 0, 0);
  f = fit_rigid_motion(s.x, s.v, s.w, s.mass, s.radius);
  CHECK((f.v_c - vc).norm() < 1e-12);
  CHECK(f.rigid_kinetic_energy < f.kinetic_energy);
  CHECK(f.residual > 0.5e-3);
}

TEST_CASE("rigid flight: a dimer spinning about a principal axis turns uniformly", "[rigid]") {
  // Dimer along x, Ω along z (a principal axis): b(t) = Rz(Ω t) b0 exactly, for 100 turns.
  const std::vector<Vec3> x{{-r, 0, 0}, {r, 0, 0}};
  const double W = 5e4;
  State s = rigid_state(x, Vec3::Zero(), Vec3(0, 0, W));
  const RigidBody body(fit_rigid_motion(s.x, s.v, s.w, s.mass, s.radius), Vec3::Zero(), 0.0, g);
  CHECK(body.bounding_radius() == Approx(2 * r));
  const double t = 100 * 2 * std::numbers::pi / W + 0.3 / W;
  const Vec3 expect = body.centre(t) + Vec3(r * std::cos(W * t), r * std::sin(W * t), 0.0);
  INFO("error / r = " << (body.member_position(1, t) - expect).norm() / r);
  CHECK((body.member_position(1, t) - expect).norm() < 1e-9 * (W * t) * r);  // the stated 1e-9 rad per radian
  CHECK((body.omega(t) - Vec3(0, 0, W)).norm() < 1e-9 * W);
  // The centripetal acceleration of a member is Ω² |b| towards the centre (plus g).
  const Vec3 a = body.member_acceleration(1, t) - g;
  CHECK(a.norm() == Approx(W * W * r).epsilon(1e-9));
}

TEST_CASE("rigid flight: a tumbling asymmetric body keeps its energy and converges with the step", "[rigid]") {
  // Three unequal offsets: all three principal moments differ; Ω off every principal axis, so Ω(t) tumbles.
  const std::vector<Vec3> x{{0, 0, 0}, {2 * r, 0, 0}, {0.6 * r, 1.9 * r, 0.4 * r}};
  const Vec3 om(2e4, 3e4, -1e4);
  State s = rigid_state(x, Vec3(0.05, 0, 0.02), om);
  const auto fit = fit_rigid_motion(s.x, s.v, s.w, s.mass, s.radius);
  const RigidBody one(fit, Vec3::Zero(), 0.0, g), fine(fit, Vec3::Zero(), 0.0, g);
  const double T = 200.0 / om.norm();  // 200 rad
  // The energy ½ Ω·L is a constant of the torque-free motion.
  const double E0 = 0.5 * fit.omega.dot(fit.L);
  const Vec3 wT = one.omega(T);
  CHECK(0.5 * wT.dot(one.angular_momentum()) == Approx(E0).epsilon(1e-9));
  CHECK(wT.norm() > 0.0);
  CHECK((wT - om).norm() > 0.01 * om.norm());  // it does tumble
  // The same flight asked in 20 000 small increments (steps of 0.01 mrad) agrees with one call (0.02 rad steps).
  double worst = 0.0;  // the orbital speed bound of the flight schedule holds all along
  for (int k = 1; k <= 20000; ++k) {
    const double t = T * k / 20000.0;
    for (std::size_t m = 0; m < 3; ++m) {
      const Vec3 b = fine.member_position(m, t) - fine.centre(t);
      worst = std::max(worst, fine.omega(t).cross(b).norm() / fine.max_orbital_speed(m));
    }
  }
  CHECK(worst <= 1.0 + 1e-9);
  const double angle = one.orientation(T).angularDistance(fine.orientation(T));
  CHECK(angle < 1e-7);
  // Positions and velocities follow: every member stays at its distance from the centre.
  for (std::size_t k = 0; k < 3; ++k)
    CHECK((one.member_position(k, T) - one.centre(T)).norm() == Approx(fit.offsets[k].norm()).epsilon(1e-12));
}

TEST_CASE("rigid flight: a tumbling dimer turns in closed form and obeys the Euler equations over a million radians", "[rigid]") {
  // Dimer along x with Ω off its principal axes: the axis precesses about L. The closed form must satisfy
  // dq/dt = ½ (0, Ω(q)) ⊗ q with Ω(q) = R I0⁻¹ Rᵀ L at any time, checked by central differences of 1 mrad up to
  // 1e6 rad (what a knocked-off dimer turns through in a microgravity flight; the RK4 of other bodies would need
  // 5e7 steps for it).
  const std::vector<Vec3> x{{-r, 0, 0}, {r, 0, 0}};
  const Vec3 om(3e4, 0.0, 4e4);
  State s = rigid_state(x, Vec3::Zero(), om);
  const auto fit = fit_rigid_motion(s.x, s.v, s.w, s.mass, s.radius);
  const RigidBody body(fit, Vec3::Zero(), 0.0, g);
  REQUIRE(body.symmetric_top());
  const double W = om.norm(), h = 1e-3 / W;
  double worst = 0.0;
  for (double turned : {0.0, 1.0, 137.0, 1e4, 1e6}) {
    const double t = turned / W + h;
    const Eigen::Quaterniond q = body.orientation(t), qp = body.orientation(t + h), qm = body.orientation(t - h);
    // q(t ± h) may come out as -q: take the representatives next to q.
    Eigen::Quaterniond p = qp, m = qm;
    if (p.dot(q) < 0) p.coeffs() *= -1.0;
    if (m.dot(q) < 0) m.coeffs() *= -1.0;
    Eigen::Quaterniond dq;
    dq.coeffs() = (p.coeffs() - m.coeffs()) / (2.0 * h);
    const Eigen::Quaterniond w2 = dq * q.conjugate();  // ½ (0, Ω)
    const Vec3 omega_num = 2.0 * w2.vec();
    worst = std::max(worst, (omega_num - body.omega(t)).norm() / W);
    // L is carried: I(t) Ω(t) = L, and the energy ½ Ω·L is kept.
    CHECK(0.5 * body.omega(t).dot(fit.L) == Approx(0.5 * fit.omega.dot(fit.L)).epsilon(1e-9));
  }
  INFO("largest |Ω from dq/dt - Ω(q)| / |Ω| = " << worst);
  CHECK(worst < 1e-6);  // the central difference's own error is ~(1e-3)²/6
  CHECK((body.omega(0.0) - om).norm() < 1e-12 * W);
  // The asymmetric body of the test above is not taken for a top.
  const std::vector<Vec3> y{{0, 0, 0}, {2 * r, 0, 0}, {0.6 * r, 1.9 * r, 0.4 * r}};
  State a = rigid_state(y, Vec3::Zero(), om);
  CHECK_FALSE(RigidBody(fit_rigid_motion(a.x, a.v, a.w, a.mass, a.radius), Vec3::Zero(), 0.0, g).symmetric_top());
}

TEST_CASE("rigid flight: the centre of mass is on the parabola", "[rigid]") {
  const std::vector<Vec3> x{{-r, 0, 0}, {r, 0, 0}};
  State s = rigid_state(x, Vec3(0.1, 0.0, 0.5), Vec3(0, 1e4, 0));
  const RigidBody body(fit_rigid_motion(s.x, s.v, s.w, s.mass, s.radius), Vec3(1, 2, 3), 0.25, g);
  const double tau = 0.07;
  const Vec3 expect = Vec3(1, 2, 3) + Vec3(0.1, 0.0, 0.5) * tau + 0.5 * tau * tau * g;
  CHECK((body.centre(0.25 + tau) - expect).norm() < 1e-15);
  CHECK((body.centre_velocity(0.25 + tau) - (Vec3(0.1, 0.0, 0.5) + tau * g)).norm() < 1e-15);
}
