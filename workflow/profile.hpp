#pragma once
// Readings of the paper's text and the profile that names the figures' choice of them (docs/reproduction.md,
// "Readings of the paper and the profile"; docs/sweeps.md, "Profiles").
//
// The paper leaves some of its model open to reading (how the rolling yield ξ_crit scales); a reading is a named
// set of scene keys. A profile is a TOML file that names readings and may add scene keys:
//
//   [profile]  name = "paper", description = "...", readings = ["rolling-particle-radius"]
//   [scene]    "material.youngs_modulus" = 1e8, ...        dotted keys as in `adem deposit --set`
//
// A sweep plan names its profile with [plan] profile = "paper-profile.toml" (a path beside the plan); the profile's
// keys go under the plan's own ([base], [[case]], [grid] and regimes set over them). `adem figure` and `adem sweep`
// print the profile they use; --profile FILE replaces a plan's, --profile none drops it (DESIGN's literal reading:
// the built-in defaults of docs/physics.md).
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

namespace adem::workflow {

using KeyValues = std::vector<std::pair<std::string, std::string>>;  // scene key, TOML value text

struct Reading {
  std::string name;         // e.g. "rolling-particle-radius"
  std::string label;        // the readings table's short name (R1, R2, ...)
  std::string what;         // one line: what the reading takes the paper to say
  KeyValues keys;           // the scene keys it sets
};

// Every reading adem knows, the literal one of each question first. Names are unique.
const std::vector<Reading>& readings();
// The reading of that name; InputError at `where` naming the allowed names otherwise.
const Reading& reading(const std::string& name, const std::string& where);
// "rolling-reduced-radius, rolling-particle-radius, ..." (error messages, --help).
std::string reading_names();

struct Profile {
  std::string name;                   // [profile] name (default: the file's stem)
  std::string description;
  std::filesystem::path file;         // empty for the built-in defaults (--profile none)
  std::vector<std::string> readings;  // the names, in the file's order
  KeyValues keys;                     // the readings' keys, then [scene]'s
  bool none() const { return file.empty(); }
};

// Reads and validates a profile: unknown tables or keys, an unknown reading, two readings setting one key, a scene key
// that does not exist or a value out of its range are each one InputError naming the key.
Profile load_profile(const std::filesystem::path& file);
// The profile to use: `choice` "" keeps the one the plan names (`named_by_plan`, empty if it names none: the
// built-in defaults), "none" the built-in defaults, anything else is a profile file.
Profile choose_profile(const std::string& choice, const std::filesystem::path& named_by_plan);

// "paper (validation/plans/paper-profile.toml): rolling-particle-radius" or "none (the built-in defaults)".
std::string describe(const Profile& p);
nlohmann::json to_json(const Profile& p);

}  // namespace adem::workflow
