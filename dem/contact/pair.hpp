#pragma once
// Per-pair constants: everything the contact laws need that does not change during a contact, computed once
// per pair type from the material and the two spheres (or sphere and plane), outside the pair loop.
//
//   R     = r_i r_j/(r_i + r_j)            (plane: r_i)
//   E     = [(1-σ²)/E_p + (1-σ²)/E_p]⁻¹    effective modulus, same material on both sides
//   G     = [(2-σ)/G_p + (2-σ)/G_p]⁻¹,  G_p = E_p/(2(1+σ))
//   m*    = m_i m_j/(m_i + m_j)            (plane: m_i);  I* likewise with I = (2/5) m r²
//   F_C, a0, δ_C from jkr::scales(R, E, ω); zero when ω = 0 (Hertz)
//   ξ_crit = θ_crit·R, or the fixed critical rolling length if one is given
#include <limits>

#include "dem/contact/jkr.hpp"
#include "dem/contact/material.hpp"

namespace adem::contact {

struct PairConstants {
  // Geometry and inertia.
  double r_i = 0.0, r_j = 0.0;  // radii [m]; r_j = +inf for the plane
  bool plane = false;           // sphere–plane pair (j is the substrate: fixed, no rotation)
  double R = 0.0;               // effective radius [m]
  double m_eff = 0.0;           // reduced mass [kg]
  double I_eff = 0.0;           // reduced moment of inertia [kg m²]
  double inv_m_i = 0.0, inv_m_j = 0.0;  // inverse masses [1/kg]; 0 for the plane
  double inv_I_i = 0.0, inv_I_j = 0.0;  // inverse moments of inertia [1/(kg m²)]; 0 for the plane
  // Elasticity.
  double E = 0.0;  // effective Young's modulus [Pa]
  double G = 0.0;  // effective shear modulus [Pa]
  // Adhesion (JKR).
  double omega = 0.0;    // work of adhesion [J/m²]
  double F_C = 0.0;      // critical force (3/2)πωR [N]
  double a0 = 0.0;       // zero-load contact radius [m]
  double delta_C = 0.0;  // critical overlap [m]; a made contact survives down to δ = -δ_C
  // Dissipation.
  double alpha = 0.0;            // α(e) of the normal dashpot
  double rolling_damping = 0.0;  // damping ratio ζ_R of the rolling dashpot
  double rolling_friction = 0.0; // μ_r: the load part of the rolling yield, μ_r·R·F_ne (rolling.hpp)
  double twisting_damping = 0.0; // damping ratio ζ_Q floor of the twisting dashpot
  // Resistance limits.
  double friction = 0.0;               // μ_f
  double xi_crit = 0.0;                // critical rolling displacement [m]
  double twisting_limit_factor = 0.0;  // c in M_t,crit = c·a·F_crit
};

// Material and spheres must have been validated.
PairConstants make_pair(const Material& m, const Sphere& i, const Sphere& j);
PairConstants make_plane_pair(const Material& m, const Sphere& i);

}  // namespace adem::contact
