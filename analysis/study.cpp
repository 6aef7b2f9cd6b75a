#include "analysis/study.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/io/input_file.hpp"

namespace adem::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> output_names(const std::vector<std::string>& files) {
  std::map<std::string, int> stems;
  for (const auto& f : files) ++stems[fs::path(f).stem().string()];
  std::vector<std::string> names;
  std::map<std::string, int> used;
  for (const auto& f : files) {
    const fs::path p(f);
    std::string base = p.stem().string();
    if (stems[base] > 1) {
      const std::string parent = fs::absolute(p).parent_path().filename().string();
      if (!parent.empty()) base = parent + "_" + base;
    }
    std::string name = base;
    for (int k = 2; used.count(name); ++k) name = base + "_" + std::to_string(k);
    used[name] = 1;
    names.push_back(name);
  }
  return names;
}

Study run_study(const std::vector<std::string>& files, const StudyOptions& o) {
  Study s;
  s.ensemble_options = o.ensemble;
  const std::vector<std::string> names = output_names(files);
  for (std::size_t index = 0; index < files.size(); ++index) {
    const std::string& file = files[index];
    const fs::path path = file;
    io::require_file("", path, "a packing (or summary.json) file");
    const Format f = o.read.format == Format::automatic ? detect_format(path) : o.read.format;
    if (f == Format::summary) {
      s.runs.push_back(read_summary(path));
      continue;
    }
    ReadOptions r = o.read;
    r.format = f;
    const LoadedPacking lp = read_packing(path, r);
    StudyPacking sp;
    try {
      sp.analysis = analyze(lp.packing, o.analysis);
    } catch (const InputError& e) {  // the options are valid: what failed is this packing's (--phi-reading bulk)
      throw InputError(e.key(), file + ": " + e.detail());
    }
    sp.analysis.label = file;
    sp.analysis.format = to_string(lp.format);
    sp.analysis.adhesion_parameter = lp.adhesion_parameter;
    sp.dir_name = names[index];
    if (lp.adhesion_parameter)
      s.runs.push_back(
          {sp.dir_name, *lp.adhesion_parameter, sp.analysis.volume_fraction, sp.analysis.coordination_number});
    s.packings.push_back(std::move(sp));
  }
  if (s.packings.size() == 1) s.packings[0].dir_name.clear();
  s.ensemble = s.runs.size() >= 2 || (s.runs.size() == 1 && s.packings.empty());
  if (s.ensemble) {
    s.phi_fit = fit_volume_fraction(s.runs, o.ensemble);
    s.z_fit = fit_coordination(s.runs, o.ensemble);
  }
  return s;
}

std::vector<std::pair<std::string, std::string>> packing_tables(const PackingAnalysis& a) {
  std::vector<std::pair<std::string, std::string>> t = {
      {"pz.csv", pz_csv(a)}, {"gr.csv", rdf_csv(a)}, {"profile.csv", profile_csv(a)}};
  if (!a.forces.available) return t;
  t.emplace_back("pf_signed_lin.csv", histogram_csv(a.forces.signed_normal.linear));
  for (const auto* d : {&a.forces.normal, &a.forces.tangential}) {
    if (!d->available) continue;
    const std::string name = d == &a.forces.normal ? "normal" : "tangential";
    t.emplace_back(std::string("pf_").append(name).append("_lin.csv"), histogram_csv(d->linear));
    t.emplace_back(std::string("pf_").append(name).append("_log.csv"), histogram_csv(d->log));
  }
  return t;
}

json ensemble_json(const Study& s) {
  if (!s.ensemble) return nullptr;
  const EnsembleOptions& eo = s.ensemble_options;
  auto range = [](const AdRange& r) { return json{r.lo, std::isfinite(r.hi) ? json(r.hi) : json(nullptr)}; };
  json e;
  e["runs"] = json::array();
  for (const auto& r : s.runs)
    e["runs"].push_back({{"run", r.label},
                         {"adhesion_parameter", r.adhesion},
                         {"volume_fraction", r.volume_fraction},
                         {"coordination_number", r.coordination},
                         {"regime", to_string(regime(r.adhesion))}});
  e["phi_fit"] = to_json(s.phi_fit);
  e["phi_fit"]["ad_range"] = range(eo.phi_range);
  e["z_fit"] = to_json(s.z_fit);
  e["z_fit"]["ad_range"] = range(eo.z_range);
  return e;
}

std::string study_report(const Study& s) {
  std::string out;
  for (std::size_t k = 0; k < s.packings.size(); ++k) {
    if (k > 0) out += "\n";
    out += summary_table(s.packings[k].analysis);
  }
  if (s.ensemble) out.append(s.packings.empty() ? "" : "\n").append(ensemble_table(s.runs, s.phi_fit, s.z_fit));
  return out;
}

std::pair<double, double> parse_range(const std::string& key, const std::string& text) {
  const auto comma = text.find(',');
  auto num = [&](const std::string& t) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || std::isnan(v))
      throw InputError(key, "must be LO,HI (numbers, HI may be inf), got '" + text + "'");
    return v;
  };
  if (comma == std::string::npos) throw InputError(key, "must be LO,HI (HI may be inf), got '" + text + "'");
  const double lo = num(text.substr(0, comma)), hi = num(text.substr(comma + 1));
  if (!std::isfinite(lo) || !(hi > lo)) throw InputError(key, "must be LO,HI with finite LO < HI, got '" + text + "'");
  return {lo, hi};
}

void parse_fit_range(const std::string& key, const std::string& text, ForceOptions& forces) {
  const auto eq = text.find('=');
  const std::string kind = eq == std::string::npos ? "" : text.substr(0, eq);
  if (kind != "small" && kind != "large")
    throw InputError(key, "must be small=LO,HI or large=LO,HI (units of the mean force), got '" + text + "'");
  const auto [lo, hi] = parse_range(key, text.substr(eq + 1));
  if (lo < 0.0) throw InputError(key, "LO must be >= 0, got '" + text + "'");
  (kind == "small" ? forces.small : forces.large) = FitRange{lo, hi};
}

std::optional<double> parse_phi_rcp(const std::string& key, const std::string& text) {
  if (text == "free") return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw InputError(key, "must be a number or 'free', got '" + text + "'");
  check::in_range(key, v, 0.0, 1.0, true, true);
  return v;
}

}  // namespace adem::analysis
