#pragma once
// The paper's deposition scene (DESIGN §2): N spheres released one after another at random (x, y) from height
// H with velocity -U0 onto the JKR floor z = 0 of an L × L box periodic in x and y, under gravity, until
// everything is at rest.
//
// Work the scene does not need is skipped (each skip has a switch for a full reference run):
//   - free flight is analytic: a released particle falls on its exact parabola straight to the height at which
//     it comes within reach (contact + skin) of the packing or the floor; any particle that touches nothing
//     (a rebound above the packing, a particle dropping through a gap) flies analytically for as long as it
//     provably cannot reach anything: until it comes down to the packing's top, or could have closed the gap to
//     its nearest obstacle (conservative advancement);
//   - a bound cluster that touches nothing else (a dimer knocked off the packing, two rebounds that met) and has
//     moved rigidly for the sleep time flies as one rigid body (dem/core/rigid_body.hpp): centre of mass on its
//     parabola, torque-free rotation, until its bounding sphere could reach anything;
//   - settled particles sleep: not integrated, their mutual contacts not evaluated; a sleeper wakes when a
//     contact on it is made or broken or its force changes by more than wake_force_fraction × F_C;
//   - with nothing active and nothing due, time jumps to the next event (release or end of a flight).
// Integration: velocity Verlet (dem/twobody/two_body.hpp describes the scheme), one contact composite chosen
// once per run (contact::AnyContactLaw), neighbour lists for active particles from a cell grid with a skin.
// Determinism: the derived state (grid, lists, flight schedules) is rebuilt from scratch at every release, so a
// run resumed from a checkpoint (taken at a release) is bit-identical to an uninterrupted one.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "dem/contact/model.hpp"
#include "dem/contact/timescales.hpp"
#include "dem/core/cell_grid.hpp"
#include "dem/core/contact_table.hpp"
#include "dem/core/particles.hpp"
#include "dem/core/rigid_body.hpp"
#include "dem/scene/config.hpp"
#include "dem/scene/energy.hpp"
#include "dem/scene/flight_reach.hpp"

namespace adem::scene {

struct RunStats {
  std::int64_t steps = 0;                      // time steps taken
  std::int64_t particle_steps = 0;             // particle integrations (active particles × steps)
  double flight_steps_skipped = 0;             // steps a full run would have spent on analytic flights
  double sleeping_steps_skipped = 0;           // sleeping particles × steps (not integrated)
  std::int64_t contact_evaluations = 0;        // pair and floor contact-law evaluations
  std::int64_t pair_checks = 0;                // neighbour-list entries visited
  double sleeping_contacts_skipped = 0;        // contacts between two sleepers × steps (not evaluated)
  std::int64_t list_builds = 0;
  std::int64_t wake_ups = 0;
  std::int64_t sleeps = 0;
  std::int64_t rigid_flights = 0;              // bound clusters that flew as rigid bodies
  std::int64_t time_jumps = 0;                 // steps skipped because nothing was active
  double time_jumped = 0.0;                    // [s]
};

// Why sleepers woke, and how far each moved between a wake-up and its next sleep (docs/deposition.md, "Wake-ups").
// A wake whose particle moves by elastic-adjustment amounts (≲ 1e-4 r_p) only costs time; one that moves by
// 1e-2 r_p and more is motion the packing makes.
struct WakeStats {
  std::int64_t by_contact_made = 0;    // an active particle made a contact with the sleeper
  std::int64_t by_contact_broken = 0;  // a contact of an active particle with the sleeper broke
  std::int64_t by_force = 0;           // a contact force on the sleeper changed by more than wake_force_fraction × F_C
  // Displacement |x_sleep - x_wake| / r_p by decade: < 1e-6, [1e-6, 1e-5), ..., [0.1, 1), ≥ 1.
  static constexpr int bins = 8;
  std::int64_t displacement[bins] = {};
  static int bin_of(double d_over_rp);
};

struct OutputContact {
  std::int64_t i = 0, j = 0;  // j = -1: the floor
  Vec3 normal = Vec3::Zero(); // unit normal from i to j
  double normal_force = 0.0;  // F_n [N], positive = repulsive
  double elastic_normal_force = 0.0;
  Vec3 tangential_force = Vec3::Zero();  // on i
  double overlap = 0.0;
  double contact_radius = 0.0;
};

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
  // then, and checkpoint(path) at release boundaries once run.checkpoint_interval wall seconds have passed.
  // Returns true if the packing came to rest (converged).
  bool run(const std::function<void(const Progress&)>& progress = {},
           const std::function<void(const Deposition&)>& checkpoint = {});
  // Makes run() stop once the simulated time passes t [s] as well (a partial run, not part of the scene: a run
  // resumed from a checkpoint can be taken to a given moment and no further).
  void stop_at(double t) { stop_time_ = t; }

  // State.
  const SceneConfig& config() const { return cfg_; }
  const core::ParticleStore& particles() const { return p_; }
  const RunStats& stats() const { return stats_; }
  const WakeStats& wake_stats() const { return wake_stats_; }
  double time() const { return time_; }
  double time_step() const { return dt_; }
  std::int64_t released() const { return next_release_; }
  bool converged() const { return converged_; }
  const contact::TimeScales& time_scales() const { return ts_; }
  // Every contact of the packing (pairs in contact or in a JKR neck, floor contacts), evaluated now with dt = 0,
  // in a canonical order (i ascending, then j; floor first).
  std::vector<OutputContact> contacts() const;
  // Total kinetic energy of the released particles [J].
  double kinetic_energy() const;
  // The energy budget now (energy.hpp): the state functions evaluated now and the cumulative terms. With
  // run.energy_budget = false only the state functions are meaningful.
  EnergyBudget energy() const;

  // Stress testing: moves every landed particle by an independent random displacement uniform in the cube
  // [-amplitude, amplitude]³ (the centre kept at z ≥ 0), wakes it and rebuilds the derived state; a
  // further run() settles the perturbed packing again. The energy the move puts in (the change of the state
  // functions) is added to the injected energy.
  void perturb(double amplitude, std::uint64_t seed);

  // Checkpoints: the primary state at a release boundary, in a binary file; load() replaces this run's state.
  void save(const std::filesystem::path& file) const;
  void load(const std::filesystem::path& file);

 private:
  std::vector<std::uint64_t> sorted_pair_keys() const;
  // protocol
  void release_next();
  void rebuild_all();  // canonical: grid, lists, flight schedules from the primary state
  bool quiescent() const;
  void schedule_flight(std::uint32_t i);
  void schedule_against_flights(std::uint32_t i);
  void start_flight(std::uint32_t i);
  void flight_due(std::uint32_t i);
  void land(std::uint32_t i);
  void maybe_take_off(std::uint32_t i);
  double packing_top(std::int64_t except) const;
  double gap_to_obstacles(std::uint32_t i, const Vec3& x, const std::vector<std::uint32_t>* exclude = nullptr) const;
  // The earliest time a body (centre x, velocity v, bounding radius r) could reach another flight, and the
  // periodic-image horizon of that answer (schedule_flight explains both); self_single / self_rigid: itself.
  FlightReach reach_of_flights(const Vec3& x, const Vec3& v, double r, std::int64_t self_single,
                               std::int64_t self_rigid) const;
  // rigid flights of free bound clusters
  void try_rigid_flights();
  void schedule_rigid_flight(std::uint32_t key);
  struct RigidFlight;
  void schedule_rigid_against_flights(RigidFlight& f);
  void rigid_due(std::uint32_t key);
  void land_rigid_flight(std::uint32_t key);
  void land_all_rigid_flights();
  // dynamics
  void step();
  void compute_forces();
  void build_lists();
  void update_sleep(std::uint32_t i);
  enum class WakeCause : std::uint8_t { made, broken, force };  // the order decides when several came at once
  void wake(std::uint32_t i, WakeCause why);
  void check_health(std::uint32_t i) const;
  void half_kick(std::uint32_t i, double h);
  void clear_damping(std::uint32_t i);
  // Positions are kept in [0, L), so a difference is within (-L, L) and one conditional shift gives the image.
  Vec3 min_image(Vec3 d) const {
    const double h = 0.5 * L_;
    if (d.x() > h) d.x() -= L_; else if (d.x() < -h) d.x() += L_;
    if (d.y() > h) d.y() -= L_; else if (d.y() < -h) d.y() += L_;
    return d;
  }
  Vec3 wrap(Vec3 x) const {
    x.x() -= L_ * std::floor(x.x() / L_);
    x.y() -= L_ * std::floor(x.y() / L_);
    return x;
  }
  // A flying particle (alone or a member of a rigid flight) at t.
  Vec3 flight_position(std::uint32_t i, double t) const;
  Vec3 flight_velocity(std::uint32_t i, double t) const;
  Vec3 flight_spin(std::uint32_t i, double t) const;

  SceneConfig cfg_;
  contact::AnyContactLaw law_;
  contact::NormalModel model_;
  contact::PairConstants pp_, pw_;  // particle–particle, particle–floor
  contact::TimeScales ts_;
  double dt_ = 0.0, L_ = 0.0, cutoff_ = 0.0, skin_ = 0.0, range_ = 0.0;
  double g_ = 0.0;                           // deposition.gravity [m/s²], along -z
  Vec3 g_vec_ = Vec3::Zero();
  double sleep_v_ = 0.0, sleep_time_ = 0.0, wake_force_ = 0.0;

  core::ParticleStore p_;
  core::ContactTable contacts_;
  core::CellGrid grid_;
  std::mt19937_64 rng_;
  double time_ = 0.0;
  double stop_time_ = std::numeric_limits<double>::infinity();
  double next_release_time_ = 0.0;
  std::int64_t next_release_ = 0;
  double quiet_all_ = 0.0;  // full runs: how long the whole scene has been quiet
  bool converged_ = false;
  RunStats stats_;
  WakeStats wake_stats_;
  std::vector<Vec3> wake_x_;    // where each particle was last woken
  std::vector<char> woken_;     // woken since it last slept (its next sleep is counted in wake_stats_)
  // Energy bookkeeping (run.energy_budget): the cumulative terms, and per particle the dissipative parts of the
  // force and torque of the last force evaluation, whose work each half kick realises.
  struct DampingLoad {
    Vec3 normal_force = Vec3::Zero();
    Vec3 sliding_force = Vec3::Zero(), sliding_torque = Vec3::Zero();
    Vec3 rolling_torque = Vec3::Zero();
    Vec3 twisting_torque = Vec3::Zero();
  };
  bool energy_on_ = true;
  EnergyCounters energy_;
  std::vector<DampingLoad> damping_;

  // derived (rebuilt by rebuild_all / build_lists)
  struct PairEntry {
    std::uint32_t i, j;
    core::ContactRecord* rec;
  };
  std::vector<std::uint32_t> active_;
  std::vector<std::uint32_t> flying_;
  std::vector<PairEntry> pairs_;
  bool lists_dirty_ = true;
  std::vector<std::pair<std::uint32_t, WakeCause>> to_wake_;
  std::vector<std::uint32_t> contact_count_;  // contacts of each active particle in the last force evaluation
  std::vector<Vec3> kick_ahead_;  // F·dt/(2m) of the last forces: the dashpots' end-of-step velocity (kinematics.hpp)
  double top_sleeping_ = 0.0;                 // highest top (z + r) of a sleeping particle

  // Rigid flights (between two releases only: landed before every release, so checkpoints never hold one).
  // Members are State::flying but not in flying_; their p_.x, p_.v stay as at the start of the flight.
  struct RigidFlight {
    std::vector<std::uint32_t> members;  // ascending
    core::RigidBody body;
    double wake = 0.0;
    bool recheck = false;  // the wake time is only the periodic-image horizon of another flight
    double gap = 0.0;      // to the nearest obstacle (floor or particle) at the last schedule [m]
    double static_wake = 0.0;  // when it could first reach the packing or the floor (the flights aside) [s]
  };
  std::map<std::uint32_t, RigidFlight> rigid_;  // keyed by the smallest member
  std::vector<std::int64_t> rigid_of_;          // the key of a particle's rigid flight, -1 if none
  std::vector<double> rigid_quiet_;             // how long the particle's free cluster has moved rigidly [s]
  std::vector<std::uint32_t> local_;            // scratch: index in active_
  std::int64_t rigid_members_ = 0;              // particles in rigid flights
  std::int64_t rigid_check_every_ = 1;          // steps between two looks for free clusters
};

}  // namespace adem::scene
