#include "analysis/forces.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "dem/common/check.hpp"
#include "dem/common/error.hpp"

namespace adem::analysis {

namespace {

// Moments of T = (ln f, f) under q(f) ∝ f^θ e^{-rate f} on [lo, hi], by adaptive quadrature (QAGS copes with
// the integrable f^θ singularity at 0, QAGIU with the infinite range). The integrand is scaled by e^{-shift}
// with shift = max of its logarithm, so nothing overflows; the shift cancels in every moment and is kept in
// log_norm = ln ∫ q.
struct Moments {
  bool ok = false;
  double log_norm = 0.0;
  double mean_log = 0.0, mean_f = 0.0;
  double var_log = 0.0, var_f = 0.0, cov = 0.0;
};

struct Integrand {
  double theta, rate, shift;
  int which;  // 0: 1, 1: ln f, 2: f, 3: ln²f, 4: f ln f, 5: f²
};

double integrand(double f, void* data) {
  const auto* q = static_cast<const Integrand*>(data);
  if (!(f > 0.0)) return 0.0;
  const double lf = std::log(f);
  const double w = std::exp(q->theta * lf - q->rate * f - q->shift);
  switch (q->which) {
    case 0:
      return w;
    case 1:
      return w * lf;
    case 2:
      return w * f;
    case 3:
      return w * lf * lf;
    case 4:
      return w * f * lf;
    default:
      return w * f * f;
  }
}

struct GslWorkspace {
  GslWorkspace() : w(gsl_integration_workspace_alloc(limit)) {}
  ~GslWorkspace() { gsl_integration_workspace_free(w); }
  GslWorkspace(const GslWorkspace&) = delete;
  GslWorkspace& operator=(const GslWorkspace&) = delete;
  static constexpr std::size_t limit = 1000;
  gsl_integration_workspace* w;
};

Moments moments(double theta, double rate, double lo, double hi, GslWorkspace& ws) {
  Moments m;
  const bool infinite = std::isinf(hi);
  if (infinite && !(rate > 0.0)) return m;  // not normalisable
  if (lo == 0.0 && !(theta > -1.0)) return m;
  // shift = max of θ ln f - rate f over the range: at f* = θ/rate if inside, else at a finite end.
  double shift = -std::numeric_limits<double>::infinity();
  auto consider = [&](double f) {
    if (f > 0.0 && std::isfinite(f)) shift = std::max(shift, theta * std::log(f) - rate * f);
  };
  consider(lo);
  consider(hi);
  if (rate > 0.0 && theta / rate > lo && theta / rate < hi) consider(theta / rate);
  if (!std::isfinite(shift)) return m;
  std::array<double, 6> I{};
  for (int k = 0; k < 6; ++k) {
    Integrand q{theta, rate, shift, k};
    gsl_function fn{integrand, &q};
    double err = 0.0;
    const int status = infinite ? gsl_integration_qagiu(&fn, lo, 0.0, 1e-11, GslWorkspace::limit, ws.w,
                                                        &I[static_cast<std::size_t>(k)], &err)
                                : gsl_integration_qags(&fn, lo, hi, 0.0, 1e-11, GslWorkspace::limit, ws.w,
                                                       &I[static_cast<std::size_t>(k)], &err);
    if (status != GSL_SUCCESS && status != GSL_EROUND) return m;
  }
  if (!(I[0] > 0.0)) return m;
  m.log_norm = std::log(I[0]) + shift;
  m.mean_log = I[1] / I[0];
  m.mean_f = I[2] / I[0];
  m.var_log = I[3] / I[0] - m.mean_log * m.mean_log;
  m.cov = I[4] / I[0] - m.mean_log * m.mean_f;
  m.var_f = I[5] / I[0] - m.mean_f * m.mean_f;
  m.ok = std::isfinite(m.log_norm) && m.var_log >= 0.0 && m.var_f >= 0.0;
  return m;
}

std::string fmt(double v) { return check::format_value(v); }

}  // namespace

double quantile(std::vector<double> x, double q) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(x.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(pos));
  const double t = pos - static_cast<double>(k);
  return k + 1 < x.size() ? x[k] + t * (x[k + 1] - x[k]) : x[k];
}

Histogram linear_histogram(const std::vector<double>& x, double width) {
  Histogram h;
  h.samples = x.size();
  if (x.empty() || !(width > 0.0)) return h;
  const auto [mn, mx] = std::minmax_element(x.begin(), x.end());
  const auto k0 = static_cast<long>(std::floor(*mn / width));
  const auto k1 = static_cast<long>(std::floor(*mx / width));
  const auto bins = static_cast<std::size_t>(k1 - k0 + 1);
  h.count.assign(bins, 0);
  for (double v : x) {
    const auto b = static_cast<std::size_t>(std::clamp(static_cast<long>(std::floor(v / width)) - k0, 0L, k1 - k0));
    ++h.count[b];
  }
  const double n = static_cast<double>(x.size());
  for (std::size_t b = 0; b < bins; ++b) {
    const double lo = static_cast<double>(k0 + static_cast<long>(b)) * width;
    h.lo.push_back(lo);
    h.hi.push_back(lo + width);
    h.centre.push_back(lo + 0.5 * width);
    h.density.push_back(static_cast<double>(h.count[b]) / (n * width));
    h.error.push_back(std::sqrt(static_cast<double>(h.count[b])) / (n * width));
  }
  return h;
}

Histogram log_histogram(const std::vector<double>& x, int per_decade) {
  Histogram h;
  h.samples = x.size();
  if (per_decade <= 0) return h;
  double mn = std::numeric_limits<double>::infinity(), mx = 0.0;
  for (double v : x)
    if (v > 0.0) {
      mn = std::min(mn, v);
      mx = std::max(mx, v);
    }
  if (!(mx > 0.0)) return h;
  const double step = 1.0 / per_decade;  // in log10
  const auto k0 = static_cast<long>(std::floor(std::log10(mn) / step));
  const auto k1 = static_cast<long>(std::floor(std::log10(mx) / step));
  const auto bins = static_cast<std::size_t>(k1 - k0 + 1);
  h.count.assign(bins, 0);
  for (double v : x) {
    if (!(v > 0.0)) continue;
    const long k = static_cast<long>(std::floor(std::log10(v) / step));
    ++h.count[static_cast<std::size_t>(std::clamp(k - k0, 0L, k1 - k0))];
  }
  const double n = static_cast<double>(x.size());
  for (std::size_t b = 0; b < bins; ++b) {
    const double e = static_cast<double>(k0 + static_cast<long>(b)) * step;
    const double lo = std::pow(10.0, e), hi = std::pow(10.0, e + step);
    h.lo.push_back(lo);
    h.hi.push_back(hi);
    h.centre.push_back(std::sqrt(lo * hi));
    h.density.push_back(static_cast<double>(h.count[b]) / (n * (hi - lo)));
    h.error.push_back(std::sqrt(static_cast<double>(h.count[b])) / (n * (hi - lo)));
  }
  return h;
}

double fit_density(const GammaFit& g, double f) {
  if (!g.ok || f < g.lo || f > g.hi || f <= 0.0) return 0.0;
  return g.fraction * std::exp(g.theta * std::log(f) - g.rate * f - g.log_norm);
}

GammaFit fit_truncated_gamma(const std::vector<double>& x, double lo, double hi, std::optional<double> fix_theta,
                             std::optional<double> fix_rate) {
  GammaFit fit;
  fit.lo = lo;
  fit.hi = hi;
  if (!(lo >= 0.0) || !(hi > lo)) {
    fit.note = "invalid range [" + fmt(lo) + ", " + fmt(hi) + "]";
    return fit;
  }
  // Sufficient statistics of the samples in the range.
  double s_log = 0.0, s_f = 0.0;
  std::size_t n = 0;
  for (double v : x) {
    if (!(v >= lo && v <= hi) || !(v > 0.0)) continue;
    s_log += std::log(v);
    s_f += v;
    ++n;
  }
  fit.samples = n;
  fit.fraction = x.empty() ? 0.0 : static_cast<double>(n) / static_cast<double>(x.size());
  if (n < min_fit_samples) {
    fit.note = std::to_string(n) + " samples in [" + fmt(lo) + ", " + fmt(hi) + "], fewer than " +
               std::to_string(min_fit_samples);
    return fit;
  }
  const double nn = static_cast<double>(n);
  const double mean_log = s_log / nn, mean_f = s_f / nn;
  const bool free_theta = !fix_theta, free_rate = !fix_rate;
  double theta = fix_theta.value_or(0.0);
  // Start: uniform on a finite range; the exponential MLE 1/(mean - lo) on an infinite one.
  double rate = fix_rate.value_or(std::isinf(hi) ? 1.0 / std::max(mean_f - lo, 1e-300) : 0.0);

  GslWorkspace ws;
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  // Per-sample log-likelihood ℓ = θ·mean(ln f) - rate·mean(f) - ln Z(θ, rate).
  auto loglik = [&](double t, double r, Moments& m) {
    m = moments(t, r, lo, hi, ws);
    return m.ok ? t * mean_log - r * mean_f - m.log_norm : -std::numeric_limits<double>::infinity();
  };
  Moments m;
  double l = loglik(theta, rate, m);
  bool converged = false;
  for (int it = 0; it < 100 && m.ok; ++it) {
    // Gradient and Hessian of ℓ in (θ, rate); H = -Cov[(ln f, -f)].
    const double g0 = free_theta ? mean_log - m.mean_log : 0.0;
    const double g1 = free_rate ? -(mean_f - m.mean_f) : 0.0;
    double d0 = 0.0, d1 = 0.0;
    if (free_theta && free_rate) {
      // Newton step Δ = Cov⁻¹-like solve of [Var ln, -Cov; -Cov, Var f] Δ = g.
      const double a = m.var_log, b = -m.cov, c = m.var_f;
      const double det = a * c - b * b;
      if (!(det > 0.0)) break;
      d0 = (c * g0 - b * g1) / det;
      d1 = (a * g1 - b * g0) / det;
    } else if (free_theta) {
      if (!(m.var_log > 0.0)) break;
      d0 = g0 / m.var_log;
    } else if (free_rate) {
      if (!(m.var_f > 0.0)) break;
      d1 = g1 / m.var_f;
    }
    // Newton decrement λ² = gᵀ S⁻¹ g; n·λ² is the squared distance to the maximum in units of the standard
    // errors, so stop when it is below 1e-10 (within 1e-5 σ): scale-free.
    const double distance2 = nn * (g0 * d0 + g1 * d1);
    if (distance2 < 1e-10) {
      converged = true;
      break;
    }
    double step = 1.0;
    Moments m_new;
    double l_new = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 40; ++k, step *= 0.5) {
      l_new = loglik(theta + step * d0, rate + step * d1, m_new);
      if (l_new >= l - 1e-15) break;
    }
    if (!(l_new >= l - 1e-15)) {
      converged = distance2 < 1e-4;  // the line search is lost in the quadrature noise: within 0.01 σ is done
      break;
    }
    theta += step * d0;
    rate += step * d1;
    l = l_new;
    m = m_new;
  }
  gsl_set_error_handler(old_handler);
  if (!converged || !m.ok) {
    fit.note = "maximum-likelihood fit did not converge";
    return fit;
  }
  // Covariance of the estimates: (n·Cov_model)⁻¹ over the free parameters (rate enters as -f).
  fit.ok = true;
  fit.theta = theta;
  fit.rate = rate;
  fit.log_norm = m.log_norm;
  if (free_theta && free_rate) {
    const double a = m.var_log, b = -m.cov, c = m.var_f;
    const double det = a * c - b * b;
    fit.theta_error = std::sqrt(c / det / nn);
    fit.rate_error = std::sqrt(a / det / nn);
    // (n·S)⁻¹ with S = [a b; b c] has off-diagonal -b/det: corr(θ̂, rate) = Cov(ln f, f)/sqrt(a c).
    fit.correlation = m.cov / std::sqrt(a * c);
  } else if (free_theta) {
    fit.theta_error = std::sqrt(1.0 / (nn * m.var_log));
  } else {
    fit.rate_error = std::sqrt(1.0 / (nn * m.var_f));
  }
  return fit;
}

TailFits fit_tails(const std::vector<double>& f, std::optional<FitRange> small, std::optional<FitRange> large) {
  TailFits t;
  t.small_automatic = !small;
  t.large_automatic = !large;
  t.small_range = small.value_or(FitRange{0.0, quantile(f, small_force_quantile)});
  t.large_range = large.value_or(FitRange{quantile(f, large_force_quantile), std::numeric_limits<double>::infinity()});
  t.small = fit_truncated_gamma(f, t.small_range.lo, t.small_range.hi);
  t.small_pure = fit_truncated_gamma(f, t.small_range.lo, t.small_range.hi, std::nullopt, 0.0);
  t.large = fit_truncated_gamma(f, t.large_range.lo, t.large_range.hi);
  t.large_pure = fit_truncated_gamma(f, t.large_range.lo, t.large_range.hi, 0.0, std::nullopt);
  return t;
}

ForceAnalysis analyse_forces(const Packing& p, const ForceOptions& o) {
  check::positive("force_bin_width", o.bin_width);
  if (o.per_decade <= 0) throw InputError("force_bins_per_decade", "must be > 0, got " + std::to_string(o.per_decade));
  for (const auto* r : {&o.small, &o.large})
    if (*r && (!((*r)->lo >= 0.0) || !((*r)->hi > (*r)->lo)))
      throw InputError("fit_range", "must be LO,HI with 0 <= LO < HI (units of the mean force), got " + fmt((*r)->lo) +
                                        "," + fmt((*r)->hi));
  ForceAnalysis a;
  if (!p.contacts) {
    a.note = "no contact list in the input (force analysis needs packing.h5)";
    return a;
  }
  std::vector<double> fn, ft;
  for (const Contact& c : *p.contacts) {
    if (c.j < 0 && !o.include_floor) continue;
    fn.push_back(c.normal_force);
    ft.push_back(c.tangential_force.norm());
  }
  a.contacts = fn.size();
  if (fn.empty()) {
    a.note = "no particle-particle contacts in the contact list";
    return a;
  }
  auto mean_abs = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += std::abs(x);
    return s / static_cast<double>(v.size());
  };
  auto unsigned_dist = [&](const std::vector<double>& raw, const char* what) {
    ForceDistribution d;
    d.mean_magnitude = mean_abs(raw);
    if (!(d.mean_magnitude > 0.0)) {
      d.note = std::string("all ") + what + " forces are zero";
      return d;
    }
    d.available = true;
    for (double x : raw) d.values.push_back(std::abs(x) / d.mean_magnitude);
    d.linear = linear_histogram(d.values, o.bin_width);
    d.log = log_histogram(d.values, o.per_decade);
    d.fits = fit_tails(d.values, o.small, o.large);
    return d;
  };
  a.normal = unsigned_dist(fn, "normal");
  a.tangential = unsigned_dist(ft, "tangential");
  ForceDistribution& s = a.signed_normal;
  s.mean_magnitude = a.normal.mean_magnitude;
  if (s.mean_magnitude > 0.0) {
    s.available = true;
    std::size_t attractive = 0;
    for (double x : fn) {
      const double f = -x / s.mean_magnitude;  // paper sign: positive = attractive
      s.values.push_back(f);
      if (f > 0.0) ++attractive;
    }
    s.linear = linear_histogram(s.values, o.bin_width);
    a.attractive_fraction = static_cast<double>(attractive) / static_cast<double>(fn.size());
  }
  a.available = a.normal.available;
  return a;
}

}  // namespace adem::analysis
