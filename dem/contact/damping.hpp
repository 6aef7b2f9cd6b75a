#pragma once
// Normal dissipation (Marshall 2009, Tsuji-type dashpot):
//   F_nd = η_N·dδ/dt   (dδ/dt > 0 on approach: the dashpot adds repulsion while approaching, attraction while
//                        separating; positive = repulsive like F_ne),
//   η_N  = α(e)·sqrt(m·K_N),   K_N = (4/3)·E·a,
//   α(e) = 1.2728 - 4.2783e + 11.087e² - 22.348e³ + 27.467e⁴ - 18.022e⁵ + 4.8218e⁶   (fit, 0 ≤ e < 1).
//
// Mass convention: m = 2·m*, with m* the reduced mass (m_i m_j/(m_i + m_j); sphere-plane: m_i). For equal
// spheres m = 2m* is the single-particle mass; with m = m* the fit would give e = 0.44, 0.62, 0.93 for requested
// 0.3, 0.5, 0.9 (docs/physics.md, "Normal dissipation"). The same 2m* keeps the restitution of a sphere-plane impact equal to e
// (tests/twobody/test_collision.cpp pins both).
// e = 1 means no dashpot: α = 0 exactly (the polynomial leaves 3·10⁻⁴ there).
#include <cmath>

namespace adem::contact::damping {

inline double alpha(double e) {
  if (e >= 1.0) return 0.0;
  return 1.2728 + e * (-4.2783 + e * (11.087 + e * (-22.348 + e * (27.467 + e * (-18.022 + e * 4.8218)))));
}

// η_N [kg/s] for the reduced mass m_eff [kg] and the normal stiffness K_N = (4/3)E·a [N/m].
inline double normal_coefficient(double alpha_e, double m_eff, double K_N) {
  return alpha_e * std::sqrt(2.0 * m_eff * K_N);
}

}  // namespace adem::contact::damping
