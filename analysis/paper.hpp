#pragma once
// The paper's numbers (Liu, Li & Chen; its Tables 1 and 3 and the fits and values of §3 and the conclusions), in one
// place for the figures, the calibration, the validation cases and the reports (docs/reproduction.md compares).
#include <array>

namespace adem::analysis::paper {

// Table 1: the box sensitivity (U0 = 0.5 m/s, ω = 30 mJ/m²; N = 1000 at L = 20 r_p, 4000 at 40 r_p).
struct Table1Row {
  const char* label;
  double radius;  // r_p [m]
  double box_in_radii;
  double volume_fraction, coordination;
};
inline constexpr std::array<Table1Row, 6> table1{{{"r1-L20", 1e-6, 20, 0.155, 2.24},
                                                   {"r1-L40", 1e-6, 40, 0.157, 2.25},
                                                   {"r5-L20", 5e-6, 20, 0.265, 2.80},
                                                   {"r5-L40", 5e-6, 40, 0.270, 2.76},
                                                   {"r10-L20", 10e-6, 20, 0.372, 3.18},
                                                   {"r10-L40", 10e-6, 40, 0.375, 3.19}}};

// Table 3: the seven cases, by Ad (the paper gives no scene; validation/plans/table3.toml holds ours), with the
// normal fit of P(Z) (mean, variance).
struct Table3Row {
  const char* label;
  double ad, volume_fraction, coordination, fit_mean, fit_variance;
};
inline constexpr std::array<Table3Row, 7> table3{{{"a", 48, 0.155, 2.24, 2.166, 0.841},
                                                   {"b", 9.6, 0.265, 2.80, 2.738, 0.992},
                                                   {"c", 4.8, 0.372, 3.18, 3.035, 1.109},
                                                   {"d", 2.4, 0.436, 3.49, 3.319, 1.136},
                                                   {"e", 0.96, 0.536, 4.11, 3.761, 1.274},
                                                   {"f", 2.5e-4, 0.642, 4.77, 4.505, 1.272},
                                                   {"g", 8.9e-5, 0.641, 5.69, 5.648, 1.334}}};

// §3.1: φ_RCP - φ = α Ad^λ with φ_RCP = 0.64.
inline constexpr double phi_rcp = 0.64, alpha = 0.134, alpha_error = 0.005, lambda = 0.513, lambda_error = 0.016;
// §3.2: Z = a - b log10(Ad) for Ad > 1.
inline constexpr double z_a = 3.915, z_b = 1.113;
// §3.4: P(f) ~ f^θ at small f, exp(-β f) at large f.
inline constexpr double theta_normal = 0.879, beta_normal = 0.839, theta_tangential = 0.848, beta_tangential = 0.888;
// §3.1, §3.2 and the conclusions: the asymptote (Ad > 100) and the regime boundaries in Ad.
inline constexpr double lowest_volume_fraction = 0.128, asymptotic_volume_fraction = 0.125, lowest_coordination = 2.09;
inline constexpr double rcp_ad_upper = 0.01, rlp_ad_upper = 1.0, adhesion_ad_upper = 20.0;

}  // namespace adem::analysis::paper
