#pragma once
// JKR adhesive elastic contact (Johnson, Kendall & Roberts 1971) in the dimensionless form of Marshall (2009),
// as used by Liu, Li & Chen:
//
//   F_C = (3/2)·π·ω·R                    critical (pull-off) force       [N]
//   a0  = (9·π·ω·R² / (2E))^(1/3)        zero-load contact radius        [m]
//   δ_C = a0² / (2·6^(1/3)·R)            critical overlap                [m]
//
//   with x = a/a0:   F_ne/F_C = 4x³ - 4x^(3/2)            (positive F_ne = repulsive)
//                    δ/δ_C    = 6^(1/3)·(2x² - (4/3)x^(1/2))
//
// R is the effective radius (r_i r_j/(r_i + r_j); sphere-plane: r_i), E the effective modulus
// 1/E = (1-σ_i²)/E_i + (1-σ_j²)/E_j, ω the work of adhesion (= 2γ; LAMMPS's "cohesion" is γ).
// The stable branch is x ≥ 6^(-2/3), i.e. δ ≥ -δ_C. Hysteresis (made at δ ≥ 0, broken at δ < -δ_C) lives in
// the normal-force stage (normal.hpp); the functions here are the reversible relations.
//
// a(δ) is the closed-form root of a quartic: with y = x^(1/2) and D = δ/(6^(1/3)δ_C),
//   y⁴ - (2/3)·y - D/2 = 0,
// solved by Ferrari's method through the resolvent cubic m³ + (D/2)·m - 1/18 = 0 (Cardano, one real root for
// D > -6^(-1/3)); then y = (s + sqrt(4/(3s) - s²))/2 with s = sqrt(2m). No iteration.
#include "dem/contact/constants.hpp"

namespace adem::contact::jkr {

// Characteristic scales of a JKR pair.
struct Scales {
  double F_C;      // [N]
  double a0;       // [m]
  double delta_C;  // [m]
};

// R: effective radius [m], E: effective modulus [Pa], omega: work of adhesion [J/m²] (> 0).
Scales scales(double R, double E, double omega);

// Dimensionless relations, x = a/a0.
inline double force_ratio(double x) { return 4.0 * x * x * x - 4.0 * x * std::sqrt(x); }         // F/F_C
inline double force_ratio_of_root(double y) { const double y3 = y * y * y; return 4.0 * y3 * (y3 - 1.0); }  // y = x^(1/2)
inline double overlap_ratio(double x) { return cbrt6 * (2.0 * x * x - 4.0 / 3.0 * std::sqrt(x)); }  // δ/δ_C

// Elastic + surface energy stored in the contact relative to the moment it was made (δ = 0 on approach),
// U/(F_C δ_C), with F = dU/dδ (equivalently F = -dU/dr for the centre distance r):
//   U(x) = 6^(1/3)·[ (16/5)x⁵ - (16/3)x^(7/2) + (4/3)x² ]_{x_snap}^{x}.
double energy_ratio(double x);

// x = a/a0 on the stable branch for d = δ/δ_C ≥ -1 (closed form). For d < -1 (no JKR solution) it returns the
// branch point 6^(-2/3); callers must have broken the contact there.
double contact_radius_ratio(double d);

// The same root from a starting point, for a contact followed step by step: y = sqrt(a/a0) by Newton's method on
// F(y) = y⁴ - (2/3)y - D/2 from y0 (the root of the contact's previous evaluation; 0 = none). F is convex and
// increasing on the branch, so the iteration is monotone after its first step and quadratic: it stops once a
// step is below 1e-8·y, which leaves an error of about 1.5·(step/y)²·y ≤ 2e-16·y. A settled or slowly moving
// contact needs one step (a division and four products) where the closed form waits on a cube root, four
// square roots and four divisions. Near the branch point F'(y) = 4y³ - 2/3 vanishes and Newton slows down, so
// below F' = 1 (x < 0.56, d < -0.68: a contact pulled apart), without a usable y0, or when four steps do not
// settle it (an impact's first steps), the closed form answers. Agrees with sqrt(contact_radius_ratio(d))
// within 1e-15 (tests/contact).
double contact_radius_root(double d, double y0);

// Energy lost in one approach–separation cycle of an undamped JKR contact: the work against adhesion from
// δ = 0 to the break at δ = -δ_C along the stable branch, W/(F_C δ_C) = U(x_break)/(F_C δ_C). It is what an
// impact must supply to rebound: v_stick = sqrt(2W/m*) (docs/physics.md).
double hysteresis_energy_ratio();

// Load-controlled inverse: x = a/a0 on the stable branch for a given normal load f = F_ne/F_C ≥ -1
// (two-particle equilibrium, equilibrium/). With u = x^(3/2), F/F_C = 4x³ - 4x^(3/2) reads 4u² - 4u - f = 0,
// whose stable (larger) root is u = (1 + sqrt(1 + f))/2, so x = u^(2/3). This is the paper's
// a³ = (3R/4E)[F + 3πωR + sqrt(6πωRF + (3πωR)²)] divided by a0³ = (3R/4E)·4F_C. The branch starts at the
// pull-off point f = -1, x = 2^(-2/3) (load control); for f < -1 (no equilibrium) it returns that point.
double contact_radius_ratio_from_load(double f);

}  // namespace adem::contact::jkr
