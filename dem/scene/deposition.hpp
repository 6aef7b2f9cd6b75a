#pragma once
// The paper's deposition scene (docs/deposition.md): N spheres released one after another at random (x, y) from
// height H with velocity -U0 onto the JKR floor z = 0 of an L × L box periodic in x and y, under gravity, until
// everything is at rest.
//
// This file is the protocol: the releases (sequential: the next one once the scene is quiescent; stream: one every
// release period), the stop criteria, and the step that composes the engine's rooms (dem/core):
//   integrator.hpp   velocity Verlet: kick, drift, wrap
//   force_pass.hpp   pair list, contact table, contact-law evaluation, energy ledger; returns the contact events
//   sleep.hpp        sleep and wake: settled particles are frozen, woken by the force pass's events
//   flights.hpp      analytic single flights and rigid flights of free bound clusters
// With nothing active and nothing due, time jumps to the next event (release or end of a flight). Each skip has a
// switch for a full reference run (run.analytic_flight, run.rigid_flight, run.sleep).
// Determinism: the derived state (grid, lists, flight schedules) is rebuilt from scratch at every release, so a
// run resumed from a checkpoint (taken at a release, dem/io/checkpoint.hpp) is bit-identical to an uninterrupted one.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "dem/contact/model.hpp"
#include "dem/contact/timescales.hpp"
#include "dem/core/box.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/flights.hpp"
#include "dem/core/force_pass.hpp"
#include "dem/core/population.hpp"
#include "dem/core/sleep.hpp"
#include "dem/core/stats.hpp"
#include "dem/scene/config.hpp"

namespace adem::scene {

using core::OutputContact;
using core::RunStats;
using core::WakeStats;
using core::EnergyBudget;

struct Progress {
  std::int64_t released = 0, total = 0;
  double time = 0.0;
  std::int64_t active = 0, sleeping = 0;
};

class Deposition {
 public:
  // cfg must have been resolve()d.
  explicit Deposition(const SceneConfig& cfg);

  // Runs until all particles are released and at rest, or until run.max_time. Calls progress (if set) now and
  // then, and checkpoint(deposition) at release boundaries once run.checkpoint_interval wall seconds have passed.
  // Returns true if the packing came to rest (converged).
  bool run(const std::function<void(const Progress&)>& progress = {},
           const std::function<void(const Deposition&)>& checkpoint = {});
  // Makes run() stop once the simulated time reaches t [s] as well (a partial run, not part of the scene: a run
  // resumed from a checkpoint can be taken to a given moment and no further). A step ends just past t; a jump over
  // a time with nothing to integrate ends at t, with the flights still in the air.
  void stop_at(double t) { stop_time_ = t; }
  // Why run() returned: the packing came to rest, the stop time of stop_at, or run.max_time.
  enum class Stop { at_rest, stop_time, max_time };
  Stop stopped_by() const { return stopped_by_; }

  // State.
  const SceneConfig& config() const { return cfg_; }
  const core::ParticleStore& particles() const { return pop_.p; }
  const RunStats& stats() const { return stats_; }
  const WakeStats& wake_stats() const { return sleep_.stats(); }
  double time() const { return time_; }
  // The fixed step dt0 (the adaptive step, run.max_step_ratio > 1, grows from it: core/step_size.hpp).
  double time_step() const { return step_size_.base(); }
  // Simulated time integrated per step, in units of dt0 (1 for a fixed step).
  double mean_step_ratio() const;
  std::int64_t released() const { return next_release_; }
  bool converged() const { return converged_; }
  const contact::TimeScales& time_scales() const { return ts_; }
  const core::SleepRule& sleep_rule() const { return sleep_.rule(); }
  // Force passes whose pair loop ran on run.threads threads (since this object was made).
  std::int64_t threaded_passes() const { return pass_.threaded_passes(); }
  // Pair-list patches instead of builds (run.patch_lists; since construction or the resume: not checkpointed).
  std::int64_t list_patches() const { return list_patches_; }
  // Every contact of the packing (pairs in contact or in a JKR neck, floor contacts), evaluated now with dt = 0,
  // in a canonical order (i ascending, then j; floor first).
  std::vector<OutputContact> contacts() const { return pass_.contacts(pop_.p, box_); }
  // Total kinetic energy of the released particles [J].
  double kinetic_energy() const;
  // The energy budget now (dem/core/energy.hpp): the state functions evaluated now and the cumulative terms.
  // With run.energy_budget = false only the state functions are meaningful.
  EnergyBudget energy() const;

  // Stress testing: moves every landed particle by an independent random displacement uniform in the cube
  // [-amplitude, amplitude]³ (the centre kept at z ≥ 0), wakes it and rebuilds the derived state; a
  // further run() settles the perturbed packing again. The energy the move puts in (the change of the state
  // functions) is added to the injected energy.
  void perturb(double amplitude, std::uint64_t seed);

  // Checkpoints (dem/io/checkpoint.hpp): the primary state at a release boundary; load() replaces this run's state.
  void save(const std::filesystem::path& file) const;
  void load(const std::filesystem::path& file);

 private:
  struct Setup;
  Deposition(const SceneConfig& cfg, const Setup& s);

  bool release_next();  // false: no room under the lid now (nothing released)
  double packed_top();
  void rebuild_all();  // canonical: grid, lists, flight schedules from the primary state
  void build_lists();
  bool quiescent() const;
  void step();
  // After the second kick: sleep, wake, take off, land.
  void settle(std::vector<std::pair<std::uint32_t, core::WakeCause>>& wake);
  void check_health(std::uint32_t i) const;

  SceneConfig cfg_;
  contact::TimeScales ts_;
  core::PeriodicBox box_;
  core::StepSize step_size_;
  double dt_ = 0.0;  // this step's (dt0, or the adaptive step)
  Vec3 g_vec_ = Vec3::Zero();  // deposition.gravity [m/s²] along -z
  double max_overlap_ = 0.0;

  core::Population pop_;
  core::ForcePass pass_;
  core::EnergyLedger ledger_;
  core::SleepWake sleep_;
  core::Flights flights_;

  std::mt19937_64 rng_;
  double time_ = 0.0;
  double stop_time_ = std::numeric_limits<double>::infinity();
  double next_release_time_ = 0.0;
  std::int64_t next_release_ = 0;
  double quiet_all_ = 0.0;  // full runs: how long the whole scene has been quiet
  std::vector<std::uint32_t> ripe_, untouched_;  // settle's lists of the step, kept to reuse their storage
  std::vector<std::uint32_t> packed_parent_;     // packed_top's union–find over the active particles
  std::vector<char> packed_grounded_;
  bool converged_ = false;
  Stop stopped_by_ = Stop::at_rest;
  RunStats stats_;
  std::int64_t list_patches_ = 0;
};

}  // namespace adem::scene
