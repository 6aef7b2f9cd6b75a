#pragma once
// The force pass: the pair list, the contact table, one evaluation of the contact law on every listed pair and on
// the floor contacts, and the energy ledger's share of it. It takes the particles and the box and returns what
// the evaluation changed (ForceEvents): the contacts made and broken, and the sleepers whose contact forces moved.
// What to do about those (restart a quiet time, wake a sleeper) is the sleep policy's business (sleep.hpp).
//
// Per step (velocity Verlet, integrator.hpp), for the active particles:
//   F_i = m_i g (or the particle's external load) + Σ_contacts F_contact,   T_i = Σ_contacts T_contact,
// with every contact evaluated once, from the pair list. A build lists a pair of two active particles from its
// smaller index, a pair with a sleeping partner from the active one (a patched list, below, from either active
// side). Sleeping particles receive no force (they do not move) and contacts between two sleepers are not
// evaluated. The contact table keeps each pair's history as seen
// from its smaller index; a pair listed from its larger index (an active particle over a sleeping one with a
// smaller index) sees the history from the other side (contact::seen_from_other_side).
//
// The normal dashpot sees the end-of-step rate predicted with the last forces (contact/kinematics.hpp): the
// pass keeps F·dt/(2m) of the previous evaluation for that.
//
// Threads (set_threads): the pairs' evaluations may run on several threads; each writes only its own outcome, and
// the outcomes are booked (forces, the contact table, the events) afterwards in the list's order, so the result is
// the same to the bit on any number of threads.
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "dem/contact/model.hpp"
#include "dem/core/box.hpp"
#include "dem/core/cell_grid.hpp"
#include "dem/core/contact_table.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/particles.hpp"
#include "dem/core/step_size.hpp"

namespace adem::core {

// Why a sleeper must wake; the order decides which cause is counted when several came at once.
enum class WakeCause : std::uint8_t { made, broken, force };

struct PairEntry {
  std::uint32_t i, j;
  ContactRecord* rec;  // null: not in contact (no history)
};

struct ForceEvents {
  // Active particles whose contacts were made or broken in this pass (their quiet time restarts).
  std::vector<std::uint32_t> disturbed;
  // Sleepers a contact on which was made or broke, or whose contact force changed by more than the wake force.
  std::vector<std::pair<std::uint32_t, WakeCause>> wake;
  std::int64_t pair_checks = 0;  // list entries visited
  std::int64_t evaluations = 0;  // contact-law evaluations (pairs and floor)
  // What the contacts ask of the next step (step_size.hpp); filled only when PassStep::horizon > 0.
  StepDemand demand;
};

// Every contact evaluated by a pass, with its kinematics and forces (a test bed's view of the pass; off in the
// deposition).
struct ContactProbe {
  struct Entry {
    std::uint32_t i = 0;
    std::int64_t j = -1;  // -1: the floor
    contact::Kinematics k;
    contact::ContactForces forces;
  };
  std::vector<Entry> entries;
};

// One contact of the final packing (ForcePass::contacts).
struct OutputContact {
  std::int64_t i = 0, j = 0;  // j = -1: the floor
  Vec3 normal = Vec3::Zero(); // unit normal from i to j
  double normal_force = 0.0;  // F_n [N], positive = repulsive
  double elastic_normal_force = 0.0;
  Vec3 tangential_force = Vec3::Zero();  // on i
  double overlap = 0.0;
  double contact_radius = 0.0;
};

// External loads per particle (the two-body bed); without them every particle carries its weight m·g.
struct ExternalLoads {
  std::vector<Vec3> force, torque;
};

// The moment and the rules of one evaluation.
struct PassStep {
  double dt = 0.0;                // [s]; 0 evaluates without advancing the springs
  Vec3 gravity = Vec3::Zero();    // g [m/s²]: the load m·g of every particle without external loads
  double wake_force = std::numeric_limits<double>::infinity();  // [N] (ForceEvents::wake)
  double time = 0.0;              // [s] and
  std::int64_t step = 0;          // the step count, named in a blow-up's message
  // [s] > 0: also measure ForceEvents::demand, counting as about to touch an approaching pair (or a particle
  // falling to the floor) whose gap the particles' speeds close within this time (StepSize::horizon).
  double horizon = 0.0;
};

class ForcePass {
 public:
  // pp: the particle–particle pair constants; pw: the particle–floor ones (no floor without them). skin [m]: the
  // neighbour-list margin; max_overlap [m]: the blow-up guard (an overlap beyond it stops the run).
  ForcePass(contact::AnyContactLaw law, const contact::PairConstants& pp,
            const std::optional<contact::PairConstants>& pw, double skin, double max_overlap, std::size_t particles);

  const contact::AnyContactLaw& law() const { return law_; }
  const contact::PairConstants& pair_constants() const { return pp_; }
  const contact::PairConstants& floor_constants() const { return pw_; }
  bool has_floor() const { return floor_; }
  // A lid: the plane z = lid facing down, frictionless, without adhesion or damping (a Hertz contact with the floor's
  // modulus, U = (8/15)·E·sqrt(r)·δ^(5/2)): it mirrors what rises into it. +inf: none.
  void set_lid(double z) { lid_ = z; }
  double lid() const { return lid_; }
  // How far beyond touching a contact can exist (the JKR neck, δ_C; 0 for Hertz), over pairs and the floor [m].
  double range() const { return range_; }
  double skin() const { return skin_; }

  // The pair list: every pair within r_i + r_j + range + skin of an active particle (active is sorted first), from
  // the grid, into which the active particles are re-binned; records each active particle's position.
  void build(const ParticleStore& p, std::vector<std::uint32_t>& active, CellGrid& grid, const PeriodicBox& box);
  // Every pair of an active particle with an active or sleeping one, whatever their distance, by the same rule
  // (beds of a few particles; no grid).
  void build_all(const ParticleStore& p, std::vector<std::uint32_t>& active);
  // The list patched instead of rebuilt when the active set changed by sleep, take-off and wake (run.patch_lists;
  // docs/deposition.md, "Neighbours"). It stays what build() makes of it, up to its order: every pair of an active
  // particle with a landed one that was within reach + skin when the active one joined or the list was built,
  // listed once, from an active side.
  //   left_active: the particles that fell asleep or took off (their state already sleeping or flying) leave the
  //     active side: a sleeper's pair with an active partner is listed from the partner, a pair of two sleepers
  //     is dropped (not evaluated), and so is every pair of a flight (flights are not listed).
  //   woke: the woken (their state already active) join with every pair within reach + skin of where they are that
  //     is not listed yet (an active partner counted where it was binned at the build, from which it moves less
  //     than skin/2 before the next; sleepers must be binned where they lie, as after Deposition's sleep).
  // Each is one pass over the list (and woke a scan of the cells around each woken particle), cheaper than a build
  // (a scan of the cells around every active particle) where particles fall asleep and wake every few steps; the
  // forces are summed in the patched list's order, not a build's, so the bits differ.
  void left_active(const ParticleStore& p);
  void woke(const ParticleStore& p, const std::vector<std::uint32_t>& woken, const CellGrid& grid,
            const PeriodicBox& box);
  // An active particle moved by more than half the skin since the list was built.
  bool stale(const ParticleStore& p, const std::vector<std::uint32_t>& active, const PeriodicBox& box) const {
    const double lim2 = 0.25 * skin_ * skin_;
    const PeriodicBox bx = box;
    if (bx.periodic) {
      for (std::uint32_t i : active)
        if (bx.periodic_image(p.x[i] - x_at_build_[i]).squaredNorm() > lim2) return true;
      return false;
    }
    for (std::uint32_t i : active)
      if ((p.x[i] - x_at_build_[i]).squaredNorm() > lim2) return true;
    return false;
  }
  const std::vector<PairEntry>& pairs() const { return pairs_; }

  // One evaluation: sets F and T of every active particle (load + contacts), updates the contact table and the
  // ledger (when on), and returns what it changed (valid until the next evaluation; the caller may consume the
  // wake list). Throws NumericalError when an overlap passes max_overlap.
  ForceEvents& evaluate(ParticleStore& p, const std::vector<std::uint32_t>& active, const PeriodicBox& box,
                       const PassStep& s, EnergyLedger& ledger, const ExternalLoads* loads = nullptr,
                       ContactProbe* probe = nullptr) {
    // The deposition's case (a periodic box, the particles' weights, nothing observed) compiled apart, without the
    // tests for the others in its loops; the same source serves both.
    events_.disturbed.clear();
    events_.wake.clear();
    if (box.periodic && !loads && !probe) pass<false>(p, active, box, s, ledger, nullptr, nullptr);
    else pass<true>(p, active, box, s, ledger, loads, probe);
    return events_;
  }
  // Contacts of particle i (pairs and floor) in the last evaluation.
  std::uint32_t contacts_of(std::uint32_t i) const { return count_[i]; }

  ContactTable& table() { return table_; }
  const ContactTable& table() const { return table_; }
  // The pair keys of the table in ascending order: the hash table's iteration order is not canonical, and sums,
  // outputs and checkpoints must not depend on it.
  std::vector<std::uint64_t> sorted_pair_keys() const;

  // Every contact of the packing (pairs in contact or in a JKR neck, floor contacts), evaluated now with dt = 0,
  // in a canonical order (i ascending, then j; floor first).
  std::vector<OutputContact> contacts(const ParticleStore& p, const PeriodicBox& box) const;
  // The energy the contacts hold now (contact::ContactLaw::stored_energy), summed in the canonical order.
  contact::ContactEnergy stored_energy(const ParticleStore& p, const PeriodicBox& box) const;
  // Drops the contacts stretched beyond their range (a particle moved by hand: perturbations).
  void tear_overstretched(const ParticleStore& p, const PeriodicBox& box);
  // Forgets the list and the last forces (the particles were replaced: a checkpoint was loaded).
  void reset(std::size_t particles);
  // Threads for the pair loop's evaluations (1: none). The result does not depend on it, to the bit: the pairs'
  // contributions are booked in the list's order whatever the threads.
  void set_threads(int threads) { threads_ = threads < 1 ? 1 : threads; }
  int threads() const { return threads_; }
  // Passes whose pair loop ran on threads (since construction; not checkpointed).
  std::int64_t threaded_passes() const { return threaded_passes_; }

 private:
  // One listed pair's evaluation, made before it is booked (ForcePass::pass).
  struct PairOutcome {
    enum Kind : std::uint8_t { apart, evaluated, blown } kind = apart;
    bool j_active = false;
    double threat = 0.0;  // apart: the closing-speed bound of a pair about to touch (PassStep::horizon) [m/s]
    contact::Kinematics k;
    contact::ContactHistory h;  // after the evaluation, as seen from i
    contact::ContactForces cf;
  };

  template <bool General>
  void pass(ParticleStore& p, const std::vector<std::uint32_t>& active, const PeriodicBox& box,
                   const PassStep& s, EnergyLedger& ledger, const ExternalLoads* loads, ContactProbe* probe);

  contact::AnyContactLaw law_;
  contact::PairConstants pp_, pw_;
  bool floor_ = false;
  double range_ = 0.0, skin_ = 0.0, max_overlap_ = std::numeric_limits<double>::infinity();
  double lid_ = std::numeric_limits<double>::infinity();
  ContactTable table_;
  std::vector<PairEntry> pairs_;
  std::vector<std::uint32_t> count_;  // contacts of each active particle in the last evaluation
  std::vector<Vec3> kick_ahead_;      // F·dt/(2m) of the last forces: the dashpots' end-of-step velocity
  std::vector<Vec3> x_at_build_;      // each active particle's position when the list was built (or it joined)
  std::vector<char> joining_;         // scratch of woke(): the particles joining the active side
  std::vector<std::uint64_t> present_;  // scratch of woke(): their pairs listed already
  std::vector<double> speed_;         // |v| of each active particle this pass (when PassStep::horizon > 0)
  ForceEvents events_;                // the last evaluation's (its buffers reused: no allocation per step)
  int threads_ = 1;
  std::int64_t threaded_passes_ = 0;
  std::vector<PairOutcome> outcomes_;  // the threaded pass's outcomes, one per listed pair
};

}  // namespace adem::core
