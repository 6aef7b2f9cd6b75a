#pragma once
// Checkpoints of a deposition: the primary state at a release boundary (everything else — the grid, the pair
// list, the flight schedules — is rebuilt from it canonically, so a resumed run is bit-identical to an
// uninterrupted one). A binary file of raw little-endian x86-64 dumps, written atomically; the layout is the
// order of the fields below (format 4; format 3, without the contact-radius root and the wake statistics, is
// still read).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "dem/core/contact_table.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/particles.hpp"
#include "dem/core/sleep.hpp"
#include "dem/core/stats.hpp"

namespace adem::io {

struct Checkpoint {
  std::string scene;  // the scene's identity string (scene::scene_identity)
  double time = 0.0, next_release_time = 0.0;
  std::int64_t next_release = 0;
  double quiet_all = 0.0;
  core::RunStats stats;
  core::EnergyCounters energy;
  std::string rng;  // the generator's state as its stream text
  std::vector<Vec3> x, v, w, f, t;
  std::vector<core::State> state;
  std::vector<Vec3> flight_x0, flight_v0;
  std::vector<double> flight_t0;
  std::vector<double> quiet_time;
  std::vector<std::uint32_t> sleep_epoch;
  std::vector<std::pair<std::uint64_t, core::ContactRecord>> pairs;  // ascending keys
  std::vector<core::ContactRecord> floor;
  std::vector<core::DampingLoad> damping;  // empty without the energy budget
  bool has_wake_stats = true;              // false: format 3 (they count from the resume)
  core::WakeStats wake;
  std::vector<Vec3> wake_x;
  std::vector<char> woken;
};

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);
// Reads a checkpoint of this scene: `mismatch` takes the stored scene identity and says how it differs from the
// scene being resumed ("" = it is this scene). InputError "resume" naming the difference otherwise, or when the
// file is not a checkpoint or is truncated.
Checkpoint read_checkpoint(const std::filesystem::path& file,
                           const std::function<std::string(const std::string&)>& mismatch);

}  // namespace adem::io
