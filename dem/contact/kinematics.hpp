#pragma once
// Relative kinematics of a contact, the input of the contact laws.
//
// Convention (paper §2.1): n = (x_j - x_i)/|x_j - x_i| points from i to j; δ = r_i + r_j - |x_j - x_i| > 0 in
// compression. The contact point sits at the middle of the overlap: at distance l_i = r_i - δ/2 from i's
// centre along n and l_j = r_j - δ/2 from j's centre along -n (l_i + l_j = |x_j - x_i|).
//   dδ/dt  = (v_i - v_j)·n                                 > 0 while approaching
//   v_c    = v_i - v_j + (l_i Ω_i + l_j Ω_j) × n           contact-point velocity of i relative to j
//   v_slip = v_c - (v_c·n) n                               sliding velocity (tangent plane)
//   Ω_rel  = Ω_i - Ω_j                                      rolling and twisting rates derive from it
// A plane is body j with zero velocity and spin; n is then minus the plane's outward normal.
//
// Two approach rates. Velocity Verlet evaluates the force at x_(n+1) with the half-step velocity v_(n+1/2), and
// δ_(n+1) - δ_n = δ̇·dt holds for that velocity: the springs, the energy bookkeeping and the spring increments
// use `delta_rate`. The normal dashpot F_nd = η_N·δ̇ should see the rate at t_(n+1) itself; fed the half-step
// rate it lags by dt/2 and the restitution error is first order in dt (sphere-sphere at 3 m/s, case a material:
// -2.8 % at the fraction 0.02). `damping_rate` is the end-of-step rate predicted with the last
// acceleration, v_(n+1/2) + a_n·dt/2 = v_(n+1) + O(dt²) (the predictor of Groot & Warren's modified velocity
// Verlet, J. Chem. Phys. 107, 4423 (1997), with λ = 1); the caller adds that prediction (add_predicted_rate),
// otherwise it equals delta_rate. The tangential, rolling and twisting dashpots keep the half-step velocity.
#include "dem/common/vec3.hpp"

namespace adem::contact {

struct Kinematics {
  Vec3 n = Vec3::Zero();
  double delta = 0.0;
  double delta_rate = 0.0;
  double damping_rate = 0.0;
  Vec3 v_slip = Vec3::Zero();
  Vec3 omega_rel = Vec3::Zero();
  double lever_i = 0.0;
  double lever_j = 0.0;
};

// d = x_j - x_i (minimum image in periodic boxes), distance = |d| > 0.
inline Kinematics sphere_sphere(const Vec3& d, double distance, const Vec3& v_i, const Vec3& v_j,
                                const Vec3& w_i, const Vec3& w_j, double r_i, double r_j) {
  Kinematics k;
  k.n = d / distance;
  k.delta = r_i + r_j - distance;
  k.lever_i = r_i - 0.5 * k.delta;
  k.lever_j = r_j - 0.5 * k.delta;
  const Vec3 dv = v_i - v_j;
  k.delta_rate = k.damping_rate = dv.dot(k.n);
  const Vec3 vc = dv + (k.lever_i * w_i + k.lever_j * w_j).cross(k.n);
  k.v_slip = vc - vc.dot(k.n) * k.n;
  k.omega_rel = w_i - w_j;
  return k;
}

// Sphere above a fixed plane: height = signed distance of the centre from the plane along the plane's outward
// unit normal `up`.
inline Kinematics sphere_plane(double height, const Vec3& up, const Vec3& v_i, const Vec3& w_i, double r_i) {
  Kinematics k;
  k.n = -up;
  k.delta = r_i - height;
  k.lever_i = r_i - 0.5 * k.delta;
  k.lever_j = 0.0;
  k.delta_rate = k.damping_rate = v_i.dot(k.n);
  const Vec3 vc = v_i + (k.lever_i * w_i).cross(k.n);
  k.v_slip = vc - vc.dot(k.n) * k.n;
  k.omega_rel = w_i;
  return k;
}

// The velocity change of the second half kick still to come, predicted from the last forces: kick_i = F_i·dt/(2m_i)
// of body i (zero for a body that does not move), likewise for j (zero for a plane).
inline void add_predicted_rate(Kinematics& k, const Vec3& kick_i, const Vec3& kick_j) {
  k.damping_rate += (kick_i - kick_j).dot(k.n);
}

}  // namespace adem::contact
