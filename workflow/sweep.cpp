#include "workflow/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/input_file.hpp"
#include "workflow/toml_keys.hpp"

namespace adem::workflow {

namespace fs = std::filesystem;

namespace {

// The run summary's φ and Z by every reading of the slab (workflow/run_summary.hpp), merged as columns after the
// others.
constexpr const char* reading_columns[] = {
    "volume_fraction_top", "volume_fraction_surface", "volume_fraction_equivalent", "volume_fraction_bulk",
    "volume_fraction_bulk_error", "coordination_number_top", "coordination_number_surface",
    "coordination_number_equivalent", "coordination_number_bulk", "top_zone_over_d"};


struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

std::vector<GridAxis> read_grid(const toml::table* grid) {
  std::vector<GridAxis> axes;
  if (!grid) return axes;
  std::vector<std::pair<std::string, const toml::array*>> found;
  // Nested tables ([grid.material]) or quoted dotted keys ("material.restitution" = [...]).
  std::function<void(const toml::table&, const std::string&)> walk = [&](const toml::table& t, const std::string& p) {
    for (const auto& [name, node] : t) {
      const std::string key = p.empty() ? std::string(name.str()) : p + "." + std::string(name.str());
      if (const auto* sub = node.as_table()) {
        walk(*sub, key);
      } else if (const auto* arr = node.as_array()) {
        if (arr->empty()) throw InputError("grid." + key, "needs at least one value");
        found.emplace_back(key, arr);
      } else {
        throw InputError("grid." + key, "must be an array of values, e.g. [1e7, 1e8]");
      }
    }
  };
  walk(*grid, "");
  for (const auto& [key, arr] : found) {
    GridAxis a{key, {}};
    for (const auto& v : *arr) a.values.push_back(toml_text(v, "grid." + key));
    axes.push_back(std::move(a));
  }
  return axes;
}

double number_at(const toml::table& t, const std::string& key, const std::string& where) {
  const auto* n = t.get(key);
  if (!n) return std::nan("");
  const auto v = n->value<double>();
  if (!v) throw InputError(where + "." + key, "must be a number");
  return *v;
}

}  // namespace

std::string case_folder(int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", index);
  return buf;
}

fs::path case_dir(const fs::path& out, int index) { return out / "cases" / case_folder(index); }

bool case_finished(const fs::path& out, int index) { return fs::exists(case_dir(out, index) / "summary.json"); }

bool case_at_rest(const fs::path& out, int index) {
  std::ifstream in(case_dir(out, index) / "summary.json");
  if (!in) return false;
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  return !s.is_discarded() && s.value("converged", false);
}

bool case_finished(const fs::path& out, const SweepCase& c) {
  const fs::path dir = case_dir(out, c.index);
  if (!fs::exists(dir / "summary.json")) return false;
  // A finished case is reused only if it ran this very scene: a changed plan must not pick up old results. The
  // scenes are compared as read back (scene::scene_identity), so a key this version added counts at the value the
  // case ran with (scene::legacy_defaults) and the checkpoint interval or the a(δ) arithmetic may differ.
  const auto refuse = [&] {
    return InputError("out", "case " + case_folder(c.index) + " in " + out.string() +
                                 " was run with a different scene (the plan changed): use a new --out or remove it");
  };
  scene::SceneConfig ran = scene::legacy_defaults();
  try {
    scene::load_toml(ran, dir / "case.toml");
  } catch (const InputError&) {
    throw refuse();
  }
  if (scene::scene_identity(ran) != scene::scene_identity(c.config)) throw refuse();
  return true;
}

std::string case_value(const SweepCase& c, const std::string& key) {
  return key == reading_key ? c.reading : config_value(c.config, key);
}

std::string config_value(const scene::SceneConfig& cfg, const std::string& key) {
  const nlohmann::json j = scene::to_json(cfg);
  const auto dot = key.find('.');
  const std::string table = key.substr(0, dot), field = dot == std::string::npos ? "" : key.substr(dot + 1);
  if (!j.contains(table) || !j[table].contains(field)) return "";
  const auto& v = j[table][field];
  if (v.is_number_float()) return shortest(v.get<double>());
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

SweepPlan load_plan(const fs::path& file, bool quick, const PlanSettings& settings) {
  io::require_file("plan", file, "the plan file");
  const toml::table t = parse_toml_file("plan", file.string());
  for (const auto& [name, node] : t) {
    const std::string k(name.str());
    if (k != "plan" && k != "base" && k != "case" && k != "grid" && k != "quick" && k != "regime")
      throw InputError(k, "unknown plan table (allowed: plan, base, case, grid, quick, regime)");
  }
  SweepPlan plan;
  std::vector<std::int64_t> seeds{1};
  fs::path profile_file;  // [plan] profile, beside the plan
  if (const auto* p = t["plan"].as_table()) {
    for (const auto& [name, node] : *p) {
      const std::string k(name.str());
      if (k != "name" && k != "description" && k != "seeds" && k != "stream_below_ad" && k != "profile")
        throw InputError("plan." + k, "unknown key (allowed: name, description, seeds, stream_below_ad, profile)");
    }
    if ((*p).contains("profile")) {
      const auto named = (*p)["profile"].value<std::string>();
      if (!named || named->empty()) throw InputError("plan.profile", "must be the name of a profile file beside the plan");
      profile_file = file.parent_path() / *named;
    }
    if ((*p).contains("stream_below_ad")) {
      const auto v = (*p)["stream_below_ad"].value<double>();
      if (!v || !(*v > 0.0) || !std::isfinite(*v))
        throw InputError("plan.stream_below_ad", "must be a number > 0 (the Ad below which a case is released as a stream)");
      plan.regimes.push_back({"plan.stream_below_ad", *v, {{"deposition.mode", "\"stream\""}}});
    }
    plan.name = (*p)["name"].value_or(std::string(file.stem().string()));
    plan.description = (*p)["description"].value_or(std::string());
    if (const auto* s = (*p)["seeds"].as_array()) {
      seeds.clear();
      for (const auto& v : *s) {
        const auto x = v.value<std::int64_t>();
        if (!v.is_integer() || !x) throw InputError("plan.seeds", "must be an array of integers");
        seeds.push_back(*x);
      }
      if (seeds.empty()) throw InputError("plan.seeds", "needs at least one seed");
    } else if ((*p).contains("seeds")) {
      throw InputError("plan.seeds", "must be an array of integers, e.g. [1, 2, 3]");
    }
  } else {
    plan.name = file.stem().string();
  }

  plan.profile = choose_profile(settings.profile, profile_file);
  KeyValues sets;  // --set: every case, over the plan's own keys
  for (const std::string& a : settings.sets) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("set", "'" + a + "' is not key=value");
    sets.emplace_back(a.substr(0, eq), a.substr(eq + 1));
  }

  const toml::table* q = t["quick"].as_table();
  if (q)
    for (const auto& [name, node] : *q) {
      const std::string k(name.str());
      if (k != "seeds" && k != "base" && k != "grid" && k != "box_in_radii" && k != "labels")
        throw InputError("quick." + k, "unknown key (allowed: seeds, base, grid, box_in_radii, labels)");
    }
  if (quick && q) {
    if (const auto* s = (*q)["seeds"].as_array()) {
      seeds.clear();
      for (const auto& v : *s) {
        if (!v.is_integer()) throw InputError("quick.seeds", "must be an array of integers");
        seeds.push_back(*v.value<std::int64_t>());
      }
      if (seeds.empty()) throw InputError("quick.seeds", "needs at least one seed");
    }
  }

  std::vector<std::pair<std::string, std::string>> base;
  // box_in_radii: L = this × r_p of each case (base, a case, or the quick variant; the last one set wins).
  auto box_in_radii = [](const toml::table& tab, const std::string& where) -> std::optional<double> {
    const double v = number_at(tab, "box_in_radii", where);
    if (std::isnan(v)) return std::nullopt;
    if (!(v >= 4.0) || !std::isfinite(v)) throw InputError(where + ".box_in_radii", "must be >= 4 (L in units of r_p)");
    return v;
  };
  std::optional<double> base_box, quick_box;
  if (const auto* b = t["base"].as_table()) {
    flatten(*b, "", "base", base, {"box_in_radii"});
    base_box = box_in_radii(*b, "base");
  }
  if (quick && q) quick_box = box_in_radii(*q, "quick");
  if (quick && q)
    if (const auto* b = (*q)["base"].as_table()) flatten(*b, "", "quick.base", base, {});

  // [[regime]] below_ad = X and keys: applied to every case whose Ad is below X, unless the case sets the key itself.
  if (const auto* arr = t["regime"].as_array()) {
    int n = 0;
    for (const auto& node : *arr) {
      const auto* r = node.as_table();
      const std::string where = "regime[" + std::to_string(n++) + "]";
      if (!r) throw InputError(where, "must be a table ([[regime]])");
      const double below = number_at(*r, "below_ad", where);
      if (!(below > 0.0) || !std::isfinite(below))
        throw InputError(where + ".below_ad", "must be a number > 0 (the Ad below which the regime's keys apply)");
      SweepRegime regime{where, below, {}};
      flatten(*r, "", where, regime.overrides, {"below_ad"});
      if (regime.overrides.empty())
        throw InputError(where, std::string("names no scene key to set below Ad = ").append(shortest(below)));
      plan.regimes.push_back(std::move(regime));
    }
  } else if (t.contains("regime")) {
    throw InputError("regime", "must be an array of tables ([[regime]])");
  }

  struct CaseSpec {
    std::string label;
    std::optional<double> ad;
    std::optional<double> box;
    std::vector<std::pair<std::string, std::string>> overrides;
  };
  std::vector<CaseSpec> specs;
  if (const auto* arr = t["case"].as_array()) {
    int n = 0;
    for (const auto& node : *arr) {
      const auto* c = node.as_table();
      const std::string where = "case[" + std::to_string(n++) + "]";
      if (!c) throw InputError(where, "must be a table ([[case]])");
      CaseSpec s;
      s.label = (*c)["label"].value_or(std::string());
      const double ad = number_at(*c, "adhesion_parameter", where);
      if (!std::isnan(ad)) {
        if (!(ad > 0) || !std::isfinite(ad)) throw InputError(where + ".adhesion_parameter", "must be > 0");
        s.ad = ad;
      }
      flatten(*c, "", where, s.overrides, {"label", "adhesion_parameter", "box_in_radii"});
      s.box = box_in_radii(*c, where);
      specs.push_back(std::move(s));
    }
  } else if (t.contains("case")) {
    throw InputError("case", "must be an array of tables ([[case]])");
  }
  if (quick && q)
    if (const auto* keep = (*q)["labels"].as_array()) {  // the quick variant runs only these cases
      std::set<std::string> wanted;
      for (const auto& v : *keep) {
        if (!v.is_string()) throw InputError("quick.labels", "must be an array of case labels");
        wanted.insert(*v.value<std::string>());
      }
      std::vector<CaseSpec> kept;
      for (auto& sp : specs)
        if (wanted.count(sp.label)) kept.push_back(std::move(sp));
      if (kept.empty()) throw InputError("quick.labels", "matches no [[case]] label");
      specs = std::move(kept);
    }
  if (specs.empty()) specs.push_back({});
  auto axes = read_grid(t["grid"].as_table());
  if (quick && q)  // the quick grid replaces the axes it names and adds the others
    for (auto& qa : read_grid((*q)["grid"].as_table())) {
      auto it = std::find_if(axes.begin(), axes.end(), [&](const GridAxis& a) { return a.key == qa.key; });
      if (it != axes.end()) {
        it->values = qa.values;
      } else {
        axes.push_back(qa);
      }
    }

  int index = 0;
  for (const auto& spec : specs) {
    // Odometer over the grid axes (the first axis varies slowest).
    std::vector<std::size_t> at(axes.size(), 0);
    while (true) {
      for (const auto seed : seeds) {
        SweepCase c;
        c.index = index++;
        c.label = spec.label;
        c.seed = seed;
        c.adhesion_target = spec.ad;
        // The profile's keys under the plan's, --set over them (docs/sweeps.md, "Profiles").
        c.overrides = plan.profile.keys;
        const auto from_profile = static_cast<std::ptrdiff_t>(c.overrides.size());
        c.overrides.insert(c.overrides.end(), base.begin(), base.end());
        c.overrides.insert(c.overrides.end(), spec.overrides.begin(), spec.overrides.end());
        for (std::size_t a = 0; a < axes.size(); ++a) {
          if (axes[a].key != reading_key) {
            c.overrides.emplace_back(axes[a].key, axes[a].values[at[a]]);
            continue;
          }
          // [grid] reading = ["rolling-reduced-radius", ...]: a discrete axis of named readings, each its keys.
          const std::string& quoted = axes[a].values[at[a]];
          if (quoted.size() < 2 || quoted.front() != '"')
            throw InputError("grid.reading", "must be an array of reading names (" + reading_names() + ")");
          const Reading& named_reading = reading(quoted.substr(1, quoted.size() - 2), "grid.reading");
          c.reading = named_reading.name;
          c.overrides.insert(c.overrides.end(), named_reading.keys.begin(), named_reading.keys.end());
        }
        c.overrides.insert(c.overrides.end(), sets.begin(), sets.end());
        c.overrides.emplace_back("run.seed", std::to_string(seed));
        for (const auto& [k, v] : c.overrides) scene::apply_override(c.config, k + "=" + v);
        if (const auto box = quick_box ? quick_box : spec.box ? spec.box : base_box) {
          c.config.deposition.box_length = *box * c.config.particle.radius;
          c.overrides.emplace_back("deposition.box_length", shortest(c.config.deposition.box_length));
        }
        if (spec.ad) {
          // U0 from the target Ad (scene::velocity_for_adhesion).
          const double r = c.config.particle.radius;
          const double w = c.config.material.work_of_adhesion, rho = c.config.particle.density;
          if (!(r > 0) || !(w > 0) || !(rho > 0))
            throw InputError("case.adhesion_parameter", "needs particle.radius, particle.density and "
                                                        "material.work_of_adhesion > 0");
          c.config.deposition.velocity = scene::velocity_for_adhesion(*spec.ad, w, rho, r);
          c.overrides.emplace_back("deposition.velocity", shortest(c.config.deposition.velocity));
        }
        // The protocol by regime (docs/reproduction.md, "The protocol"; docs/sweeps.md, "Regimes"): below a
        // regime's Ad its keys apply, except those the case names itself (base, case, grid or --set; a profile's keys
        // give way to a regime's). The Ad is the case's own, before any regime key (none of them may change it).
        const double ad = scene::adhesion_parameter(c.config);
        const std::size_t named = c.overrides.size();
        for (const SweepRegime& regime : plan.regimes) {
          if (!(ad < regime.below_ad)) continue;
          for (const auto& [k, v] : regime.overrides) {
            const bool names_key = std::any_of(c.overrides.begin() + from_profile,
                                               c.overrides.begin() + static_cast<std::ptrdiff_t>(named),
                                               [&](const auto& kv) { return kv.first == k; });
            if (names_key) continue;
            scene::apply_override(c.config, k + "=" + v);
            c.overrides.emplace_back(k, v);
            if (scene::adhesion_parameter(c.config) != ad)
              throw InputError(std::string(regime.where).append(".").append(k),
                               std::string("changes the Ad of case ").append(std::to_string(c.index))
                                   .append(" (a regime may set only keys that leave Ad as it is)"));
          }
        }
        scene::resolve(c.config);
        plan.cases.push_back(std::move(c));
      }
      std::size_t a = axes.size();
      while (a > 0 && ++at[a - 1] == axes[a - 1].values.size()) at[--a] = 0;
      if (a == 0) break;
    }
  }
  // Columns: keys in their first-seen order whose value differs somewhere (a key set only in some cases varies
  // against the default too).
  std::set<std::string> added;
  if (std::any_of(plan.cases.begin(), plan.cases.end(), [](const SweepCase& c) { return !c.reading.empty(); }))
    plan.varied_keys.push_back(reading_key);
  for (const auto& c : plan.cases)
    for (const auto& [k, v] : c.overrides) {
      if (k == "run.seed" || added.count(k)) continue;
      std::set<std::string> values;
      for (const auto& d : plan.cases) values.insert(config_value(d.config, k));
      if (values.size() > 1) plan.varied_keys.push_back(k);
      added.insert(k);
    }
  return plan;
}

nlohmann::json merge_rows(const SweepPlan& plan, const fs::path& out, std::vector<int>* missing) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : plan.cases) {
    const fs::path f = case_dir(out, c.index) / "summary.json";
    if (!case_finished(out, c)) {
      if (missing) missing->push_back(c.index);
      continue;
    }
    std::ifstream in(f);
    nlohmann::json s;
    try {
      in >> s;
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("cannot read " + f.string() + ": " + e.what());
    }
    nlohmann::json r;
    r["index"] = c.index;
    r["label"] = c.label;
    r["seed"] = c.seed;
    for (const auto& k : plan.varied_keys) r[k] = case_value(c, k);
    if (c.adhesion_target) r["adhesion_target"] = *c.adhesion_target;
    for (const char* k : {"adhesion_parameter", "volume_fraction", "coordination_number", "coordination_variance",
                          "coordination_force_bearing", "converged", "wall_time_s", "steps"})
      r[k] = s.value(k, nlohmann::json());
    for (const char* k : reading_columns) r[k] = s.value(k, nlohmann::json());  // (null: an older or thin case)
    r["skip_factor"] = s.contains("work") ? s["work"].value("skip_factor", 0.0) : 0.0;
    r["dir"] = fs::relative(case_dir(out, c.index), out).string();
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string rows_csv(const SweepPlan& plan, const nlohmann::json& rows) {
  std::ostringstream o;
  o << "index,label,seed";
  for (const auto& k : plan.varied_keys) o << ',' << k;
  o << ",adhesion_parameter,volume_fraction,coordination_number,coordination_variance,coordination_force_bearing,"
       "converged,wall_time_s,steps,skip_factor";
  for (const char* k : reading_columns) o << ',' << k;
  o << '\n';
  auto num = [](const nlohmann::json& v, int digits) {
    if (!v.is_number()) return std::string();
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v.get<double>());
    return std::string(buf);
  };
  auto fixed3 = [](const nlohmann::json& v) {
    if (!v.is_number()) return std::string();
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v.get<double>());
    return std::string(buf);
  };
  for (const auto& r : rows) {
    o << r["index"].get<int>() << ',' << r["label"].get<std::string>() << ',' << r["seed"].get<std::int64_t>();
    for (const auto& k : plan.varied_keys) o << ',' << r[k].get<std::string>();
    o << ',' << num(r["adhesion_parameter"], 6) << ',' << num(r["volume_fraction"], 6) << ','
      << num(r["coordination_number"], 6) << ',' << num(r["coordination_variance"], 6) << ','
      << num(r["coordination_force_bearing"], 6) << ','
      << (r["converged"].is_boolean() ? (r["converged"].get<bool>() ? "true" : "false") : "") << ','
      << fixed3(r["wall_time_s"]) << ',' << (r["steps"].is_number() ? r["steps"].dump() : "") << ','
      << num(r["skip_factor"], 6);
    for (const char* k : reading_columns) o << ',' << (r.contains(k) ? num(r[k], 6) : std::string());
    o << '\n';
  }
  return o.str();
}

std::vector<int> write_summary(const SweepPlan& plan, const fs::path& out) {
  std::vector<int> missing;
  const nlohmann::json rows = merge_rows(plan, out, &missing);
  if (!missing.empty()) return missing;
  io::write_text_atomically(out / "summary.csv", rows_csv(plan, rows));
  io::write_text_atomically(out / "summary.json", rows.dump(2) + "\n");
  return missing;
}

std::vector<int> write_partial_summary(const SweepPlan& plan, const fs::path& out) {
  std::vector<int> missing;
  const nlohmann::json rows = merge_rows(plan, out, &missing);
  io::write_text_atomically(out / "summary-partial.csv", rows_csv(plan, rows));
  io::write_text_atomically(out / "summary-partial.json", rows.dump(2) + "\n");
  return missing;
}

void apply_paper_protocol(scene::SceneConfig& cfg) {
  const double ad = scene::adhesion_parameter(cfg);
  cfg.deposition.mode = ad < paper_stream_below_ad ? "stream" : "sequential";
  cfg.run.max_step_ratio = ad < paper_adaptive_below_ad ? paper_max_step_ratio : 1.0;
  cfg.run.patch_lists = ad < paper_adaptive_below_ad;
}

}  // namespace adem::workflow
