#include "dem/contact/timescales.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "dem/contact/damping.hpp"
#include "dem/contact/hertz.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/sliding.hpp"
#include "dem/contact/twisting.hpp"

namespace adem::contact {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

double period(double inertia, double stiffness) {
  return stiffness > 0.0 ? 2.0 * pi * std::sqrt(inertia / stiffness) : inf;
}

// Largest stable step of velocity Verlet for one damped mode.
double stable_step(double T, double zeta) {
  if (!std::isfinite(T)) return inf;
  const double w = 2.0 * pi / T;
  return 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / w;
}

}  // namespace

double TimeScales::shortest() const { return std::min({collision, normal, jkr, sliding, rolling, twisting}); }

TimeScales time_scales(const PairConstants& pc, NormalModel model, double impact_speed, double min_contact_radius) {
  TimeScales ts;
  const bool adhesive = model == NormalModel::jkr && pc.F_C > 0.0;
  const double v = impact_speed;
  // Hertz estimate of the deepest overlap of the impact; adhesion only deepens it a little at these speeds,
  // and the JKR equilibrium overlap bounds it from below.
  const double delta_impact = std::pow(15.0 * pc.m_eff * v * v / (16.0 * pc.E * std::sqrt(pc.R)), 0.4);
  static const double c_H = 0.8 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);  // (once: the adaptive step
                                                                                        // asks every step)
  ts.collision = v > 0.0 ? c_H * delta_impact / v : inf;  // (t_H ∝ v^(-1/5): no impact, no collision time)
  // The deepest state the periods must cover: the impact's, or the Hertz overlap δ = a²/R of the given radius.
  const double delta_max = std::max(delta_impact, min_contact_radius * min_contact_radius / pc.R);
  double a_max = std::sqrt(pc.R * delta_max);
  double K_jkr = 0.0;
  if (adhesive) {
    K_jkr = 1.8 * pc.F_C / (cbrt6 * pc.delta_C);
    a_max = std::max(a_max, pc.a0);
    ts.jkr = period(pc.m_eff, K_jkr);
  } else {
    ts.jkr = inf;
  }
  ts.normal = period(pc.m_eff, std::max(K_jkr, 2.0 * pc.E * a_max));

  const double lever_i = pc.r_i, lever_j = pc.plane ? 0.0 : pc.r_j;
  const double inv_mt = pc.inv_m_i + pc.inv_m_j + lever_i * lever_i * pc.inv_I_i + lever_j * lever_j * pc.inv_I_j;
  const double k_T = sliding::stiffness(pc.G, a_max);
  ts.sliding = period(1.0 / inv_mt, k_T);
  // The rolling spring at the impact's peak: the paper's adhesive part at a_max and the rolling-friction part at
  // the Hertz force of δ_max (rolling.hpp).
  const double k_r = (adhesive ? rolling::stiffness(pc.F_C, a_max / pc.a0) : 0.0) +
                     rolling::friction_stiffness(pc.rolling_friction, pc.R, hertz::force(pc.R, pc.E, delta_max),
                                                 pc.xi_crit);
  ts.rolling = period(pc.I_eff, k_r * pc.R);
  ts.twisting = period(pc.I_eff, 0.5 * k_T * a_max * a_max);

  // Damping ratio of each mode, ζ = c/(2·sqrt(inertia·stiffness)), with the dashpots of the composite at a_max.
  const double eta_N = damping::normal_coefficient(pc.alpha, pc.m_eff, 4.0 / 3.0 * pc.E * a_max);
  const double K_normal = std::max(K_jkr, 2.0 * pc.E * a_max);
  const double zeta_n = eta_N / (2.0 * std::sqrt(pc.m_eff * K_normal));
  const double zeta_jkr = adhesive ? eta_N / (2.0 * std::sqrt(pc.m_eff * K_jkr)) : 0.0;
  const double zeta_s = eta_N / (2.0 * std::sqrt(k_T / inv_mt));
  const double zeta_r = pc.rolling_damping;
  const double k_Q = 0.5 * k_T * a_max * a_max;
  const double eta_Q = twisting::damping_coefficient(pc.twisting_damping, eta_N, a_max, pc.I_eff, k_Q);
  const double zeta_q = eta_Q / (2.0 * std::sqrt(pc.I_eff * k_Q));
  ts.slowest_ringing = ts.collision;
  const std::pair<double, double> modes[] = {
      {ts.normal, zeta_n}, {ts.jkr, zeta_jkr}, {ts.sliding, zeta_s}, {ts.rolling, zeta_r}, {ts.twisting, zeta_q}};
  for (const auto& [T, zeta] : modes)
    if (std::isfinite(T) && zeta < 1.0) ts.slowest_ringing = std::max(ts.slowest_ringing, T);
  ts.stability_limit = std::min({stable_step(ts.normal, zeta_n), stable_step(ts.jkr, zeta_jkr),
                                 stable_step(ts.sliding, zeta_s), stable_step(ts.rolling, zeta_r),
                                 stable_step(ts.twisting, zeta_q)});
  return ts;
}

}  // namespace adem::contact
