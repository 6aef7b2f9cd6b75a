#include "dem/contact/jkr.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace adem::contact::jkr {

Scales scales(double R, double E, double omega) {
  Scales s{};
  s.F_C = 1.5 * pi * omega * R;
  s.a0 = std::cbrt(9.0 * pi * omega * R * R / (2.0 * E));
  s.delta_C = s.a0 * s.a0 / (2.0 * cbrt6 * R);
  return s;
}

namespace {
// Cube root of a positive double: the exponent divided by 3 through the bit pattern (a guess within 4 %), two
// Halley steps y ← y(y³ + 2x)/(2y³ + x) (cubic convergence) and one Newton step: within 7e-16 of std::cbrt over
// 1e-10..1e10 (measured), about twice as fast as glibc's cbrt, which dominated the a(δ) inversion; the JKR
// round-trip tests (1e-12) run through it.
double cbrt_positive(double x) {
  double y = std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) / 3 + 0x2A9F7893782DA1CEull);
  for (int k = 0; k < 2; ++k) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y - (y * y * y - x) / (3.0 * y * y);
}

// Antiderivative of (F/F_C)·d(δ/δ_C)/dx: (4x³ - 4x^(3/2))·6^(1/3)(4x - (2/3)x^(-1/2)).
double energy_primitive(double x) {
  const double x2 = x * x;
  return cbrt6 * (16.0 / 5.0 * x2 * x2 * x - 16.0 / 3.0 * x2 * x * std::sqrt(x) + 4.0 / 3.0 * x2);
}
}  // namespace

double energy_ratio(double x) { return energy_primitive(x) - energy_primitive(jkr_x_snap); }

double hysteresis_energy_ratio() { return energy_ratio(jkr_x_break); }

double contact_radius_ratio(double d) {
  // Quartic y⁴ + p·y + q = 0 with p = -2/3, q = -D/2, D = d/6^(1/3).
  static const double inv_cbrt6 = 1.0 / cbrt6;
  const double D = d * inv_cbrt6;
  // Resolvent cubic m³ + P·m + Q = 0, P = D/2, Q = -1/18. Cardano: m = u + v, u³ = c = -Q/2 + sqrt(Δ),
  // v = -P/(3u), Δ = Q²/4 + P³/27 (Δ = 0 exactly at the branch point d = -1).
  const double P = 0.5 * D;
  const double disc = 1.0 / 1296.0 + P * P * P / 27.0;
  if (disc <= 0.0) return jkr_x_break;
  const double c = 1.0 / 36.0 + std::sqrt(disc);
  // The divisions are arranged off the chain of dependent operations (the engine waits for a(δ), so its latency
  // is its cost): v = -P/(3u) = -P·u²/(3c), with 1/(3c) computed while the cube root runs.
  const double inv_3c = 1.0 / (3.0 * c);
  const double u = cbrt_positive(c);
  const double v = -P * (u * u) * inv_3c;
  // For P ≥ 0 (compression) u + v cancels; u³ + v³ = 1/18 = (u + v)(u² - uv + v²) gives it without loss.
  const double m = P >= 0.0 ? (1.0 / 18.0) / (u * u + P / 3.0 + v * v) : u + v;
  // Ferrari: (y² + m)² = (s·y + 1/(3s))², s = sqrt(2m); the stable (largest) root of y² - s·y + m - 1/(3s) = 0.
  // 4/(3s) = 2s/(3m), with 1/(3m) computed while the square root runs.
  const double inv_3m = 1.0 / (3.0 * m);
  const double s = std::sqrt(2.0 * m);
  const double root = std::sqrt(std::max(0.0, 2.0 * s * inv_3m - s * s));
  const double y = 0.5 * (s + root);
  return std::max(y * y, jkr_x_break);
}

double contact_radius_root(double d, double y0) {
  static const double inv_cbrt6 = 1.0 / cbrt6;
  const double half_D = 0.5 * d * inv_cbrt6;
  double y = y0;
  if (std::isfinite(y) && y > 0.0)
    for (int k = 0; k < 4; ++k) {
      const double y3 = y * y * y;
      const double slope = 4.0 * y3 - 2.0 / 3.0;  // F'(y)
      if (!(slope >= 1.0)) break;                 // near the branch point (or NaN d): the closed form
      const double step = (y3 * y - 2.0 / 3.0 * y - half_D) / slope;
      y -= step;
      if (std::abs(step) <= 1e-8 * y) return y;
    }
  return std::sqrt(contact_radius_ratio(d));
}

double contact_radius_ratio_from_load(double f) {
  if (f <= -1.0) return jkr_x_min_force;  // (NaN propagates)
  const double u = 0.5 * (1.0 + std::sqrt(1.0 + f));  // u = x^(3/2)
  return std::cbrt(u * u);
}

}  // namespace adem::contact::jkr
