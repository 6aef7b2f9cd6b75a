#include "dem/scene/config.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <toml++/toml.h>
#include <type_traits>
#include <variant>

#include "dem/common/check.hpp"
#include "dem/common/spelling.hpp"
#include "dem/contact/pair.hpp"
#include "dem/contact/scaling.hpp"

namespace adem::scene {

namespace {

using Target = std::variant<double*, std::int64_t*, bool*, std::string*>;

struct Key {
  std::string name;  // "table.field"
  Target target;
  std::string help;
  std::string table() const { return name.substr(0, name.find('.')); }
  std::string field() const { return name.substr(name.find('.') + 1); }
};

std::vector<Key> keys(SceneConfig& c) {
  auto& m = c.material;
  auto& d = c.deposition;
  auto& r = c.run;
  std::vector<Key> out{
      {"contact.model", &c.model, "normal contact model: jkr | hertz"},
      {"particle.radius", &c.particle.radius, "particle radius r_p [m]"},
      {"particle.density", &c.particle.density, "particle density rho_p [kg/m^3]"},
  };
  for (const contact::MaterialField& f : contact::material_fields)  // the material's one list (material.hpp)
    out.push_back({std::string("material.") + f.name, &(m.*f.member), f.help});
  std::vector<Key> rest{
      {"deposition.count", &d.count, "number of particles N"},
      {"deposition.velocity", &d.velocity, "release velocity U0 [m/s], downward"},
      {"deposition.box_length", &d.box_length, "periodic box side L [m]; 0 = 20 r_p"},
      {"deposition.release_height", &d.release_height, "release height H [m]; 0 = 4 L"},
      {"deposition.mode", &d.mode, "release protocol: sequential | stream"},
      {"deposition.release_period", &d.release_period, "stream mode: time between releases [s]"},
      {"deposition.gravity", &d.gravity, "gravitational acceleration g [m/s^2] along -z (> 0; the paper: 9.81)"},
      {"deposition.lid_height", &d.lid_height,
       "height [m] of a frictionless elastic lid that mirrors rebounds back down; 0 = none (the paper's open box)"},
      {"run.seed", &r.seed, "random seed (release positions)"},
      {"run.time_step_fraction", &r.time_step_fraction, "dt = fraction x shortest contact period"},
      {"run.time_step", &r.time_step, "fixed time step [s]; 0 = derived from the fraction"},
      {"run.max_step_ratio", &r.max_step_ratio,
       "adaptive time step: up to this x dt while no contact needs the impact's dt, in [1, 64]; 1 = fixed (docs/deposition.md)"},
      {"run.analytic_flight", &r.analytic_flight, "jump free flight analytically (false = integrate it)"},
      {"run.rigid_flight", &r.rigid_flight,
       "with analytic_flight: a free bound cluster that moves rigidly flies as one rigid body (false = integrate it)"},
      {"run.sleep", &r.sleep, "freeze settled particles (false = integrate all, every step)"},
      {"run.max_time", &r.max_time, "simulated-time limit [s]; 0 = automatic"},
      {"run.sleep_velocity", &r.sleep_velocity, "sleep/rest speed threshold [m/s]; 0 = from the energy fraction"},
      {"run.sleep_energy_fraction", &r.sleep_energy_fraction, "asleep below this x the smallest contact yield energy"},
      {"run.sleep_time", &r.sleep_time, "quiet time before a particle sleeps [s]; 0 = automatic"},
      {"run.sleep_periods", &r.sleep_periods, "automatic quiet time, in slowest ringing periods (0, 100]"},
      {"run.wake_force_fraction", &r.wake_force_fraction, "force change (x F_C) that wakes a sleeper"},
      {"run.skin", &r.skin, "neighbour-list skin [r_p]"},
      {"run.patch_lists", &r.patch_lists,
       "sleep, take-off and wake patch the pair list instead of rebuilding it (the same physics, other bits; "
       "docs/deposition.md)"},
      {"run.checkpoint_interval", &r.checkpoint_interval, "wall seconds between checkpoints; 0 = none"},
      {"run.max_overlap", &r.max_overlap, "blow-up guard: largest overlap [r_p]"},
      {"run.energy_budget", &r.energy_budget, "account the energy budget: summary.json energy (costs ~30 % run time; docs/deposition.md)"},
      {"run.jkr_solver", &r.jkr_solver,
       "JKR a(delta): newton (from each contact's previous root) | closed (closed form at every evaluation, the "
       "arithmetic before 2026-12-18; not part of a checkpoint's identity)"},
      {"run.threads", &r.threads,
       "threads of the pair loop, 1-64: the same result to the bit (not part of a checkpoint's identity); slower than "
       "one on the 2-core machine it was measured on (docs/benchmarks.md, \"Threads\")"},
      {"run.stiffness_reduction", &r.stiffness_reduction,
       "k >= 1: run E/k with w/k^0.4, mu_f, xi_crit x k^0.4, twisting factor / k^0.2 (docs/parameters.md); 1 = off"},
  };
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

// "unknown key", with the closest key name when the name looks mistyped.
InputError unknown_key(const std::vector<Key>& ks, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& k : ks) names.push_back(k.name);
  return InputError(name, "unknown key" + spelling::did_you_mean(name, names) + " (see `adem deposit --list-keys`)");
}

const Key* find(const std::vector<Key>& ks, const std::string& name) {
  for (const auto& k : ks)
    if (k.name == name) return &k;
  return nullptr;
}

void assign(const Key& k, const toml::node& v) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) {
          if (auto x = v.value<double>()) {  // integers convert too
            *p = *x;
            return;
          }
          throw InputError(k.name, "must be a number");
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          if (v.is_integer()) {
            *p = *v.value<std::int64_t>();
            return;
          }
          if (auto x = v.value<double>(); x && std::floor(*x) == *x && std::abs(*x) < 9e15) {
            *p = static_cast<std::int64_t>(*x);
            return;
          }
          throw InputError(k.name, "must be an integer");
        } else if constexpr (std::is_same_v<T, bool>) {
          // Only a TOML boolean: toml++ would also convert an integer (sleep = 1) to true.
          if (v.is_boolean()) {
            *p = *v.value<bool>();
            return;
          }
          throw InputError(k.name, "must be true or false");
        } else {
          if (auto x = v.value<std::string>()) {
            *p = *x;
            return;
          }
          throw InputError(k.name, "must be a string");
        }
      },
      k.target);
}

void walk(const toml::table& t, const std::string& prefix, const std::vector<Key>& ks) {
  for (const auto& [name, node] : t) {
    const std::string full = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const auto* sub = node.as_table()) {
      walk(*sub, full, ks);
      continue;
    }
    const Key* k = find(ks, full);
    if (!k) throw unknown_key(ks, full);
    assign(*k, node);
  }
}

}  // namespace

bool SceneConfig::closed_form_jkr() const {
  if (run.jkr_solver == "newton") return false;
  if (run.jkr_solver == "closed") return true;
  throw InputError("run.jkr_solver", "must be one of newton, closed, got '" + run.jkr_solver + "'");
}

ReleaseMode SceneConfig::release_mode() const {
  if (deposition.mode == "sequential") return ReleaseMode::sequential;
  if (deposition.mode == "stream") return ReleaseMode::stream;
  throw InputError("deposition.mode", "must be one of sequential, stream, got '" + deposition.mode + "'");
}

void load_toml(SceneConfig& cfg, const std::filesystem::path& file) {
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    std::ostringstream msg;
    msg << file.string();
    if (src.begin) msg << ":" << src.begin.line << ":" << src.begin.column;
    msg << ": " << e.description();
    throw InputError("", msg.str());
  }
  walk(t, "", keys(cfg));
}

void apply_override(SceneConfig& cfg, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("set", "expects key=value, got '" + assignment + "'");
  auto trim = [](std::string s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  const std::string key = trim(assignment.substr(0, eq));
  std::string value = trim(assignment.substr(eq + 1));
  const auto ks = keys(cfg);
  const Key* k = find(ks, key);
  if (!k) throw unknown_key(ks, key);
  // Bare words are strings (mode=stream); everything else is parsed as a TOML value.
  if (std::holds_alternative<std::string*>(k->target) && !value.empty() && value.front() != '"') value = '"' + value + '"';
  if (value == "nan" || value == "+nan" || value == "-nan") value = "nan";
  toml::table t;
  try {
    t = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    throw InputError(key, "cannot parse the value '" + value + "'");
  }
  assign(*k, *t.get("v"));
}

void resolve(SceneConfig& cfg) {
  (void)cfg.normal_model();
  (void)cfg.release_mode();
  (void)cfg.closed_form_jkr();
  contact::validate(cfg.particle);
  contact::validate(cfg.material);
  auto& d = cfg.deposition;
  auto& r = cfg.run;
  const double rp = cfg.particle.radius;
  if (d.count < 1 || d.count > 100000000) throw InputError("deposition.count", "must be in [1, 1e8], got " + std::to_string(d.count));
  check::positive("deposition.velocity", d.velocity, "m/s");
  check::non_negative("deposition.box_length", d.box_length, "m");
  check::non_negative("deposition.release_height", d.release_height, "m");
  check::non_negative("deposition.release_period", d.release_period, "s");
  check::positive("deposition.gravity", d.gravity, "m/s^2");
  if (d.box_length == 0.0) d.box_length = 20.0 * rp;
  if (d.box_length < 4.0 * rp)
    throw InputError("deposition.box_length", "must be >= 4 r_p (" + check::format_value(4.0 * rp) + " m), got " +
                                                  check::format_value(d.box_length));
  if (d.release_height == 0.0) d.release_height = 4.0 * d.box_length;
  check::non_negative("deposition.lid_height", d.lid_height, "m");
  // A released particle must fit under the lid with a skin to spare.
  const double lid_min = d.release_height + rp * (1.0 + r.skin);
  if (d.lid_height > 0.0 && d.lid_height <= lid_min)
    throw InputError("deposition.lid_height", "must be above the release height + r_p (1 + run.skin) = " +
                                                  check::format_value(lid_min) + " m, got " +
                                                  check::format_value(d.lid_height));
  // Without adhesion the paper's rolling resistance (∝ F_C) vanishes: a sphere set rolling on the floor rolls for
  // ever, and a sequential deposition, which waits for rest before each release, never goes on (docs/physics.md,
  // "Rolling friction").
  if (!contact::adhesive(cfg.normal_model(), cfg.material) && cfg.material.rolling_friction == 0.0 && cfg.release_mode() == ReleaseMode::sequential)
    throw InputError("material.rolling_friction",
                     "must be > 0 in a sequential deposition without adhesion (the paper's rolling resistance scales "
                     "with F_C = 0, and a sphere rolling on the floor never comes to rest; e.g. 0.05), or use "
                     "deposition.mode = stream");
  // Stream mode default: one release per time the column of fresh particles advances by one diameter at U0 over
  // the box area, i.e. a volume flux of about one particle per (L² · 2r_p) per (2r_p/U0).
  if (d.release_period == 0.0) d.release_period = 2.0 * rp / d.velocity;
  if (r.seed < 0) throw InputError("run.seed", "must be >= 0, got " + std::to_string(r.seed));
  check::in_range("run.time_step_fraction", r.time_step_fraction, 0.0, 1.0, true, false);
  check::non_negative("run.time_step", r.time_step, "s");
  check::finite("run.max_step_ratio", r.max_step_ratio);
  if (!(r.max_step_ratio >= 1.0 && r.max_step_ratio <= 64.0))
    throw InputError("run.max_step_ratio", "must be in [1, 64] (1 = a fixed step), got " + check::format_value(r.max_step_ratio));
  if (r.max_step_ratio > 1.0 && d.lid_height > 0.0)
    throw InputError("run.max_step_ratio", "must be 1 with a lid (deposition.lid_height > 0): the lid's contact does not "
                                           "enter the adaptive step");
  check::non_negative("run.max_time", r.max_time, "s");
  check::non_negative("run.sleep_velocity", r.sleep_velocity, "m/s");
  check::non_negative("run.sleep_time", r.sleep_time, "s");
  check::in_range("run.sleep_periods", r.sleep_periods, 0.0, 100.0, true, false);
  check::non_negative("run.wake_force_fraction", r.wake_force_fraction);
  if (r.threads < 1 || r.threads > 64)
    throw InputError("run.threads", "must be in [1, 64], got " + std::to_string(r.threads));
  check::in_range("run.skin", r.skin, 0.0, 2.0, true, false);
  check::non_negative("run.checkpoint_interval", r.checkpoint_interval, "s");
  check::in_range("run.max_overlap", r.max_overlap, 0.0, 1.0, true, false);
  check::finite("run.stiffness_reduction", r.stiffness_reduction);
  if (!(r.stiffness_reduction >= 1.0))
    throw InputError("run.stiffness_reduction", "must be >= 1 (1 = off), got " + check::format_value(r.stiffness_reduction));
  // The compensated critical rolling angle θ_crit·k^(2/5) must stay a valid angle (<= 1).
  try {
    contact::validate(contact::reduce_stiffness(cfg.material, r.stiffness_reduction));
  } catch (const InputError& e) {
    throw InputError("run.stiffness_reduction", "too large for this material: the reduced " + e.key() + " " + e.detail());
  }
  check::in_range("run.sleep_energy_fraction", r.sleep_energy_fraction, 0.0, 1.0, true, false);
  if (r.max_time == 0.0) {
    // Generous: every particle may fall the whole release height, bounce like a ball on a floor with the
    // restitution e (total flight of all rebounds 2U/g · e/(1 - e) at impact speed U, at least one full-speed
    // rebound 2U/g; e capped at 0.99), and take a millisecond to settle. Rebounds cost no steps (analytic flight).
    const double fall = std::sqrt(2.0 * (d.release_height + d.box_length) / d.gravity);
    const double impact = std::sqrt(d.velocity * d.velocity + 2.0 * d.gravity * (d.release_height + d.box_length));
    const double e = std::min(cfg.material.restitution, 0.99);
    const double rebounds = 2.0 * impact / d.gravity * std::max(1.0, e / (1.0 - e));
    r.max_time = static_cast<double>(d.count) * (std::min(fall, d.release_height / d.velocity) + rebounds + 1e-3) +
                 (cfg.release_mode() == ReleaseMode::stream ? static_cast<double>(d.count) * d.release_period : 0.0);
  }
}

double gravity_velocity_increment(const DepositionParams& d) {
  return std::sqrt(1.0 + 2.0 * d.gravity * d.release_height / (d.velocity * d.velocity)) - 1.0;
}

double release_height_for_increment(double velocity, double gravity, double increment) {
  return velocity * velocity * ((1.0 + increment) * (1.0 + increment) - 1.0) / (2.0 * gravity);
}

double adhesion_parameter(double work_of_adhesion, double density, double velocity, double particle_radius) {
  const double R = 0.5 * particle_radius;
  return work_of_adhesion / (2.0 * density * velocity * velocity * R);
}

double adhesion_parameter(const SceneConfig& cfg) {
  return adhesion_parameter(cfg.material.work_of_adhesion, cfg.particle.density, cfg.deposition.velocity,
                            cfg.particle.radius);
}

double velocity_for_adhesion(double ad, double work_of_adhesion, double density, double particle_radius) {
  const double R = 0.5 * particle_radius;
  return std::sqrt(work_of_adhesion / (2.0 * density * R * ad));
}

double elastic_group(const SceneConfig& cfg) {
  const contact::PairConstants pc = contact::make_pair(cfg.material, cfg.particle, cfg.particle);
  return cfg.material.work_of_adhesion / (cfg.material.youngs_modulus * pc.R);
}

double weight_number(const SceneConfig& cfg) {
  const contact::PairConstants pc = contact::make_pair(cfg.material, cfg.particle, cfg.particle);
  const double yield = 4.0 * pc.F_C * pc.xi_crit;  // k_r ξ_crit at a = a0
  const double torque = cfg.particle.mass() * cfg.deposition.gravity * cfg.particle.radius;
  return yield > 0.0 ? torque / yield : std::numeric_limits<double>::infinity();
}

std::string scene_identity(const SceneConfig& cfg) {
  nlohmann::json j = to_json(cfg);
  j["run"].erase("checkpoint_interval");
  j["run"].erase("jkr_solver");  // the arithmetic of a(δ), not the scene
  j["run"].erase("threads");     // the same bits on any number
  // A fixed step (the default) is the scene every record before the adaptive step described: its identity stays.
  if (cfg.run.max_step_ratio == 1.0) j["run"].erase("max_step_ratio");
  if (!cfg.run.patch_lists) j["run"].erase("patch_lists");  // (likewise: the rebuilt list of every earlier record)
  return j.dump();
}

std::string scene_identity_difference(const std::string& stored, const std::string& current) {
  if (stored == current) return {};
  const nlohmann::json a = nlohmann::json::parse(stored, nullptr, false);
  const nlohmann::json b = nlohmann::json::parse(current, nullptr, false);
  if (!a.is_object() || !b.is_object()) return "its scene record cannot be read";
  std::string out;
  for (const auto& [table, fields] : b.items())
    for (const auto& [field, now] : fields.items()) {
      const bool has = a.contains(table) && a[table].contains(field);
      if (has && a[table][field] == now) continue;
      out += (out.empty() ? "" : ", ") + table + "." + field + " = " + (has ? a[table][field].dump() : "?") +
             " there, " + now.dump() + " here";
    }
  return out.empty() ? "its scene record differs" : out;
}

SceneConfig legacy_defaults() {
  SceneConfig cfg;
  // run.sleep_periods appeared on 2026-12-18 with the default 2 (the fixed quiet time until then) and became 1 on
  // 2026-12-19 (one period is as accurate on both bench scenes and cheaper; docs/benchmarks.md): a file without
  // the key ran with 2.
  cfg.run.sleep_periods = 2.0;
  return cfg;
}

std::string scene_identity_read_back(const std::string& stored) {
  const nlohmann::json j = nlohmann::json::parse(stored, nullptr, false);
  if (!j.is_object()) return {};
  SceneConfig cfg = legacy_defaults();
  std::size_t read = 0;
  for (const auto& k : keys(cfg)) {
    const std::string table = k.table(), field = k.field();
    if (!j.contains(table) || !j[table].contains(field)) continue;  // added since: its value then
    bool ok = true;
    std::visit(
        [&](auto* p) {
          using T = std::decay_t<decltype(*p)>;
          const auto& v = j[table][field];
          if constexpr (std::is_same_v<T, bool>)
            ok = v.is_boolean();
          else if constexpr (std::is_same_v<T, std::string>)
            ok = v.is_string();
          else
            ok = v.is_number();
          if (ok) *p = v.get<T>();
        },
        k.target);
    if (!ok) return {};
    ++read;
  }
  std::size_t stored_keys = 0;
  for (const auto& [table, fields] : j.items()) stored_keys += fields.is_object() ? fields.size() : 1;
  if (read != stored_keys) return {};  // a key this version does not know
  return scene_identity(cfg);
}

nlohmann::json to_json(const SceneConfig& cfg) {
  SceneConfig copy = cfg;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& k : keys(copy)) {
    const std::string table = k.table(), field = k.field();
    std::visit([&](auto* p) { j[table][field] = *p; }, k.target);
  }
  return j;
}

// TOML text of the resolved scene, one table per key prefix, numbers in their shortest round-trip form.
std::string to_toml(const SceneConfig& cfg) {
  SceneConfig copy = cfg;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> tables;
  for (const auto& k : keys(copy)) {
    const std::string table = k.table(), field = k.field();
    std::string value = std::visit(
        [](auto* p) -> std::string {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, double>) {
            char buf[32];
            const auto res = std::to_chars(buf, buf + sizeof buf, *p);
            std::string v(buf, res.ptr);
            if (v.find_first_of(".eEn") == std::string::npos) v += ".0";  // keep it a TOML float
            return v;
          } else if constexpr (std::is_same_v<T, std::int64_t>) {
            return std::to_string(*p);
          } else if constexpr (std::is_same_v<T, bool>) {
            return *p ? "true" : "false";
          } else {
            return "\"" + *p + "\"";
          }
        },
        k.target);
    tables[table].emplace_back(field, value);
  }
  std::ostringstream os;
  for (const auto& [name, fields] : tables) {
    os << "[" << name << "]\n";
    for (const auto& [field, value] : fields) os << field << " = " << value << "\n";
    os << "\n";
  }
  return os.str();
}

std::vector<std::pair<std::string, std::string>> key_descriptions() {
  SceneConfig c;
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : keys(c)) out.emplace_back(k.name, k.help);
  return out;
}

}  // namespace adem::scene
