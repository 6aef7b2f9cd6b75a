#pragma once
// Calibration ("inversion") of the parameters the paper does not state: choose Young's modulus E and the
// restitution coefficient e so that the deposition reproduces a prescribed packing (φ*, Z*), from the results of
// a sweep over (E, e) (docs/parameters.md).
//
// Surrogate: φ and Z are each fitted, by linear least squares over every run of the sweep (all seeds), with a
// full quadratic in u = log10(E/Pa) and e,
//   y(u, e) = c0 + c1·u + c2·e + c3·u² + c4·u·e + c5·e²,
// which is smooth, needs only 6 distinct (E, e) points, and whose residual (RMS over the runs) is reported: it
// contains the seed-to-seed scatter, which no surrogate can remove.
//
// Misfit: χ²(u, e) = ((φ(u, e) - φ*)/s_φ)² + ((Z(u, e) - Z*)/s_Z)², with the scales s_φ, s_Z (defaults 0.01 and
// 0.1, the tolerances to which a packing is said to reproduce another). It is minimised inside the sweep's
// bounding box [u_min, u_max] × [e_min, e_max] (no extrapolation) by NLopt's bound-constrained BOBYQA started
// from every node of a grid over the box; the best local minimum is returned. Two targets and two parameters:
// χ² = 0 when the target is inside the surrogate's range, otherwise the closest point of the box.
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "analysis/paper.hpp"

namespace adem::analysis::calibration {

// One deposition: its unstated parameters and the measured packing.
struct Sample {
  double youngs_modulus = 0.0;  // E [Pa]
  double restitution = 0.0;     // e [-]
  double volume_fraction = 0.0; // φ
  double coordination = 0.0;    // Z
  std::string label;
  long long seed = 0;
  std::string reading;          // the sweep's discrete choice ([grid] reading), "" without one
};

// Quadratic in (u = log10 E, e): coefficients c0..c5 of 1, u, e, u², u·e, e².
using Quadratic = std::array<double, 6>;
double evaluate(const Quadratic& c, double u, double e);

struct Surrogate {
  Quadratic phi{}, Z{};
  double phi_rms = 0.0, Z_rms = 0.0;  // RMS residual over the samples
  std::size_t samples = 0;
  std::size_t distinct_points = 0;    // distinct (E, e)
  double u_min = 0.0, u_max = 0.0, e_min = 0.0, e_max = 0.0;  // bounding box of the samples
  double volume_fraction(double E, double e) const;
  double coordination(double E, double e) const;
};

// Least-squares fit; needs at least 6 distinct (E, e) points spanning both directions (InputError "summary"
// otherwise: a degenerate design cannot determine the quadratic).
Surrogate fit(const std::vector<Sample>& samples);

struct Target {
  double volume_fraction = paper::table1[0].volume_fraction;  // Table 1, row 1 (= Table 3, case a)
  double coordination = paper::table1[0].coordination;
  double phi_scale = 0.01;
  double Z_scale = 0.1;
};

struct Result {
  double youngs_modulus = 0.0;
  double restitution = 0.0;
  double volume_fraction = 0.0;  // surrogate prediction at the optimum
  double coordination = 0.0;
  double misfit = 0.0;           // χ² at the optimum
  bool on_boundary = false;      // the optimum touches the box (the target may lie outside the sweep's range)
  int starts = 0;                // local searches run
  int nlopt_status = 0;          // of the best local search
};

// Throws InputError ("target") for non-positive scales.
Result calibrate(const Surrogate& s, const Target& t);
// One (E, e) for several targets, each with its own surrogate (a case of its own): χ² summed over them, minimised
// inside the box all the surrogates cover. Result's predictions are the first target's.
Result calibrate_joint(const std::vector<std::pair<Surrogate, Target>>& fits);

// calibration.json's record of a calibration (without the verification): the sweep and label it read, the
// target with its scales, the surrogate (basis, coefficients, residuals, ranges) and the calibrated point.
nlohmann::json calibration_json(const std::string& sweep, const std::string& label, const Target& t,
                                const Surrogate& s, const Result& r);
// The four lines `adem calibrate` prints of it: the sweep's range, the surrogate's residuals, the target, the
// calibrated (E, e) and what the surrogate predicts there.
std::string calibration_text(const std::string& sweep, const Target& t, const Surrogate& s, const Result& r);

// Discrete choices (docs/parameters.md, "Readings"): a sweep over named readings ([grid] reading) is calibrated
// once per reading, each with its own surrogate over (E, e); the choices come best first (smallest χ², ties in the
// sweep's order). `only` keeps those readings; one that no run of the sweep has, or any when the sweep has no
// reading column, is an InputError ("readings") naming the readings the sweep has.
// Several cases at once (`--labels a,c`): each label its target (the paper's Table 3 row of that label) and its
// surrogate, one (E, e) for all (calibrate_joint); the label "" takes every run (a single target).
struct LabelTarget {
  std::string label;
  Target target;
};
struct LabelFit {
  std::string label;
  Target target;
  Surrogate surrogate;
  double volume_fraction = 0.0, coordination = 0.0;  // predicted at the calibrated (E, e)
};
struct Choice {
  std::string reading;
  Surrogate surrogate;  // the first target's
  Result result;
  std::vector<LabelFit> labels;
};
// The targets of Table 3's cases by label (`--labels a,c`), each at the scales of `scales`; an empty list gives the
// single target `scales` itself (label "": every run). A label not in Table 3 is an InputError ("labels").
std::vector<LabelTarget> paper_targets(const std::vector<std::string>& labels, const Target& scales);
std::vector<Choice> calibrate_choices(const std::vector<Sample>& samples, const Target& t,
                                      const std::vector<std::string>& only = {});
std::vector<Choice> calibrate_choices(const std::vector<Sample>& samples, const std::vector<LabelTarget>& targets,
                                      const std::vector<std::string>& only = {});
// The choices as calibration.json's "choices" and as the table `adem calibrate` prints (one line each).
nlohmann::json choices_json(const std::vector<Choice>& choices);
std::string choices_text(const std::vector<Choice>& choices);
// A joint calibration's lines: the (E, e), then each case's target and prediction.
std::string joint_text(const Choice& c);

// Reads the runs of a sweep: DIR/summary.json (preferred) or DIR/summary.csv, or the file itself. Columns used:
// material.youngs_modulus, material.restitution, volume_fraction, coordination_number (volume_fraction_surface and
// coordination_number_surface instead where the table has them: the figures' reading of the slab), label, seed,
// reading; a key that
// does not vary across the plan has no column, so `fixed_E` / `fixed_e` (> 0 / >= 0) supply it. Rows whose label
// is not `label` are dropped when `label` is not empty. Throws InputError ("summary") on a missing file or column.
std::vector<Sample> read_sweep(const std::filesystem::path& path, const std::string& label = "", double fixed_E = 0.0,
                               double fixed_e = -1.0);

// Seed statistics of a sweep: one point per (label, E, e), in first-appearance order, with the mean and the
// sample standard deviation (0 for a single seed) of φ and Z.
struct Point {
  std::string label;
  double youngs_modulus = 0.0, restitution = 0.0;
  std::size_t runs = 0;
  double phi_mean = 0.0, phi_sd = 0.0, Z_mean = 0.0, Z_sd = 0.0;
};
std::vector<Point> aggregate(const std::vector<Sample>& samples);

}  // namespace adem::analysis::calibration
