#include "analysis/calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <set>
#include <sstream>
#include <utility>

#include "analysis/report.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/common/format.hpp"

namespace adem::analysis::calibration {

namespace {

namespace fs = std::filesystem;

std::array<double, 6> basis(double u, double e) { return {1.0, u, e, u * u, u * e, e * e}; }

double rms_residual(const Quadratic& c, const std::vector<Sample>& s, double Sample::*field) {
  double sum = 0.0;
  for (const auto& x : s) {
    const double r = evaluate(c, std::log10(x.youngs_modulus), x.restitution) - x.*field;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(s.size()));
}

double misfit(const Surrogate& s, const Target& t, double u, double e) {
  const double dp = (evaluate(s.phi, u, e) - t.volume_fraction) / t.phi_scale;
  const double dz = (evaluate(s.Z, u, e) - t.coordination) / t.Z_scale;
  return dp * dp + dz * dz;
}

// CSV with a header line; fields without quotes or with double quotes (no embedded newlines).
std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::string f;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) fields.push_back(std::exchange(f, {}));
      else f += ch;
    }
    fields.push_back(f);
    rows.push_back(std::move(fields));
  }
  return rows;
}

double to_number(const std::string& key, const std::string& v) {
  try {
    std::size_t used = 0;
    const double x = std::stod(v, &used);
    if (used != v.size()) throw std::invalid_argument(v);
    return x;
  } catch (const std::exception&) {
    throw InputError("summary", "column " + key + ": not a number: '" + v + "'");
  }
}

// A scene-key column holds the value as the plan wrote it: a JSON number, or its text ("1e+08").
double json_number(const nlohmann::json& v, const std::string& key) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return to_number(key, v.get<std::string>());
  throw InputError("summary", "column " + key + ": not a number");
}

constexpr const char* key_E = "material.youngs_modulus";
// φ and Z by the figures' reading of the slab (analysis::figure_reading; docs/analysis.md).
const std::string phi_reading = volume_fraction_key(figure_reading);
const std::string z_reading = coordination_key(figure_reading);
constexpr const char* key_e = "material.restitution";

}  // namespace

double evaluate(const Quadratic& c, double u, double e) {
  const auto b = basis(u, e);
  double y = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) y += c[k] * b[k];
  return y;
}

double Surrogate::volume_fraction(double E, double e) const { return evaluate(phi, std::log10(E), e); }
double Surrogate::coordination(double E, double e) const { return evaluate(Z, std::log10(E), e); }

Surrogate fit(const std::vector<Sample>& samples) {
  std::set<std::pair<double, double>> points;
  for (const auto& s : samples) {
    if (!(s.youngs_modulus > 0.0) || !std::isfinite(s.restitution) || !std::isfinite(s.volume_fraction) ||
        !std::isfinite(s.coordination))
      throw InputError("summary", "a run has a non-positive E or a non-finite e, phi or Z");
    points.emplace(s.youngs_modulus, s.restitution);
  }
  std::set<double> Es, es;
  for (const auto& [E, e] : points) {
    Es.insert(E);
    es.insert(e);
  }
  if (points.size() < 6 || Es.size() < 3 || es.size() < 3)
    throw InputError("summary", "the quadratic surrogate needs >= 6 distinct (E, e) points with >= 3 values of each, got " +
                                    std::to_string(points.size()) + " points, " + std::to_string(Es.size()) +
                                    " values of E, " + std::to_string(es.size()) + " of e");
  const auto n = static_cast<Eigen::Index>(samples.size());
  Eigen::MatrixXd A(n, 6);
  Eigen::VectorXd yp(n), yz(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto& s = samples[static_cast<std::size_t>(r)];
    const auto b = basis(std::log10(s.youngs_modulus), s.restitution);
    for (Eigen::Index c = 0; c < 6; ++c) A(r, c) = b[static_cast<std::size_t>(c)];
    yp(r) = s.volume_fraction;
    yz(r) = s.coordination;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < 6) throw InputError("summary", "the (E, e) design is degenerate for a quadratic surrogate");
  const Eigen::VectorXd cp = qr.solve(yp), cz = qr.solve(yz);
  Surrogate out;
  for (std::size_t k = 0; k < 6; ++k) {
    out.phi[k] = cp(static_cast<Eigen::Index>(k));
    out.Z[k] = cz(static_cast<Eigen::Index>(k));
  }
  out.samples = samples.size();
  out.distinct_points = points.size();
  out.phi_rms = rms_residual(out.phi, samples, &Sample::volume_fraction);
  out.Z_rms = rms_residual(out.Z, samples, &Sample::coordination);
  out.u_min = std::log10(*Es.begin());
  out.u_max = std::log10(*Es.rbegin());
  out.e_min = *es.begin();
  out.e_max = *es.rbegin();
  return out;
}

Result calibrate(const Surrogate& s, const Target& t) { return calibrate_joint({{s, t}}); }

Result calibrate_joint(const std::vector<std::pair<Surrogate, Target>>& fits) {
  if (fits.empty()) throw InputError("labels", "a calibration needs at least one target");
  for (const auto& [s, t] : fits) {
    check::positive("target", t.phi_scale);
    check::positive("target", t.Z_scale);
    check::finite("target", t.volume_fraction);
    check::finite("target", t.coordination);
  }
  // The box every surrogate covers (no extrapolation for any of them).
  double u_min = fits[0].first.u_min, u_max = fits[0].first.u_max, e_min = fits[0].first.e_min, e_max = fits[0].first.e_max;
  for (const auto& f : fits) {
    u_min = std::max(u_min, f.first.u_min);
    u_max = std::min(u_max, f.first.u_max);
    e_min = std::max(e_min, f.first.e_min);
    e_max = std::min(e_max, f.first.e_max);
  }
  if (!(u_max > u_min) || !(e_max > e_min))
    throw InputError("labels", "the targets' sweeps share no (E, e) range to calibrate in");
  auto total = [&](double u, double e) {
    double chi2 = 0.0;
    for (const auto& [s, t] : fits) chi2 += misfit(s, t, u, e);
    return chi2;
  };
  using Total = decltype(total);
  auto objective = [](unsigned, const double* x, double*, void* data) -> double {
    return (*static_cast<const Total*>(data))(x[0], x[1]);
  };
  // Work in box-normalised coordinates so that one tolerance fits both directions.
  const double du = u_max - u_min, de = e_max - e_min;
  Result best;
  best.misfit = std::numeric_limits<double>::infinity();
  constexpr int grid = 5;
  for (int i = 0; i < grid; ++i) {
    for (int j = 0; j < grid; ++j) {
      nlopt::opt opt(nlopt::LN_BOBYQA, 2);
      opt.set_lower_bounds(std::vector<double>{u_min, e_min});
      opt.set_upper_bounds(std::vector<double>{u_max, e_max});
      opt.set_min_objective(objective, &total);
      opt.set_xtol_abs(std::vector<double>{1e-9 * du, 1e-9 * de});
      opt.set_ftol_abs(1e-14);
      opt.set_maxeval(2000);
      opt.set_initial_step(std::vector<double>{0.1 * du, 0.1 * de});
      std::vector<double> x{u_min + du * (i + 0.5) / grid, e_min + de * (j + 0.5) / grid};
      double f = 0.0;
      int status = 0;
      try {
        status = static_cast<int>(opt.optimize(x, f));
      } catch (const nlopt::roundoff_limited&) {
        status = static_cast<int>(nlopt::ROUNDOFF_LIMITED);
        f = total(x[0], x[1]);
      }
      ++best.starts;
      if (f < best.misfit) {
        best.misfit = f;
        best.youngs_modulus = std::pow(10.0, x[0]);
        best.restitution = x[1];
        best.nlopt_status = status;
      }
    }
  }
  const double u = std::log10(best.youngs_modulus), e = best.restitution;
  best.volume_fraction = evaluate(fits[0].first.phi, u, e);
  best.coordination = evaluate(fits[0].first.Z, u, e);
  const double eps_u = 1e-6 * du, eps_e = 1e-6 * de;
  best.on_boundary = u - u_min < eps_u || u_max - u < eps_u || e - e_min < eps_e || e_max - e < eps_e;
  return best;
}

std::vector<Sample> read_sweep(const fs::path& path, const std::string& label, double fixed_E, double fixed_e) {
  fs::path file = path;
  if (fs::is_directory(path)) {
    file = fs::exists(path / "summary.json") ? path / "summary.json" : path / "summary.csv";
  }
  if (!fs::exists(file)) throw InputError("summary", "cannot read " + file.string());
  std::vector<Sample> out;
  auto need = [&](bool has, const char* key) {
    if (!has) throw InputError("summary", file.string() + " has no column " + key);
  };
  if (file.extension() == ".json") {
    nlohmann::json j;
    try {
      std::ifstream in(file);
      j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw InputError("summary", file.string() + ": " + e.what());
    }
    if (!j.is_array()) throw InputError("summary", file.string() + ": expected an array of runs");
    for (const auto& row : j) {
      Sample s;
      s.label = row.value("label", std::string());
      if (!label.empty() && s.label != label) continue;
      need(row.contains(key_E) || fixed_E > 0.0, key_E);
      need(row.contains(key_e) || fixed_e >= 0.0, key_e);
      need(row.contains("volume_fraction"), "volume_fraction");
      need(row.contains("coordination_number"), "coordination_number");
      s.youngs_modulus = row.contains(key_E) ? json_number(row.at(key_E), key_E) : fixed_E;
      s.restitution = row.contains(key_e) ? json_number(row.at(key_e), key_e) : fixed_e;
      s.volume_fraction = figure_volume_fraction(row);  // the figures' reading of the slab where the row has it
      s.coordination = figure_coordination(row);
      if (!std::isfinite(s.volume_fraction) || !std::isfinite(s.coordination))
        throw InputError("summary", file.string() + ": a run without numbers for volume_fraction, coordination_number");
      s.seed = row.value("seed", 0LL);
      s.reading = row.contains("reading") && row.at("reading").is_string() ? row.at("reading").get<std::string>() : "";
      out.push_back(s);
    }
  } else {
    const auto rows = read_csv(file);
    if (rows.empty()) throw InputError("summary", file.string() + " is empty");
    const auto& head = rows.front();
    auto col = [&](const std::string& name) -> long {
      const auto it = std::find(head.begin(), head.end(), name);
      return it == head.end() ? -1 : static_cast<long>(it - head.begin());
    };
    const long cE = col(key_E), ce = col(key_e), cl = col("label"), cs = col("seed"), cr = col("reading");
    // The figures' reading of the slab where the table has it (an empty field: a run older than the readings,
    // read by the top reading as in summary.json).
    const long cp = col("volume_fraction"), cz = col("coordination_number"), cps = col(phi_reading), czs = col(z_reading);
    need(cE >= 0 || fixed_E > 0.0, key_E);
    need(ce >= 0 || fixed_e >= 0.0, key_e);
    need(cp >= 0, "volume_fraction");
    need(cz >= 0, "coordination_number");
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const auto& f = rows[r];
      auto at = [&](long c, const char* name) -> const std::string& {
        if (static_cast<std::size_t>(c) >= f.size())
          throw InputError("summary", file.string() + " line " + std::to_string(r + 1) + ": no field " + name);
        return f[static_cast<std::size_t>(c)];
      };
      Sample s;
      s.label = cl >= 0 ? at(cl, "label") : std::string();
      if (!label.empty() && s.label != label) continue;
      s.youngs_modulus = cE >= 0 ? to_number(key_E, at(cE, key_E)) : fixed_E;
      s.restitution = ce >= 0 ? to_number(key_e, at(ce, key_e)) : fixed_e;
      auto reading_or_top = [&](long reading, long top, const std::string& key, const char* top_key) {
        return reading >= 0 && !at(reading, key.c_str()).empty() ? to_number(key, at(reading, key.c_str()))
                                                                  : to_number(top_key, at(top, top_key));
      };
      s.volume_fraction = reading_or_top(cps, cp, phi_reading, "volume_fraction");
      s.coordination = reading_or_top(czs, cz, z_reading, "coordination_number");
      s.seed = cs >= 0 ? static_cast<long long>(to_number("seed", at(cs, "seed"))) : 0;
      s.reading = cr >= 0 ? at(cr, "reading") : std::string();
      out.push_back(s);
    }
  }
  if (out.empty())
    throw InputError("summary", file.string() + " has no runs" + (label.empty() ? "" : " with label '" + label + "'"));
  return out;
}

std::vector<Point> aggregate(const std::vector<Sample>& samples) {
  std::vector<Point> out;
  std::vector<std::vector<const Sample*>> members;
  for (const auto& s : samples) {
    std::size_t k = 0;
    while (k < out.size() && !(out[k].label == s.label && out[k].youngs_modulus == s.youngs_modulus &&
                               out[k].restitution == s.restitution))
      ++k;
    if (k == out.size()) {
      out.push_back({s.label, s.youngs_modulus, s.restitution});
      members.emplace_back();
    }
    members[k].push_back(&s);
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto& m = members[k];
    const double n = static_cast<double>(m.size());
    double sp = 0.0, sz = 0.0;
    for (const auto* s : m) {
      sp += s->volume_fraction;
      sz += s->coordination;
    }
    out[k].runs = m.size();
    out[k].phi_mean = sp / n;
    out[k].Z_mean = sz / n;
    if (m.size() > 1) {
      double vp = 0.0, vz = 0.0;
      for (const auto* s : m) {
        vp += (s->volume_fraction - out[k].phi_mean) * (s->volume_fraction - out[k].phi_mean);
        vz += (s->coordination - out[k].Z_mean) * (s->coordination - out[k].Z_mean);
      }
      out[k].phi_sd = std::sqrt(vp / (n - 1.0));
      out[k].Z_sd = std::sqrt(vz / (n - 1.0));
    }
  }
  return out;
}

nlohmann::json calibration_json(const std::string& sweep, const std::string& label, const Target& t,
                                const Surrogate& s, const Result& r) {
  nlohmann::json j;
  j["sweep"] = sweep;
  j["label"] = label;
  j["target"] = {{"volume_fraction", t.volume_fraction},
                 {"coordination_number", t.coordination},
                 {"volume_fraction_scale", t.phi_scale},
                 {"coordination_scale", t.Z_scale}};
  j["surrogate"] = {{"basis", "1, u, e, u^2, u e, e^2 with u = log10(E/Pa)"},
                    {"volume_fraction", s.phi},
                    {"coordination_number", s.Z},
                    {"volume_fraction_rms_residual", s.phi_rms},
                    {"coordination_rms_residual", s.Z_rms},
                    {"runs", s.samples},
                    {"distinct_points", s.distinct_points},
                    {"youngs_modulus_range", {std::pow(10.0, s.u_min), std::pow(10.0, s.u_max)}},
                    {"restitution_range", {s.e_min, s.e_max}}};
  j["calibrated"] = {{"youngs_modulus", r.youngs_modulus},
                     {"restitution", r.restitution},
                     {"predicted_volume_fraction", r.volume_fraction},
                     {"predicted_coordination_number", r.coordination},
                     {"misfit", r.misfit},
                     {"on_boundary", r.on_boundary},
                     {"starts", r.starts},
                     {"nlopt_status", r.nlopt_status}};
  return j;
}

std::vector<Choice> calibrate_choices(const std::vector<Sample>& samples, const std::vector<LabelTarget>& targets,
                                      const std::vector<std::string>& only) {
  std::vector<std::string> present;  // the sweep's readings, first appearance first
  for (const Sample& x : samples)
    if (std::find(present.begin(), present.end(), x.reading) == present.end()) present.push_back(x.reading);
  std::string has;
  for (const auto& r : present) has.append(has.empty() ? "" : ", ").append(r);
  const bool none = present.size() == 1 && present.front().empty();
  for (const auto& r : only) {
    if (none) throw InputError("readings", "the sweep has no reading column (a plan with [grid] reading = [...] makes one)");
    if (std::find(present.begin(), present.end(), r) == present.end())
      throw InputError("readings", "no run of the sweep is under reading '" + r + "' (it has: " + has + ")");
  }
  if (targets.empty()) throw InputError("labels", "a calibration needs at least one target");
  std::vector<Choice> out;
  for (const auto& r : present) {
    if (!only.empty() && std::find(only.begin(), only.end(), r) == only.end()) continue;
    Choice c{r, {}, {}, {}};
    std::vector<std::pair<Surrogate, Target>> fits;
    for (const LabelTarget& lt : targets) {
      std::vector<Sample> mine;  // this reading's runs of this label ("" = every label)
      std::copy_if(samples.begin(), samples.end(), std::back_inserter(mine),
                   [&](const Sample& x) { return x.reading == r && (lt.label.empty() || x.label == lt.label); });
      if (mine.empty())
        throw InputError("labels", "the sweep has no run of case '" + lt.label + "'" + (r.empty() ? "" : " under " + r));
      fits.emplace_back(fit(mine), lt.target);
    }
    c.surrogate = fits.front().first;
    c.result = calibrate_joint(fits);
    const double u = std::log10(c.result.youngs_modulus), e = c.result.restitution;
    for (std::size_t k = 0; k < targets.size(); ++k)
      c.labels.push_back({targets[k].label, targets[k].target, fits[k].first, evaluate(fits[k].first.phi, u, e),
                          evaluate(fits[k].first.Z, u, e)});
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const Choice& a, const Choice& b) { return a.result.misfit < b.result.misfit; });
  return out;
}

std::vector<LabelTarget> paper_targets(const std::vector<std::string>& labels, const Target& scales) {
  if (labels.empty()) return {{"", scales}};
  std::vector<LabelTarget> out;
  for (const auto& l : labels) {
    const auto row = std::find_if(paper::table3.begin(), paper::table3.end(), [&](const auto& r) { return l == r.label; });
    if (row == paper::table3.end()) throw InputError("labels", "'" + l + "' is not a case of Table 3 (a-g)");
    Target t = scales;
    t.volume_fraction = row->volume_fraction;
    t.coordination = row->coordination;
    out.push_back({l, t});
  }
  return out;
}

std::vector<Choice> calibrate_choices(const std::vector<Sample>& samples, const Target& t,
                                      const std::vector<std::string>& only) {
  return calibrate_choices(samples, std::vector<LabelTarget>{{"", t}}, only);
}

nlohmann::json choices_json(const std::vector<Choice>& choices) {
  nlohmann::json j = nlohmann::json::array();
  for (const Choice& c : choices)
    j.push_back({{"reading", c.reading},
                 {"youngs_modulus", c.result.youngs_modulus},
                 {"restitution", c.result.restitution},
                 {"predicted_volume_fraction", c.result.volume_fraction},
                 {"predicted_coordination_number", c.result.coordination},
                 {"misfit", c.result.misfit},
                 {"on_boundary", c.result.on_boundary},
                 {"runs", c.surrogate.samples},
                 {"volume_fraction_rms_residual", c.surrogate.phi_rms},
                 {"coordination_rms_residual", c.surrogate.Z_rms}});
  for (std::size_t k = 0; k < choices.size(); ++k)
    if (choices[k].labels.size() > 1 || (!choices[k].labels.empty() && !choices[k].labels[0].label.empty()))
      for (const LabelFit& f : choices[k].labels)
        j[k]["cases"].push_back({{"label", f.label},
                                 {"target_volume_fraction", f.target.volume_fraction},
                                 {"target_coordination_number", f.target.coordination},
                                 {"predicted_volume_fraction", f.volume_fraction},
                                 {"predicted_coordination_number", f.coordination},
                                 {"runs", f.surrogate.samples},
                                 {"volume_fraction_rms_residual", f.surrogate.phi_rms},
                                 {"coordination_rms_residual", f.surrogate.Z_rms}});
  return j;
}

std::string choices_text(const std::vector<Choice>& choices) {
  using common::printf_string;
  std::string out = "readings     best first (each its own surrogate and calibrated (E, e)):\n";
  for (const Choice& c : choices)
    out += printf_string("  %-26s E = %.4g Pa, e = %.4f -> phi = %.4f, Z = %.4f, chi2 = %.4g%s\n", c.reading.c_str(),
                         c.result.youngs_modulus, c.result.restitution, c.result.volume_fraction,
                         c.result.coordination, c.result.misfit, c.result.on_boundary ? " (boundary)" : "");
  return out;
}

std::string joint_text(const Choice& c) {
  using common::printf_string;
  std::string out = printf_string("joint        %zu cases, one (E, e): E = %.4g Pa, e = %.4f, chi2 = %.4g summed%s\n",
                                  c.labels.size(), c.result.youngs_modulus, c.result.restitution, c.result.misfit,
                                  c.result.on_boundary ? " (on the boundary of the sweeps' common range)" : "");
  for (const LabelFit& f : c.labels)
    out += printf_string("  case %-4s target phi = %.4f, Z = %.4f -> phi = %.4f, Z = %.4f (surrogate of %zu runs, RMS "
                         "residual phi %.4f, Z %.4f)\n",
                         f.label.c_str(), f.target.volume_fraction, f.target.coordination, f.volume_fraction,
                         f.coordination, f.surrogate.samples, f.surrogate.phi_rms, f.surrogate.Z_rms);
  return out;
}

std::string calibration_text(const std::string& sweep, const Target& t, const Surrogate& s, const Result& r) {
  using common::printf_string;
  std::string out = printf_string("sweep        %s: %zu runs, %zu distinct (E, e); E in [%.3g, %.3g] Pa, e in [%.3g, %.3g]\n",
                                  sweep.c_str(), s.samples, s.distinct_points, std::pow(10.0, s.u_min),
                                  std::pow(10.0, s.u_max), s.e_min, s.e_max);
  out += printf_string("surrogate    quadratic in (log10 E, e); RMS residual phi %.4f, Z %.4f (includes the seed scatter)\n",
                       s.phi_rms, s.Z_rms);
  out += printf_string("target       phi = %.4f (scale %.3g), Z = %.4f (scale %.3g)\n", t.volume_fraction, t.phi_scale,
                       t.coordination, t.Z_scale);
  out += printf_string("calibrated   E = %.4g Pa, e = %.4f -> phi = %.4f, Z = %.4f, misfit chi2 = %.4g%s\n",
                       r.youngs_modulus, r.restitution, r.volume_fraction, r.coordination, r.misfit,
                       r.on_boundary ? " (on the sweep's boundary: the target may lie outside its range)" : "");
  return out;
}

}  // namespace adem::analysis::calibration
