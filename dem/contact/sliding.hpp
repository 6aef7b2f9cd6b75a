#pragma once
// Sliding resistance: Cundall–Strack spring-dashpot with the Thornton–Yin adhesive Coulomb limit.
//   ξ_s ← R(ξ_s) + v_slip·dt           (R: rotation into the current tangent plane)
//   F_s  = -k_T·ξ_s - η_T·v_slip,      k_T = 8·G·a,  η_T = η_N
//   F_crit = μ_f·|F_ne + 2F_C|         (Thornton 1991; Thornton & Yin 1991; paper eq. fcrit)
//   |F_s| ≥ F_crit: the contact slips, F_s = F_crit·F_s/|F_s| and the spring is reset to carry it alone,
//                   ξ_s = -F_s/k_T.
// F_s is the tangential force on i [N]; j receives -F_s.
#include <cmath>

#include "dem/contact/history.hpp"

namespace adem::contact::sliding {

inline double stiffness(double G, double a) { return 8.0 * G * a; }

inline double critical_force(double friction, double F_ne, double F_C) { return friction * std::abs(F_ne + 2.0 * F_C); }

struct Result {
  Vec3 force = Vec3::Zero();
  bool slipping = false;
};

inline Result force(double k_T, double eta_T, double F_crit, const Vec3& n, const Vec3& v_slip, Vec3& spring,
                    double dt) {
  spring = rotate_into_tangent_plane(spring, n) + v_slip * dt;
  Result r;
  r.force = -k_T * spring - eta_T * v_slip;
  // |F| < F_crit for certain (the margin covers the rounding of both squares): no square root on the common path;
  // otherwise the test on |F| itself, so the outcome is the same as comparing the norms every time.
  const double f2 = r.force.squaredNorm();
  if (f2 < F_crit * F_crit * (1.0 - 1e-12)) return r;
  const double f = std::sqrt(f2);
  if (f >= F_crit && f > 0.0) {
    r.slipping = true;
    r.force *= F_crit / f;
    spring = k_T > 0.0 ? Vec3(-r.force / k_T) : Vec3::Zero();
  }
  return r;
}

}  // namespace adem::contact::sliding
