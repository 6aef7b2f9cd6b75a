#include "workflow/profile.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "dem/common/error.hpp"
#include "dem/io/input_file.hpp"
#include "dem/scene/config.hpp"
#include "workflow/toml_keys.hpp"

namespace adem::workflow {

namespace fs = std::filesystem;

const std::vector<Reading>& readings() {
  // The rolling yield (paper §2.1: "a critical rolling angle θ_crit = ξ_crit/R ... around 0.6–1.0 %"), which R and
  // whether ξ_crit is a length of the material (docs/reproduction.md, "Readings of the rolling yield"). With
  // R = r_p/2 (docs/physics.md) θ_crit against r_p is θ_crit = 2·1 % against R.
  static const std::vector<Reading> all = {
      {"rolling-reduced-radius", "R1", "xi_crit = 1 % of the reduced radius R = r_p/2 (DESIGN's literal reading)",
       {{"material.critical_rolling_angle", "0.01"}, {"material.critical_rolling_length", "0.0"}}},
      {"rolling-particle-radius", "R2", "xi_crit = 1 % of the particle radius r_p (theta_crit = 0.02 against R)",
       {{"material.critical_rolling_angle", "0.02"}, {"material.critical_rolling_length", "0.0"}}},
      {"rolling-length-5nm", "R3a", "xi_crit = 5 nm for every size (a length of the material)",
       {{"material.critical_rolling_length", "5e-09"}}},
      {"rolling-length-50nm", "R3b", "xi_crit = 50 nm for every size (a length of the material)",
       {{"material.critical_rolling_length", "5e-08"}}},
  };
  return all;
}

std::string reading_names() {
  std::string s;
  for (const Reading& r : readings()) s.append(s.empty() ? "" : ", ").append(r.name);
  return s;
}

const Reading& reading(const std::string& name, const std::string& where) {
  for (const Reading& r : readings())
    if (r.name == name) return r;
  throw InputError(where, "unknown reading '" + name + "' (one of: " + reading_names() + ")");
}

Profile load_profile(const fs::path& file) {
  io::require_file("profile", file, "the profile file");
  const toml::table t = parse_toml_file("profile", file.string());
  for (const auto& [name, node] : t) {
    const std::string k(name.str());
    if (k != "profile" && k != "scene") throw InputError(k, "unknown profile table (allowed: profile, scene)");
  }
  Profile p;
  p.file = file;
  p.name = file.stem().string();
  if (const auto* head = t["profile"].as_table()) {
    for (const auto& [name, node] : *head) {
      const std::string k(name.str());
      if (k != "name" && k != "description" && k != "readings")
        throw InputError("profile." + k, "unknown key (allowed: name, description, readings)");
    }
    p.name = (*head)["name"].value_or(p.name);
    p.description = (*head)["description"].value_or(std::string());
    if (const auto* rs = (*head)["readings"].as_array()) {
      for (const auto& v : *rs) {
        if (!v.is_string()) throw InputError("profile.readings", "must be an array of reading names (" + reading_names() + ")");
        p.readings.push_back(*v.value<std::string>());
      }
    } else if (head->contains("readings")) {
      throw InputError("profile.readings", "must be an array of reading names, e.g. [\"rolling-particle-radius\"]");
    }
  } else if (t.contains("profile")) {
    throw InputError("profile", "must be a table ([profile])");
  }
  // The readings' keys, each set by one reading only (two readings of one question contradict each other).
  for (const std::string& name : p.readings) {
    const Reading& r = reading(name, "profile.readings");
    for (const auto& kv : r.keys) {
      const auto clash = std::find_if(p.keys.begin(), p.keys.end(), [&](const auto& e) { return e.first == kv.first; });
      if (clash != p.keys.end())
        throw InputError("profile.readings", "'" + name + "' sets " + kv.first + " as an earlier reading does (name one reading per question)");
      p.keys.push_back(kv);
    }
  }
  if (const auto* scene = t["scene"].as_table()) {
    KeyValues extra;
    flatten(*scene, "", "scene", extra, {});
    p.keys.insert(p.keys.end(), extra.begin(), extra.end());
  } else if (t.contains("scene")) {
    throw InputError("scene", "must be a table ([scene]) of scene keys");
  }
  // Every key exists and takes its value (apply_override and resolve name the key otherwise).
  scene::SceneConfig cfg;
  for (const auto& [k, v] : p.keys) scene::apply_override(cfg, k + "=" + v);
  scene::resolve(cfg);
  return p;
}

Profile choose_profile(const std::string& choice, const fs::path& named_by_plan) {
  if (choice == "none") return Profile{"none", "the built-in defaults (DESIGN's literal reading)", {}, {}, {}};
  if (!choice.empty()) return load_profile(choice);
  if (!named_by_plan.empty()) return load_profile(named_by_plan);
  return choose_profile("none", {});
}

std::string describe(const Profile& p) {
  if (p.none()) return "none (the built-in defaults)";
  std::string s = p.name + " (" + p.file.string() + ")";
  std::string rs;
  for (const auto& r : p.readings) rs.append(rs.empty() ? "" : ", ").append(r);
  if (!rs.empty()) s.append(": ").append(rs);
  return s;
}

nlohmann::json to_json(const Profile& p) {
  nlohmann::json keys = nlohmann::json::object();
  for (const auto& [k, v] : p.keys) keys[k] = v;
  return {{"name", p.name},
          {"file", p.none() ? nlohmann::json(nullptr) : nlohmann::json(p.file.string())},
          {"readings", p.readings},
          {"keys", keys}};
}

}  // namespace adem::workflow
