#pragma once
// Contact-force distributions (paper §3.4, docs/analysis.md).
//
// Samples: the particle–particle contacts of the file's contact list (floor contacts excluded by default: their
// effective radius is r_p, not r_p/2, so they form a different population).
// - signed normal force  f = -F_n / <|F_n|>  (the file's F_n > 0 is repulsive; the paper's sign is positive =
//   attractive), histogram only;
// - unsigned normal      f = |F_n| / <|F_n|>;
// - tangential           f = |F_t| / <|F_t|>;
// each normalised by its own mean magnitude, histogrammed in linear bins (width 0.1 mean by default) and
// logarithmic bins (10 per decade), and fitted at small and large f.
//
// Fits: maximum likelihood on the individual samples of a range, with the density of the gamma-like family
//     p(f) ∝ f^θ · exp(-β f)    truncated to the range [lo, hi]
// (an exponential family with sufficient statistics ln f and f: the log-likelihood is concave, so Newton's
// method converges, and the covariance of (θ, β) is the inverse of n·Cov_model[(ln f, f)], the Fisher
// information: honest standard errors with no binning choice).
// - small-f fit, range (0, f1]: reports θ of P(f) ~ f^θ; β is a nuisance parameter that absorbs the first-order
//   curvature of ln P, so θ is not biased by the exponential factor (a pure power law over the same range would
//   be: `pure` reports that too, the slope a straight line on the log–log plot measures).
// - large-f fit, range [f2, ∞): reports β of P(f) ~ exp(-β f); θ is the nuisance that absorbs the power-law
//   prefactor (`pure` = prefactor fixed to 1, the slope of a straight line on the semi-log plot).
// Automatic ranges (quantiles of the sample, so scale-free): the lower and the upper third, f1 = Q(1/3) and
// f2 = Q(2/3); each fit needs ≥ 50 samples in its range. Both are overridable (in units of the mean force).
// Why thirds: the nuisance parameter costs precision (θ and β are ~93 %/98 % correlated with it over a narrow
// range); with 10^5 gamma samples the standard errors are ≈ 3.8/3.3 % for the lowest/highest fifth, 2.8/2.2 %
// for thirds, 2.1/1.5 % for halves. Thirds keep the ranges on either side of the peak of P(f) while giving
// ~2σ margin to a 5 % accuracy goal (docs/analysis.md).
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "analysis/packing.hpp"

namespace adem::analysis {

struct Histogram {
  std::vector<double> lo, hi, centre;  // bin edges; centre (geometric for log bins)
  std::vector<std::size_t> count;
  std::vector<double> density;  // count / (n · width): a probability density
  std::vector<double> error;    // sqrt(count) / (n · width)
  std::size_t samples = 0;      // n (all samples, including those outside the bins)
};

// Bins [k·w, (k+1)·w) covering the samples (w > 0).
Histogram linear_histogram(const std::vector<double>& x, double width);
// Bins of equal width in log10, per_decade per decade, covering the positive samples (zeros are left out of the
// bins but counted in n).
Histogram log_histogram(const std::vector<double>& x, int per_decade);

// ML fit of p(f) ∝ f^θ exp(-rate·f) on [lo, hi] (hi may be +∞, then rate > 0 is required).
struct GammaFit {
  bool ok = false;
  double theta = 0.0, theta_error = 0.0;
  double rate = 0.0, rate_error = 0.0;
  double correlation = 0.0;  // of (θ, rate), 0 when one of them is fixed
  double lo = 0.0, hi = 0.0;
  std::size_t samples = 0;  // samples inside the range
  double fraction = 0.0;    // samples / all samples given: the weight of the range in the full P(f)
  double log_norm = 0.0;    // ln ∫ f^θ e^{-rate f} df over the range: P(f) = fraction·f^θ e^{-rate f - log_norm}
  std::string note;         // why not ok
};
// The fitted density at f inside the fit's range, P(f) = fraction·f^θ e^{-rate f - log_norm} (normalised over all
// the samples, like the histograms'); 0 outside it.
double fit_density(const GammaFit& g, double f);

// Uses the samples inside [lo, hi] (and > 0 when lo = 0). fix_theta / fix_rate hold a parameter at the given
// value (the "pure" fits).
GammaFit fit_truncated_gamma(const std::vector<double>& x, double lo, double hi,
                             std::optional<double> fix_theta = std::nullopt,
                             std::optional<double> fix_rate = std::nullopt);

struct FitRange {
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
};

inline constexpr double small_force_quantile = 1.0 / 3.0;
inline constexpr double large_force_quantile = 2.0 / 3.0;
inline constexpr std::size_t min_fit_samples = 50;

struct TailFits {
  FitRange small_range, large_range;
  bool small_automatic = true, large_automatic = true;
  GammaFit small;       // θ (primary), rate free
  GammaFit small_pure;  // rate fixed at 0
  GammaFit large;       // β = rate (primary), θ free
  GammaFit large_pure;  // θ fixed at 0
};
// f: samples in units of their mean. small/large: ranges in the same units (nullopt = automatic).
TailFits fit_tails(const std::vector<double>& f, std::optional<FitRange> small = std::nullopt,
                   std::optional<FitRange> large = std::nullopt);

struct ForceDistribution {
  bool available = false;
  std::string note;
  double mean_magnitude = 0.0;  // [N], the normalisation
  std::vector<double> values;   // normalised samples
  Histogram linear, log;        // log only for the unsigned ones
  TailFits fits;                // only for the unsigned ones
};

struct ForceOptions {
  double bin_width = 0.1;  // linear bins, in units of the mean
  int per_decade = 10;
  std::optional<FitRange> small, large;
  bool include_floor = false;
};

struct ForceAnalysis {
  bool available = false;  // the packing has a contact list with particle–particle contacts
  std::string note;
  std::size_t contacts = 0;          // samples used
  double attractive_fraction = 0.0;  // of the signed normal forces (paper sign > 0)
  ForceDistribution signed_normal, normal, tangential;
};

ForceAnalysis analyse_forces(const Packing& p, const ForceOptions& o = {});

// Linear-interpolated sample quantile, q in [0, 1] (x need not be sorted).
double quantile(std::vector<double> x, double q);

}  // namespace adem::analysis
