#pragma once
// Rolling resistance (Dominik & Tielens 1995; Marshall 2009; paper eqs. vl, mr, kr):
//   v_L  = -R·(Ω_i - Ω_j) × n            rolling velocity [m/s]
//   ξ_r ← R(ξ_r) + v_L·dt                rolling displacement, in the tangent plane [m]
//   k_r  = 4·F_C·(a/a0)^(3/2) + μ_r·R·F_ne⁺/ξ_crit   [N = N·m per m]
//   M_r  = n × (k_r·ξ_r + η_R·v_L)       torque on i [N·m]; j receives -M_r (a pure couple)
//   |ξ_r| > ξ_crit (= θ_crit·R): plastic rolling; ξ_r is rescaled to length ξ_crit and M_r = n × k_r·ξ_r.
// The second part of k_r is rolling friction, an addition to the paper's law (docs/physics.md, default μ_r = 0): a
// yield torque μ_r·R·F_ne (F_ne > 0, compressive) reached at the same ξ_crit. The paper's part vanishes without
// adhesion (F_C = 0), and a non-adhesive sphere would roll on a flat floor for ever; with it the yield torque of a
// loaded contact is that of the rolling-friction models of LAMMPS (rolling sds), LIGGGHTS (epsd) and MercuryDPM.
// Sign: with ξ_r built from v_L, n × ξ_r = -R·(Ω_rel)_⊥·dt, so M_r opposes the relative rolling of i on j.
// η_R is the rolling dashpot, an addition to the paper's law (docs/physics.md): viscous damping of the contact's
// rolling mode (rotational stiffness k_r·R, inertia I*) with damping ratio ζ_R, η_R·R = 2ζ_R·sqrt(I*·k_r·R),
// i.e. η_R = 2ζ_R·sqrt(I*·k_r/R). Default ζ_R = 1 (critical).
#include <cmath>

#include "dem/contact/history.hpp"

namespace adem::contact::rolling {

// x = a/a0.
inline double stiffness(double F_C, double x) { return 4.0 * F_C * x * std::sqrt(x); }

// The rolling-friction part: μ_r·R·max(F_ne, 0)/ξ_crit (0 without rolling friction).
inline double friction_stiffness(double mu_r, double R, double F_ne, double xi_crit) {
  return mu_r > 0.0 && F_ne > 0.0 ? mu_r * R * F_ne / xi_crit : 0.0;
}

inline double damping_coefficient(double zeta, double I_eff, double k_r, double R) {
  return 2.0 * zeta * std::sqrt(I_eff * k_r / R);
}

struct Result {
  Vec3 torque = Vec3::Zero();  // on i
  bool plastic = false;
};

inline Result torque(double k_r, double eta_R, double xi_crit, double R, const Vec3& n, const Vec3& omega_rel,
                     Vec3& spring, double dt) {
  const Vec3 v_L = -R * omega_rel.cross(n);
  spring = rotate_into_tangent_plane(spring, n) + v_L * dt;
  Result r;
  // Within the yield for certain (margin as in sliding.hpp): no square root on the common path.
  const double xi2 = spring.squaredNorm();
  const double xi = xi2 < xi_crit * xi_crit * (1.0 - 1e-12) ? 0.0 : std::sqrt(xi2);
  if (xi > xi_crit) {
    r.plastic = true;
    spring *= xi_crit / xi;
    r.torque = n.cross(k_r * spring);
  } else {
    r.torque = n.cross(k_r * spring + eta_R * v_L);
  }
  return r;
}

}  // namespace adem::contact::rolling
