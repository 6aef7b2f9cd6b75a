#pragma once
// Flights (docs/deposition.md, "Skips"): bodies that touch nothing move on their exact paths, not step by step.
//
//   single flights   a particle with nothing within its contact range flies on its parabola
//                    x(t) = x0 + v0 τ + ½ g τ² until it could first come within contact + skin of anything: a
//                    vertical fall against the particles of its column exactly; any other flight against the
//                    packing's top plane (exact while above it) and against the gap to its nearest obstacle
//                    (conservative advancement: it cannot move farther than |v|τ + ½gτ² in τ), the later of the
//                    two; and against every other flight (flight_reach.hpp);
//   rigid flights    a bound cluster in free flight (a dimer knocked off a weakly adhesive packing, two rebounds
//                    that met and stuck) — at Ad ~ 1e-3 for milliseconds, millions of steps, while nothing else
//                    moves. Once its members touch only each other, nothing else is within three skins, and their
//                    motion relative to the best rigid motion has stayed below the sleep speed for the quiet time
//                    (checked 8 times per quiet time), it flies as one rigid body (rigid_body.hpp) until its
//                    bounding sphere could reach anything, by the rules of single flights. The relative motion it
//                    gives up is at most what a sleeper gives up (booked as such in the energy budget); the rigid
//                    motion itself is exact under gravity alone.
// Obstacles move less than skin/2 between list builds, and every list build reschedules every flight.
// Members of a rigid flight are State::flying but not in the single-flight list; their x, v in the store stay
// as at the start of the flight. Rigid flights exist between two releases only (landed before each release, so
// a checkpoint never holds one).
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

#include "dem/core/box.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/flight_reach.hpp"
#include "dem/core/force_pass.hpp"
#include "dem/core/population.hpp"
#include "dem/core/rigid_body.hpp"
#include "dem/core/stats.hpp"

namespace adem::core {

struct FlightSettings {
  PeriodicBox box;
  double gravity = 0.0;      // g [m/s²] along -z (> 0: every rebound comes back)
  double skin = 0.0;         // the neighbour-list skin [m]
  double range = 0.0;        // the contact law's reach beyond touching [m]
  double max_radius = 0.0;   // of the scene's particles [m]
  double dt = 0.0;           // the time step [s]
  double sleep_speed = 0.0;  // the rigid-motion residual below which a free cluster counts as rigid [m/s]
  double quiet_time = 0.0;   // how long it must stay so [s]
  bool single = true;        // run.analytic_flight
  bool rigid = true;         // run.rigid_flight (with single)
  double lid = std::numeric_limits<double>::infinity();  // the lid's height [m] (ForcePass::set_lid); +inf: none
};

class Flights {
 public:
  Flights(const FlightSettings& s, std::size_t particles);
  const FlightSettings& settings() const { return s_; }

  bool none() const { return flying_.empty() && rigid_.empty(); }
  std::size_t singles() const { return flying_.size(); }
  std::int64_t rigid_members() const { return rigid_members_; }
  const std::vector<std::uint32_t>& single_list() const { return flying_; }
  // The earliest moment a flight must be looked at again (+inf: none).
  double next_due() const;
  // Checkpointed state: where and when each single flight started.
  std::vector<Vec3>& start_position() { return x0_; }
  std::vector<Vec3>& start_velocity() { return v0_; }
  std::vector<double>& start_time() { return t0_; }
  const std::vector<Vec3>& start_position() const { return x0_; }
  const std::vector<Vec3>& start_velocity() const { return v0_; }
  const std::vector<double>& start_time() const { return t0_; }

  // A flying particle (alone or a member of a rigid flight) at t, wrapped into the box.
  Vec3 position(const ParticleStore& p, std::uint32_t i, double t) const;
  Vec3 velocity(const ParticleStore& p, std::uint32_t i, double t) const;
  Vec3 spin(const ParticleStore& p, std::uint32_t i, double t) const;
  // The lowest centre height at which a sphere of radius r is clear of every flight by a skin (-inf: no flight).
  double top_of_flights(const ParticleStore& p, double t, double r) const;

  // Particle i (active or just released, at its x, v) starts a single flight at t.
  void start(Population& pop, std::uint32_t i, double t);
  // An active particle that touches nothing and has room to move (more than three skins to its nearest obstacle
  // and to every flight) flies.
  void maybe_take_off(Population& pop, std::uint32_t i, std::uint32_t contacts, double t);
  // Every flight against the obstacles where they are now (after a list build).
  void reschedule(const Population& pop, double t);
  // The flights whose time has come land (or are rescheduled, when only a periodic-image horizon was due).
  void land_due(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, double t);
  // Whether step is one at which try_rigid looks for free clusters (every 8th of the quiet time).
  bool rigid_look_due(std::int64_t step) const { return s_.single && s_.rigid && step % rigid_check_every_ == 0; }
  // Free bound clusters that have moved rigidly for the quiet time take off as rigid bodies (every 8th of the quiet
  // time; the pair list must be fresh).
  void try_rigid(Population& pop, const ForcePass& pass, EnergyLedger& ledger, RunStats& stats, double t,
                 std::int64_t step);
  void land_all_rigid(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, double t);
  // The single-flight list from the particles' states (no rigid flight may be under way).
  void rebuild(const Population& pop);
  // Forgets every flight's schedule and the rigid flights (a checkpoint was loaded).
  void reset();

 private:
  struct RigidFlight {
    std::vector<std::uint32_t> members;  // ascending
    RigidBody body;
    double wake = 0.0;
    bool recheck = false;  // the wake time is only the periodic-image horizon of another flight
    double gap = 0.0;      // to the nearest obstacle (floor or particle) at the last schedule [m]
    double static_wake = 0.0;  // when it could first reach the packing or the floor (the flights aside) [s]
  };

  void schedule(const Population& pop, std::uint32_t i, double t);
  void schedule_against_flights(const ParticleStore& p, std::uint32_t i, double t);
  void due(Population& pop, EnergyLedger& ledger, RunStats& stats, std::uint32_t i, double t);
  void land(Population& pop, EnergyLedger& ledger, RunStats& stats, std::uint32_t i, double t);
  // Distance from a sphere of radius r_i at x to the surface of the nearest particle or the floor (a lower bound
  // when nothing lies within the searched block of cells); `exclude` (ascending) is left out.
  double gap_to_obstacles(const Population& pop, std::uint32_t i, const Vec3& x,
                          const std::vector<std::uint32_t>* exclude = nullptr) const;
  // gap_to_obstacles(...) > margin, the same answer, stopping at the first obstacle within the margin and trying
  // first the one that blocked the particle last (the take-off test of every step of a particle touching nothing).
  bool clear_of_obstacles(const Population& pop, std::uint32_t i, const Vec3& x, double margin,
                          const std::vector<std::uint32_t>* exclude = nullptr);
  // Whether a flight (single, or rigid by its bounding sphere) is within `margin` of the surface
  // of a sphere of radius r at x at time t. The grid does not hold the flights: without this test a particle
  // touching nothing beside a flight took off and was due to land at once, step after step (in the corner bench
  // scene 42 483 flights of one step in 0.04 s, each with a list build: docs/benchmarks.md, "The random-close
  // corner").
  bool near_a_flight(const ParticleStore& p, const Vec3& x, double r, double t, double margin) const;
  // The earliest time a body (centre x, velocity v, bounding radius r) could reach another flight, and the
  // periodic-image horizon of that answer; self_single / self_rigid: itself.
  FlightReach reach_of_flights(const ParticleStore& p, const Vec3& x, const Vec3& v, double r, double t,
                               std::int64_t self_single, std::int64_t self_rigid) const;
  void schedule_rigid(const Population& pop, std::uint32_t key, double t);
  void schedule_rigid_against_flights(const ParticleStore& p, RigidFlight& f, double t);
  void rigid_due(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, std::uint32_t key, double t);
  void land_rigid(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, std::uint32_t key, double t);

  FlightSettings s_;
  Vec3 g_vec_ = Vec3::Zero();
  // Single flights: the flying particles, and per particle the start of its flight x(t0) = x0, v(t0) = v0, the
  // time it must be integrated again, its packing/floor part (valid until the next list build), and whether the
  // wake time is only the periodic-image horizon of another flight.
  std::vector<std::uint32_t> flying_;
  std::vector<Vec3> x0_, v0_;
  std::vector<double> t0_, wake_, static_wake_;
  std::vector<char> recheck_;
  std::map<std::uint32_t, RigidFlight> rigid_;  // keyed by the smallest member
  std::vector<std::int64_t> rigid_of_;          // the key of a particle's rigid flight, -1 if none
  std::vector<double> rigid_quiet_;             // how long the particle's free cluster has moved rigidly [s]
  std::vector<std::uint32_t> local_;            // scratch: index in the active list
  // Per particle, the obstacle that last failed its take-off test (-1: none), tried first at the next test: a
  // particle touching nothing in a crowd fails it at every step, mostly against the same neighbour.
  std::vector<std::int64_t> blocker_;
  std::int64_t rigid_members_ = 0;              // particles in rigid flights
  std::int64_t rigid_check_every_ = 1;          // steps between two looks for free clusters
};

}  // namespace adem::core
