#include "analysis/ensemble.hpp"

#include <cmath>
#include <fstream>

#include "analysis/least_squares.hpp"
#include "analysis/paper.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/scene/config.hpp"

namespace adem::analysis {

namespace {

using nlohmann::json;

// A number at a dotted key, nested or flat, in j.
std::optional<double> lookup(const json& j, const std::string& dotted) {
  if (!j.is_object()) return std::nullopt;
  if (const auto it = j.find(dotted); it != j.end() && it->is_number()) return it->get<double>();
  const json* cur = &j;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!cur->is_object()) return std::nullopt;
    const auto it = cur->find(part);
    if (it == cur->end()) return std::nullopt;
    cur = &*it;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return cur->is_number() ? std::optional<double>(cur->get<double>()) : std::nullopt;
}

std::optional<double> lookup_anywhere(const json& j, const std::string& dotted) {
  if (auto v = lookup(j, dotted)) return v;
  for (const char* sub : {"config", "parameters", "scene"})
    if (j.is_object() && j.contains(sub))
      if (auto v = lookup(j.at(sub), dotted)) return v;
  return std::nullopt;
}

}  // namespace

Regime regime(double ad) {
  if (ad < 0.01) return Regime::rcp;
  if (ad < 1.0) return Regime::rlp;
  if (ad < 20.0) return Regime::adhesion;
  return Regime::asymptotic;
}

const char* to_string(Regime r) {
  switch (r) {
    case Regime::rcp: return "RCP";
    case Regime::rlp: return "RLP";
    case Regime::adhesion: return "adhesion";
    default: return "asymptotic";
  }
}

double adhesion_parameter(double work_of_adhesion, double density, double velocity, double radius) {
  return scene::adhesion_parameter(work_of_adhesion, density, velocity, radius);
}

std::optional<double> adhesion_from_parameters(const json& j) {
  for (const char* k : {"adhesion_parameter", "Ad", "ad"})
    if (auto v = lookup_anywhere(j, k)) return v;
  const auto w = lookup_anywhere(j, "material.work_of_adhesion");
  const auto rho = lookup_anywhere(j, "particle.density");
  const auto u = lookup_anywhere(j, "deposition.velocity");
  const auto r = lookup_anywhere(j, "particle.radius");
  if (!w || !rho || !u || !r) return std::nullopt;
  if (!(*rho > 0.0) || !(*u > 0.0) || !(*r > 0.0) || !(*w >= 0.0)) return std::nullopt;
  return adhesion_parameter(*w, *rho, *u, *r);
}

EnsembleRun read_summary(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError("", file + ": cannot open the file");
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("", file + ": not a JSON object");
  EnsembleRun run;
  run.label = path.parent_path().filename().string().empty() ? path.stem().string()
                                                              : path.parent_path().filename().string() + "/" + path.stem().string();
  auto need = [&](const char* key) {
    const auto v = lookup_anywhere(j, key);
    if (!v) throw InputError("", file + ": missing number '" + std::string(key) + "'");
    if (!std::isfinite(*v)) throw InputError("", file + ": '" + std::string(key) + "' is not finite");
    return *v;
  };
  run.volume_fraction = need("volume_fraction");
  run.coordination = need("coordination_number");
  const auto ad = adhesion_from_parameters(j);
  if (!ad)
    throw InputError("", file + ": no adhesion parameter: need 'adhesion_parameter' or particle.radius, "
                             "particle.density, material.work_of_adhesion and deposition.velocity");
  if (!std::isfinite(*ad) || !(*ad > 0.0))
    throw InputError("", file + ": adhesion parameter must be > 0, got " + check::format_value(*ad));
  run.adhesion = *ad;
  if (!(run.volume_fraction > 0.0 && run.volume_fraction < 1.0))
    throw InputError("", file + ": volume_fraction must be in (0, 1), got " + check::format_value(run.volume_fraction));
  return run;
}

PhiFit fit_volume_fraction(const std::vector<EnsembleRun>& runs, const EnsembleOptions& o) {
  PhiFit f;
  f.phi_rcp_free = !o.phi_rcp;
  std::vector<double> ad, phi;
  for (const auto& r : runs)
    if (o.phi_range.contains(r.adhesion) && r.adhesion > 0.0) {
      ad.push_back(r.adhesion);
      phi.push_back(r.volume_fraction);
    }
  f.points = ad.size();
  const std::size_t params = f.phi_rcp_free ? 3 : 2;
  if (f.points <= params) {
    f.note = std::to_string(f.points) + " runs with Ad in the fit range: need at least " + std::to_string(params + 1);
    return f;
  }
  // Start: straight line through log(φ_RCP - φ) vs log Ad for the points below φ_RCP.
  const double rcp0 = o.phi_rcp.value_or(paper::phi_rcp);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (std::size_t k = 0; k < ad.size(); ++k) {
    const double dphi = rcp0 - phi[k];
    if (!(dphi > 0.0)) continue;
    const double x = std::log(ad[k]), y = std::log(dphi);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    m += 1;
  }
  double lambda0 = 0.5, alpha0 = 0.1;
  if (m >= 2 && m * sxx - sx * sx > 0.0) {
    lambda0 = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    alpha0 = std::exp((sy - lambda0 * sx) / m);
  }
  auto residual = [&](const std::vector<double>& q, std::size_t k) {
    const double rcp = f.phi_rcp_free ? q[2] : *o.phi_rcp;
    return phi[k] - (rcp - q[0] * std::pow(ad[k], q[1]));
  };
  std::vector<double> start{alpha0, lambda0};
  if (f.phi_rcp_free) start.push_back(rcp0);
  const LeastSquaresResult r = least_squares(residual, ad.size(), start, true);
  if (!r.converged) {
    f.note = "nonlinear least squares did not converge";
    return f;
  }
  f.ok = true;
  f.alpha = r.params[0];
  f.alpha_error = r.errors[0];
  f.lambda = r.params[1];
  f.lambda_error = r.errors[1];
  f.phi_rcp = f.phi_rcp_free ? r.params[2] : *o.phi_rcp;
  f.phi_rcp_error = f.phi_rcp_free ? r.errors[2] : 0.0;
  f.rms = std::sqrt(r.chi2 / static_cast<double>(ad.size()));
  return f;
}

ZFit fit_coordination(const std::vector<EnsembleRun>& runs, const EnsembleOptions& o) {
  ZFit f;
  std::vector<double> x, z;
  for (const auto& r : runs)
    if (o.z_range.contains(r.adhesion) && r.adhesion > 0.0) {
      x.push_back(std::log10(r.adhesion));
      z.push_back(r.coordination);
    }
  f.points = x.size();
  if (f.points <= 2) {
    f.note = std::to_string(f.points) + " runs with Ad in the fit range: need at least 3";
    return f;
  }
  auto residual = [&](const std::vector<double>& q, std::size_t k) { return z[k] - (q[0] - q[1] * x[k]); };
  const LeastSquaresResult r = least_squares(residual, x.size(), {4.0, 1.0}, true);
  if (!r.converged) {
    f.note = "least squares did not converge";
    return f;
  }
  f.ok = true;
  f.a = r.params[0];
  f.a_error = r.errors[0];
  f.b = r.params[1];
  f.b_error = r.errors[1];
  f.rms = std::sqrt(r.chi2 / static_cast<double>(x.size()));
  return f;
}

}  // namespace adem::analysis
