#pragma once
// Sleep and wake (docs/deposition.md, "Sleep and wake"): a settled particle is frozen — not integrated, its
// contacts with other sleepers not evaluated — and woken by what the force pass reports on it.
//
//   quiet     speed |v| and rim speed r|Ω| below the sleep speed v_s; a particle sleeps once it has been quiet
//             for the quiet time t_s and touches something (a particle touching nothing flies: flights.hpp). That
//             also bounds the net force: |F| < m·v_s/t_s, or the speed would leave the band.
//   wake      a contact on the sleeper is made or broken, or its force moves by more than the wake force F_w
//             from what it was when the sleeper fell asleep (ForceEvents).
// The thresholds come from the contact law in use (SleepRule::derive).
#include <cstdint>
#include <vector>

#include "dem/contact/pair.hpp"
#include "dem/core/box.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/force_pass.hpp"
#include "dem/core/population.hpp"
#include "dem/core/stats.hpp"

namespace adem::core {

struct SleepRule {
  double speed = 0.0;       // v_s [m/s]
  double quiet_time = 0.0;  // t_s [s]
  double wake_force = 0.0;  // F_w [N]

  // The speed below which a particle counts as settled: its kinetic energy is `energy_fraction` of the smallest
  // energy that would make a contact yield, for the particle–particle and the floor contacts; such a particle
  // cannot change the contact network by itself. With adhesion, at zero load: break the JKR neck
  // (W = 0.9355 F_C δ_C), roll plastically (½ k_r ξ_crit²/R = 2 F_C θ_crit² R at a = a0) or slide
  // (F_crit²/(2k_T), F_crit = 2μF_C). Without adhesion these vanish, and the contact's energies under the
  // particle's weight W = m g are used (the law in use has no F_C; its forces do): the Hertz energy that lifts it
  // off, U = (2/5)·W·δ_W, sliding F_crit²/(2k_T) with F_crit = μW, and plastic rolling ½k_r ξ_crit²/R with the
  // rolling-friction stiffness at W (rolling.hpp; none without rolling friction). mass [kg], gravity g [m/s²].
  static double settled_speed(const contact::PairConstants& pp, const contact::PairConstants& pw,
                              double energy_fraction, double mass, double gravity);
};

// Why sleepers woke, and how far each moved between a wake-up and its next sleep (docs/deposition.md, "Wake-ups").
// A wake whose particle moves by elastic-adjustment amounts (≲ 1e-4 r_p) only costs time; one that moves by
// 1e-2 r_p and more is motion the packing makes.
struct WakeStats {
  std::int64_t by_contact_made = 0;    // an active particle made a contact with the sleeper
  std::int64_t by_contact_broken = 0;  // a contact of an active particle with the sleeper broke
  std::int64_t by_force = 0;           // a contact force on the sleeper changed by more than the wake force
  // Displacement |x_sleep - x_wake| / r_p by decade: < 1e-6, [1e-6, 1e-5), ..., [0.1, 1), ≥ 1.
  static constexpr int bins = 8;
  std::int64_t displacement[bins] = {};
  static int bin_of(double d_over_rp);
};

class SleepWake {
 public:
  SleepWake(const SleepRule& rule, std::size_t particles);
  const SleepRule& rule() const { return rule_; }

  // One step of dt: the quiet time of active particle i grows while it is quiet and restarts otherwise.
  void update_quiet(ParticleStore& p, std::uint32_t i, double dt) const;
  bool ripe(const ParticleStore& p, std::uint32_t i) const { return p.quiet_time[i] >= rule_.quiet_time; }
  // The particles of `asleep` (active, ripe) fall asleep: at rest, their kinetic energy booked as dissipated.
  void fall_asleep(Population& pop, const std::vector<std::uint32_t>& asleep, const PeriodicBox& box,
                   EnergyLedger& ledger, RunStats& stats);
  // Wakes the sleepers the force pass named, each by the first of its causes (WakeCause's order); `wake` is
  // consumed. Returns the particles it woke, ascending (valid until the next call).
  const std::vector<std::uint32_t>& wake(Population& pop, std::vector<std::pair<std::uint32_t, WakeCause>>& wake,
                                         EnergyLedger& ledger, const Vec3& gravity, RunStats& stats);

  const WakeStats& stats() const { return stats_; }
  // Checkpointed state: the statistics and, per particle, where it was last woken and whether it has slept since.
  WakeStats& stats() { return stats_; }
  std::vector<Vec3>& wake_position() { return wake_x_; }
  std::vector<char>& woken() { return woken_; }
  const std::vector<Vec3>& wake_position() const { return wake_x_; }
  const std::vector<char>& woken() const { return woken_; }

 private:
  SleepRule rule_;
  WakeStats stats_;
  std::vector<Vec3> wake_x_;  // where each particle was last woken
  std::vector<char> woken_;   // woken since it last slept (its next sleep is counted in stats_)
  std::vector<std::uint32_t> woken_now_;  // what the last wake() woke
};

}  // namespace adem::core
