#pragma once
// The deposition scene: every parameter, named like its TOML key (docs/formats.md), in SI units.
//
// Sources, in order: built-in defaults (the paper's case a and docs/physics.md), a TOML scene file, `--set key=value`
// overrides. resolve() fills the derived defaults (L = 20 r_p, H = 4L, ...) and validates every key once; an
// error names the key and its allowed range. Unknown keys are errors.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "dem/contact/material.hpp"

namespace adem::scene {

enum class ReleaseMode { sequential, stream };

struct DepositionParams {
  std::int64_t count = 1000;       // N
  double velocity = 0.5;           // U0 [m/s], downward
  double box_length = 0.0;         // L [m]; 0 -> 20 r_p
  double release_height = 0.0;     // H [m]; 0 -> 4 L (a particle starts at max(H, z_top + 2 r_p))
  std::string mode = "sequential"; // sequential | stream
  double release_period = 0.0;     // stream mode [s]; 0 -> the time to fall one diameter at U0... see resolve()
  double gravity = contact::gravity;  // g [m/s²] along -z (the paper: 9.81); > 0, so that every rebound comes back
  double lid_height = 0.0;         // [m]; 0 = none: a frictionless elastic lid that mirrors rebounds (docs/deposition.md)
};

struct RunParams {
  std::int64_t seed = 1;
  double time_step_fraction = 0.04;   // dt = fraction · shortest contact period (docs/physics.md)
  double max_step_ratio = 1.0;       // the adaptive step may grow to this x dt where no impact needs dt (1 = fixed)
  double time_step = 0.0;             // fixed dt [s] (0 = from the fraction); refused above the stability limit
  bool analytic_flight = true;        // skip the steps of free flight
  bool rigid_flight = true;           // with analytic_flight: free bound clusters fly as rigid bodies
  bool sleep = true;                  // freeze settled particles
  double max_time = 0.0;              // simulated-time limit [s]; 0 -> automatic (resolve())
  double sleep_velocity = 0.0;        // [m/s]; 0 -> from sleep_energy_fraction (Deposition)
  double sleep_energy_fraction = 1e-2;  // asleep when kinetic energy < this × the smallest contact yield energy
  double sleep_time = 0.0;            // quiet time before sleeping [s]; 0 -> sleep_periods × slowest ringing
  double sleep_periods = 1.0;         // the automatic quiet time, in slowest ringing periods (2 before 2026-12-19)
  double wake_force_fraction = 0.2;   // a sleeper wakes when a contact force on it changes by this × F_C
  double skin = 0.05;                 // neighbour-list skin, in units of r_p (0.1 before 2026-12-19)
  bool patch_lists = false;           // sleep, take-off and wake patch the pair list instead of rebuilding it
  double checkpoint_interval = 0.0;   // wall-clock seconds between checkpoints; 0 -> none
  double max_overlap = 0.5;           // blow-up guard: overlap above this × r_p stops the run
  double stiffness_reduction = 1.0;   // k: run E/k with the compensations of contact::reduce_stiffness (1 = off)
  bool energy_budget = false;         // account the energy budget (summary.json "energy"; +~30 % run time)
  std::string jkr_solver = "newton";  // a(δ): newton (from each contact's previous root) | closed (closed form always)
  std::int64_t threads = 1;           // threads of the force pass's pair loop; the result does not depend on it
};

struct SceneConfig {
  std::string model = "jkr";  // contact.model: jkr | hertz
  contact::Sphere particle{};
  contact::Material material{};
  DepositionParams deposition{};
  RunParams run{};

  contact::NormalModel normal_model() const { return contact::parse_normal_model("contact.model", model); }
  ReleaseMode release_mode() const;
  bool closed_form_jkr() const;  // run.jkr_solver == "closed" (throws InputError on another word than newton, closed)
};

// Reads a TOML scene file into cfg (keys not in the file keep their values). Throws InputError.
void load_toml(SceneConfig& cfg, const std::filesystem::path& file);
// Applies one "key=value" override (value in TOML syntax: 1e-6, true, "stream" or stream).
void apply_override(SceneConfig& cfg, const std::string& assignment);
// Fills derived defaults and validates everything. Throws InputError naming the key.
void resolve(SceneConfig& cfg);

nlohmann::json to_json(const SceneConfig& cfg);
std::string to_toml(const SceneConfig& cfg);
// The scene a configuration describes, as one string (its JSON without the keys that only say how it is run:
// run.checkpoint_interval and run.jkr_solver, which a resumed checkpoint or a rerun sweep may change). Keys
// added by later versions compare at legacy_defaults() when read from an older file.
std::string scene_identity(const SceneConfig& cfg);
// The identity of a scene stored as an identity string by an earlier run (a checkpoint): its keys read back into
// legacy_defaults(), so that keys added since compare at the values the run had. An unknown or mistyped key, or text
// that is not such JSON, gives an empty string (which matches no identity).
std::string scene_identity_read_back(const std::string& stored);
// How a stored identity (read back) differs from the current one, key by key ("material.restitution = 0.5 there,
// 0.6 here, ..."); "" when they are the same scene.
std::string scene_identity_difference(const std::string& stored, const std::string& current);
// What the keys an older file does not have stood for when it was written: the defaults, except where a key's
// default changed after the key was added (run.sleep_periods: 2, the quiet time before 2026-12-19). Older scene
// files, checkpoints and sweep cases are read into this, so that they keep meaning the scene they ran.
SceneConfig legacy_defaults();
// The paper's gravity check (Sec. 2.2): the relative velocity increment ΔU = (U - U0)/U0 of a release falling
// the injection height H under the scene's gravity g, U = sqrt(U0² + 2 g H). The paper keeps ΔU < 4 % in every run, so that the
// impact speed is U0 and Ad is the impact's; with H = 4 L = 80 r_p that needs U0 > sqrt(2 g H / 0.0816), about
// 0.98 m/s at r_p = 50 µm (docs/deposition.md). Needs a resolved configuration (H, U0 > 0).
double gravity_velocity_increment(const DepositionParams& d);
// The paper's bound on it (Sec. 2.2).
inline constexpr double paper_velocity_increment_max = 0.04;
// The largest release height that keeps ΔU below `increment` at the release speed U0 and gravity g:
// H = U0² ((1 + ΔU)² - 1) / (2 g).
double release_height_for_increment(double velocity, double gravity, double increment);
// The adhesion parameter Ad = ω / (2 ρ_p U0² R), R = r_p/2 the effective radius of a particle pair (paper §3.1;
// docs/physics.md): the one formula of the code, and its inverse, the release speed of a target Ad.
double adhesion_parameter(double work_of_adhesion, double density, double velocity, double particle_radius);
double adhesion_parameter(const SceneConfig& cfg);
double velocity_for_adhesion(double ad, double work_of_adhesion, double density, double particle_radius);
// The scene's two other groups (docs/deposition.md, "Gravity and the 50 µm packings"; with Ad, ΔU and the
// dimensionless material constants they fix the packing in units of r_p):
// ω/(E R), the elastic group of the JKR capture (R = r_p/2 of a particle pair, E the Young's modulus);
double elastic_group(const SceneConfig& cfg);
// the weight number B = m g r_p / (4 F_C ξ_crit): the torque of a particle's weight at a lever r_p over the rolling
// yield k_r ξ_crit of a pair contact at a = a0 (k_r = 4 F_C), = (8/9) ρ g r_p² / (ω θ_crit); +inf without adhesion.
double weight_number(const SceneConfig& cfg);
// Every key with its one-line description (for --help and the docs).
std::vector<std::pair<std::string, std::string>> key_descriptions();

}  // namespace adem::scene
