#pragma once
// A bound cluster of spheres in free flight moved as one rigid body (the "rigid flight" skip, docs/deposition.md).
//
// Under uniform gravity alone the centre of mass moves on the parabola x_c(t) = x_c0 + v_c0 τ + ½ g τ², and gravity
// exerts no torque about it, so the angular momentum L about the centre of mass is constant in the space frame.
// The orientation R(t) (body frame = space frame at t0) then follows the torque-free Euler motion
//   Ω(t) = R I0⁻¹ Rᵀ L,   dq/dt = ½ (0, Ω) ⊗ q,
// with I0 the inertia tensor about the centre of mass at t0: Σ m (|b|² 1 − b bᵀ) + (2/5) m r² 1 over the members'
// offsets b. A symmetric top (a dimer, a straight chain, an equilateral triangle) turns in closed form (regular
// precession); any other body is integrated with RK4 on the unit quaternion in steps of at most 0.02 rad
// (renormalised each step), which keeps the orientation error below 1e-9 rad per radian turned
// (tests/core/test_rigid_body.cpp).
// Member k is at x_c + R b_k with velocity v_c + Ω × R b_k and spin Ω: the contacts between members are then at
// rest (no slip, rolling or twisting between them) and their springs are carried along by R.
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "dem/common/vec3.hpp"

namespace adem::core {

using Mat3 = Eigen::Matrix3d;

// The rigid motion closest to the members' state: the same momentum and angular momentum. The kinetic energy of
// the members splits exactly into that of the fit and that of the motion relative to it (which has zero momentum
// and zero angular momentum), so the fit never has more kinetic energy than the members.
struct RigidFit {
  double mass = 0.0;
  Vec3 x_c = Vec3::Zero(), v_c = Vec3::Zero();  // centre of mass (in the frame of the offsets' origin), its velocity
  Vec3 L = Vec3::Zero();                         // angular momentum about the centre of mass [kg m²/s]
  Mat3 inertia = Mat3::Zero();                   // inertia tensor about the centre of mass [kg m²]
  Vec3 omega = Vec3::Zero();                     // Ω = I⁻¹ L
  std::vector<Vec3> offsets;                     // b_k = x_k − x_c
  std::vector<double> radii, masses;
  double residual = 0.0;  // max over members of |v_k − v_c − Ω × b_k| and r_k |ω_k − Ω| [m/s]
  double kinetic_energy = 0.0;          // of the members [J]
  double rigid_kinetic_energy = 0.0;    // of the fit: ½ M v_c² + ½ Ω·L [J]
};

// x: positions (already unwrapped so that the members are nearest images of each other), v, w: velocities and
// spins, m, r: masses and radii (solid spheres, I = (2/5) m r²).
RigidFit fit_rigid_motion(const std::vector<Vec3>& x, const std::vector<Vec3>& v, const std::vector<Vec3>& w,
                          const std::vector<double>& m, const std::vector<double>& r);

class RigidBody {
 public:
  RigidBody() = default;
  // From a fit at time t0, with the centre of mass at x_c0 (space frame), under the uniform field g [m/s²].
  RigidBody(const RigidFit& fit, const Vec3& x_c0, double t0, const Vec3& gravity);

  double t0() const { return t0_; }
  double mass() const { return mass_; }
  const Vec3& angular_momentum() const { return L_; }
  // Radius of the sphere about the centre of mass that contains every member: max |b_k| + r_k.
  double bounding_radius() const { return bound_; }
  // A bound on the speed of member k about the centre of mass over the whole flight, from the conserved
  // rotational energy E = ½ Ω·L: |Ω| ≤ sqrt(2E / I_min) (I_min the smallest principal moment) gives
  // |Ω × b| ≤ sqrt(2E / I_min) |b|, and E ≥ ½ m_k |Ω × b_k|² gives |Ω × b_k| ≤ sqrt(2E / m_k); the smaller.
  double max_orbital_speed(std::size_t k) const;
  std::size_t size() const { return offsets_.size(); }

  Vec3 centre(double t) const;           // x_c(t) (not wrapped into the box)
  Vec3 centre_velocity(double t) const;  // v_c(t)

  // Two equal principal moments (within 1e-10): the orientation is in closed form.
  bool symmetric_top() const { return symmetric_; }
  // The orientation at t: in closed form for a symmetric top (any t), otherwise by RK4 (t ≥ the last t asked for:
  // the integration advances a cached state, so a body can be asked repeatedly at the current time without
  // redoing the whole flight).
  Eigen::Quaterniond orientation(double t) const;
  // Ω and dΩ/dt = −I⁻¹ (Ω × I Ω) at t, with I = R I0 Rᵀ.
  Vec3 omega(double t) const;
  Vec3 omega_dot(double t) const;

  // Member k at t: position (not wrapped), velocity (its spin is Ω), and the acceleration of its rigid motion
  // g + dΩ/dt × b + Ω × (Ω × b) (the net force per mass the other members and gravity exert on it).
  Vec3 member_position(std::size_t k, double t) const;
  Vec3 member_velocity(std::size_t k, double t) const;
  Vec3 member_acceleration(std::size_t k, double t) const;

 private:
  Vec3 omega_of(const Eigen::Quaterniond& q) const;
  void advance(double t) const;

  double mass_ = 0.0, t0_ = 0.0, bound_ = 0.0, max_spin_ = 0.0;
  std::vector<double> member_mass_;
  Vec3 x0_ = Vec3::Zero(), v0_ = Vec3::Zero(), g_ = Vec3::Zero(), L_ = Vec3::Zero();
  Mat3 inertia0_ = Mat3::Zero(), inertia0_inv_ = Mat3::Zero();
  std::vector<Vec3> offsets_;
  // A symmetric top turns in closed form (orientation()): the axis at t0, the unit L, the two rates [rad/s].
  bool symmetric_ = false;
  Vec3 axis0_ = Vec3::UnitZ(), L_hat_ = Vec3::UnitZ();
  double precession_rate_ = 0.0, spin_rate_ = 0.0;
  // The integration's cache for other bodies (the orientation is a function of t; caching it does not change the
  // body's state).
  mutable Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  mutable double t_q_ = 0.0;
};

}  // namespace adem::core
