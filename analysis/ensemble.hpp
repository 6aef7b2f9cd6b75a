#pragma once
// Ensemble fits over many runs (paper §3.1–3.2, docs/analysis.md):
//   φ_RCP - φ = α·Ad^λ        (paper: α = 0.134 ± 0.005, λ = 0.513 ± 0.016, φ_RCP = 0.64 fixed)
//   Z = a - b·log10(Ad)       for Ad > 1 (paper: a = 3.915, b = 1.113)
// with the adhesion parameter Ad = ω/(2 ρ_p U0² R), R = r_p/2 the effective radius of a particle pair
// (r_p = 1 µm, U0 = 0.5 m/s, ω = 30 mJ/m², ρ_p = 2500 kg/m³ → Ad = 48, Table 3 case a).
//
// Both fits are unweighted nonlinear least squares in φ and Z (gsl_multifit_nlinear); the runs carry no error
// bars, so the standard errors are scaled by the residual scatter s² = χ²/(n - p). Default fit ranges follow the
// paper: φ over 0.01 ≤ Ad ≤ 20 (below 0.01 the paper's points fluctuate, above 20 φ levels off towards 1/2³),
// Z over Ad > 1.
//
// Regimes (paper §3.1): Ad < 0.01 RCP, 0.01 ≤ Ad < 1 RLP, 1 ≤ Ad < 20 adhesion, Ad ≥ 20 asymptotic.
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace adem::analysis {

enum class Regime { rcp, rlp, adhesion, asymptotic };
Regime regime(double ad);
const char* to_string(Regime r);

// Ad = ω / (2 ρ U0² R), R = r_p/2. ω [J/m²], ρ [kg/m³], U0 [m/s], r_p [m].
double adhesion_parameter(double work_of_adhesion, double density, double velocity, double radius);

// Ad from a JSON object holding it (`adhesion_parameter`, `Ad` or `ad`) or the four parameters under the scene
// keys (particle.radius, particle.density, material.work_of_adhesion, deposition.velocity), looked up nested
// ({"particle": {"radius": ...}}) or flat ("particle.radius"), at the top level or under "config",
// "parameters" or "scene". nullopt when not all are present.
std::optional<double> adhesion_from_parameters(const nlohmann::json& j);

struct EnsembleRun {
  std::string label;
  double adhesion = 0.0;         // Ad
  double volume_fraction = 0.0;  // φ
  double coordination = 0.0;     // Z
};

// A run summary (summary.json of adem deposit, or any JSON object with volume_fraction, coordination_number and
// Ad or its parameters). InputError naming the file and the missing key otherwise.
EnsembleRun read_summary(const std::filesystem::path& path);

struct AdRange {
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  bool contains(double ad) const { return ad >= lo && ad <= hi; }
};

struct EnsembleOptions {
  std::optional<double> phi_rcp = 0.64;  // nullopt: fitted
  AdRange phi_range{0.01, 20.0};
  AdRange z_range{1.0, std::numeric_limits<double>::infinity()};
};

struct PhiFit {
  bool ok = false;
  std::string note;
  double alpha = 0.0, alpha_error = 0.0;
  double lambda = 0.0, lambda_error = 0.0;
  double phi_rcp = 0.0, phi_rcp_error = 0.0;  // error 0 when fixed
  bool phi_rcp_free = false;
  std::size_t points = 0;
  double rms = 0.0;  // sqrt(χ²/n)
};

struct ZFit {
  bool ok = false;
  std::string note;
  double a = 0.0, a_error = 0.0;
  double b = 0.0, b_error = 0.0;
  std::size_t points = 0;
  double rms = 0.0;
};

PhiFit fit_volume_fraction(const std::vector<EnsembleRun>& runs, const EnsembleOptions& o = {});
ZFit fit_coordination(const std::vector<EnsembleRun>& runs, const EnsembleOptions& o = {});

}  // namespace adem::analysis
