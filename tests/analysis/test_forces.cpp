// Force distributions and tail fits (issue 4, acceptance 2): samples from p(f) ∝ f^θ e^{-βf} are fitted back
// within 5 % for 10^5 samples, and the reported uncertainties cover the truth (also checked as a coverage
// fraction over many replicas).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "analysis/forces.hpp"
#include "dem/common/error.hpp"
#include "fixtures.hpp"

using namespace adem::analysis;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// f ~ Gamma(shape θ + 1, rate β): density ∝ f^θ e^{-βf}.
std::vector<double> gamma_samples(double theta, double beta, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::gamma_distribution<double> g(theta + 1.0, 1.0 / beta);
  std::vector<double> x(n);
  for (auto& v : x) v = g(rng);
  return x;
}
}  // namespace

// fit_density is the fitted P(f) in the histograms' normalisation: over its range it integrates to the share of the
// samples in that range (the third of them below Q(1/3)), and at a point it matches the gamma density the samples
// were drawn from (to the fit's error); outside the range it is 0.
TEST_CASE("analysis: a tail fit's density integrates to its share of the samples and follows the source", "[analysis][forces]") {
  const auto x = gamma_samples(0.879, 0.839, 100000, 4);
  const TailFits t = fit_tails(x);
  REQUIRE(t.small.ok);
  const GammaFit& g = t.small;
  const int n = 20000;
  double integral = 0.0;
  for (int k = 0; k < n; ++k) {  // midpoint rule on (lo, hi]
    const double f = g.lo + (g.hi - g.lo) * (k + 0.5) / n;
    integral += fit_density(g, f) * (g.hi - g.lo) / n;
  }
  CHECK(integral == Approx(g.fraction).epsilon(2e-3));
  CHECK(g.fraction == Approx(1.0 / 3.0).epsilon(1e-3));
  CHECK(fit_density(g, 1.1 * g.hi) == 0.0);
  // The source density of f^θ e^{-βf} (θ = 0.879, β = 0.839) at f = hi/2, normalised: β^(θ+1) f^θ e^{-βf} / Γ(θ+1).
  const double f = 0.5 * g.hi, th = 0.879, be = 0.839;
  const double source = std::pow(be, th + 1.0) * std::pow(f, th) * std::exp(-be * f) / std::tgamma(th + 1.0);
  CHECK(fit_density(g, f) == Approx(source).epsilon(0.03));
}

TEST_CASE("analysis: tail fits recover theta and beta of f^theta exp(-beta f) from 1e5 samples", "[analysis][forces]") {
  // The paper's normal- and tangential-force exponents, on raw (unnormalised) and mean-normalised samples.
  struct Case {
    double theta, beta;
    unsigned seed;
  };
  for (const Case c : {Case{0.879, 0.839, 1}, Case{0.848, 0.888, 2}, Case{0.3, 1.5, 3}}) {
    const auto x = gamma_samples(c.theta, c.beta, 100000, c.seed);
    const TailFits t = fit_tails(x);
    REQUIRE(t.small.ok);
    REQUIRE(t.large.ok);
    INFO("theta " << c.theta << ": " << t.small.theta << " +- " << t.small.theta_error << " on (0, " << t.small_range.hi
                  << "], " << t.small.samples << " samples");
    INFO("beta " << c.beta << ": " << t.large.rate << " +- " << t.large.rate_error << " on [" << t.large_range.lo
                 << ", inf), " << t.large.samples << " samples");
    CHECK(std::abs(t.small.theta / c.theta - 1.0) < 0.05);
    CHECK(std::abs(t.large.rate / c.beta - 1.0) < 0.05);
    CHECK(std::abs(t.small.theta - c.theta) < 3.0 * t.small.theta_error);
    CHECK(std::abs(t.large.rate - c.beta) < 3.0 * t.large.rate_error);
    // The straight-line ("pure") fits are biased by the other factor: the power law sees the e^{-βf} curvature,
    // the exponential sees the f^θ prefactor (its local slope is β - θ/f).
    CHECK(t.small_pure.theta < t.small.theta);
    CHECK(t.large_pure.rate < t.large.rate);
    WARN("theta " << c.theta << " -> " << t.small.theta << " +- " << t.small.theta_error << " (pure power law "
                  << t.small_pure.theta << "); beta " << c.beta << " -> " << t.large.rate << " +- "
                  << t.large.rate_error << " (pure exponential " << t.large_pure.rate << ")");

    // Normalised by the mean (what the analysis does): β scales with the mean, θ does not.
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    std::vector<double> f;
    for (double v : x) f.push_back(v / mean);
    const TailFits tn = fit_tails(f);
    CHECK_THAT(tn.small.theta, WithinRel(t.small.theta, 1e-6));
    CHECK_THAT(tn.large.rate, WithinRel(t.large.rate * mean, 1e-6));
  }
}

TEST_CASE("analysis: tail-fit standard errors are honest: coverage over replicas", "[analysis][forces]") {
  const double theta = 0.879, beta = 0.839;
  const int replicas = 200;
  int in_theta = 0, in_beta = 0;
  for (int k = 0; k < replicas; ++k) {
    const auto x = gamma_samples(theta, beta, 2000, 1000u + static_cast<unsigned>(k));
    const TailFits t = fit_tails(x);
    INFO("replica " << k << ": " << t.small.note << " / " << t.large.note);
    REQUIRE(t.small.ok);
    REQUIRE(t.large.ok);
    in_theta += std::abs(t.small.theta - theta) < t.small.theta_error;
    in_beta += std::abs(t.large.rate - beta) < t.large.rate_error;
  }
  // A 1σ interval covers 68.3 %; the binomial spread over 200 replicas is ±3.3 %.
  const double ct = static_cast<double>(in_theta) / replicas, cb = static_cast<double>(in_beta) / replicas;
  WARN("1-sigma coverage over " << replicas << " replicas of 2000 samples: theta " << ct << ", beta " << cb);
  CHECK(ct > 0.58);
  CHECK(ct < 0.78);
  CHECK(cb > 0.58);
  CHECK(cb < 0.78);
}

TEST_CASE("analysis: 1e5-sample fits land within 5 % in most replicas", "[analysis][forces]") {
  // With 1e5 samples the standard errors are ≈ 2.8 % (θ) and 2.2 % (β), so 5 % is a ~2σ goal: count it.
  int ok_theta = 0, ok_beta = 0;
  const int replicas = 20;
  for (int k = 0; k < replicas; ++k) {
    const auto x = gamma_samples(0.879, 0.839, 100000, 5000u + static_cast<unsigned>(k));
    const TailFits t = fit_tails(x);
    ok_theta += t.small.ok && std::abs(t.small.theta / 0.879 - 1.0) < 0.05;
    ok_beta += t.large.ok && std::abs(t.large.rate / 0.839 - 1.0) < 0.05;
  }
  WARN("within 5 % in " << ok_theta << "/" << replicas << " (theta) and " << ok_beta << "/" << replicas
                        << " (beta) replicas of 1e5 samples");
  CHECK(ok_theta >= 16);
  CHECK(ok_beta >= 17);
}

TEST_CASE("analysis: truncated fits: pure power law and exponential have their closed-form MLEs", "[analysis][forces]") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // p(f) = (θ+1) f^θ on (0, 1]: f = U^(1/(θ+1)); MLE θ+1 = n / Σ ln(1/f), se = (θ+1)/√n.
  const double theta = 0.6;
  std::vector<double> x(20000);
  double s = 0.0;
  for (auto& v : x) {
    v = std::pow(u(rng), 1.0 / (theta + 1.0));
    s += -std::log(v);
  }
  const GammaFit f = fit_truncated_gamma(x, 0.0, 1.0, std::nullopt, 0.0);
  REQUIRE(f.ok);
  const double mle = static_cast<double>(x.size()) / s - 1.0;
  CHECK_THAT(f.theta, WithinAbs(mle, 1e-4 * f.theta_error));
  CHECK_THAT(f.theta_error, WithinRel((mle + 1.0) / std::sqrt(static_cast<double>(x.size())), 1e-6));
  // Shifted exponential on [lo, ∞): rate = 1/(mean - lo), se = rate/√n.
  std::exponential_distribution<double> e(2.0);
  std::vector<double> y(20000);
  double m = 0.0;
  for (auto& v : y) {
    v = 0.5 + e(rng);
    m += v;
  }
  m /= static_cast<double>(y.size());
  const GammaFit g = fit_truncated_gamma(y, 0.5, std::numeric_limits<double>::infinity(), 0.0, std::nullopt);
  REQUIRE(g.ok);
  CHECK_THAT(g.rate, WithinAbs(1.0 / (m - 0.5), 1e-4 * g.rate_error));
  CHECK_THAT(g.rate_error, WithinRel(g.rate / std::sqrt(static_cast<double>(y.size())), 1e-6));
  // Too few samples in range: not ok, with a reason.
  const GammaFit none = fit_truncated_gamma(y, 100.0, 200.0);
  CHECK_FALSE(none.ok);
  CHECK_FALSE(none.note.empty());
}

TEST_CASE("analysis: histograms are normalised densities", "[analysis][forces]") {
  const auto x = gamma_samples(0.879, 0.839, 5000, 4);
  const Histogram lin = linear_histogram(x, 0.1);
  const Histogram lg = log_histogram(x, 10);
  double a = 0.0, b = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < lin.count.size(); ++k) {
    a += lin.density[k] * (lin.hi[k] - lin.lo[k]);
    n += lin.count[k];
  }
  for (std::size_t k = 0; k < lg.count.size(); ++k) b += lg.density[k] * (lg.hi[k] - lg.lo[k]);
  CHECK(n == x.size());
  CHECK_THAT(a, WithinAbs(1.0, 1e-12));
  CHECK_THAT(b, WithinAbs(1.0, 1e-12));
  CHECK_THAT(lg.hi[0] / lg.lo[0], WithinRel(std::pow(10.0, 0.1), 1e-12));
  CHECK_THAT(quantile({3.0, 1.0, 2.0, 4.0}, 0.5), WithinAbs(2.5, 1e-15));
}

TEST_CASE("analysis: force analysis: sign flip to the paper's convention, normalisation by the mean", "[analysis][forces]") {
  adem::analysis::Packing p = fixtures::simple_cubic(4, 4, 3, 0.5);
  std::vector<Contact> cs;
  // Normal forces in the file's sign: +3 (repulsive) and -1 (attractive); a floor contact ignored by default.
  Contact c;
  c.i = 0;
  c.j = 1;
  c.normal_force = 3.0;
  c.tangential_force = adem::Vec3(0.0, 4.0, 0.0);
  cs.push_back(c);
  c.i = 1;
  c.j = 2;
  c.normal_force = -1.0;
  c.tangential_force = adem::Vec3(0.0, 0.0, 0.0);
  cs.push_back(c);
  c.i = 3;
  c.j = -1;
  c.normal_force = 100.0;
  cs.push_back(c);
  p.contacts = cs;
  validate(p);
  const ForceAnalysis a = analyse_forces(p);
  REQUIRE(a.available);
  CHECK(a.contacts == 2u);
  CHECK_THAT(a.normal.mean_magnitude, WithinRel(2.0, 1e-15));
  CHECK_THAT(a.signed_normal.values[0], WithinRel(-1.5, 1e-15));  // repulsive → negative
  CHECK_THAT(a.signed_normal.values[1], WithinRel(0.5, 1e-15));   // attractive → positive
  CHECK_THAT(a.attractive_fraction, WithinRel(0.5, 1e-15));
  CHECK_THAT(a.tangential.values[0], WithinRel(2.0, 1e-15));
  CHECK_FALSE(a.normal.fits.small.ok);  // 2 samples: no fit, and a reason
  const ForceAnalysis with_floor = analyse_forces(p, {0.1, 10, std::nullopt, std::nullopt, true});
  CHECK(with_floor.contacts == 3u);
  // No contact list: not available, with a note.
  p.contacts.reset();
  const ForceAnalysis none = analyse_forces(p);
  CHECK_FALSE(none.available);
  CHECK_FALSE(none.note.empty());
}
