#pragma once
// Energy budget of a deposition (docs/deposition.md, "Energy budget"). All energies in J.
//
//   E_now      = K_trans + K_rot + V_grav + U_stored
//                K = Σ ½m|v|² + ½I|Ω|² (released particles; flights on their parabola), V_grav = Σ m·g·z (centre
//                height above the floor z = 0), U_stored = Σ over made contacts of the JKR/Hertz U(δ) and the
//                sliding, rolling and twisting spring energies (contact::ContactEnergy)
//   E_injected = Σ over releases (½m·U0² + m·g·z_release)
//   D          = the cumulative dissipation, each term > 0 when it removes mechanical energy:
//                dashpots (minus the work the integrator realises with the dashpot forces), Coulomb slip /
//                plastic rolling / twisting slip and the springs' stiffening (the work the integrator realises
//                with the spring forces minus the change of the spring energy, contact::ContactLaw::
//                spring_losses), the springs' energy lost when their contact breaks, the JKR make/break jumps,
//                and the kinetic energy removed when a particle is put to sleep. Stiffening and the model's
//                slip resets may be negative: the incremental springs are not conservative.
//   residual   = (E_now - E_injected) + D, relative to E_injected.
// What is left in the residual is the integration error of the conservative forces (velocity Verlet, O(dt²))
// and the O(dt²) of the make/break and stiffness estimates.
//
// The ledger (EnergyLedger) keeps the cumulative terms: the force pass books the limits' and the make/break
// jumps at once and leaves the dashpot parts of each particle's force and torque, whose work the integrator's
// half kicks realise (integrator.hpp).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "dem/common/vec3.hpp"
#include "dem/contact/model.hpp"

namespace adem::core {

// Cumulative terms (they are integrated through the run and kept in checkpoints).
struct EnergyCounters {
  double injected = 0.0;          // kinetic + potential energy of the released particles at release
  double normal_damping = 0.0;    // normal dashpot
  double sliding_damping = 0.0;   // sliding dashpot (force and its torque about the centres)
  double sliding_slip = 0.0;      // Coulomb slip: spring energy removed at |F_s| = F_crit
  double sliding_break = 0.0;     // sliding-spring energy of the contacts that broke
  double sliding_stiffening = 0.0;  // -½Δk_T·ξ0·ξ1 per step: stiffness changes under a stretched spring (< 0 = gain)
  double rolling_damping = 0.0;   // rolling dashpot
  double rolling_plastic = 0.0;   // plastic rolling: spring energy removed at |ξ_r| = ξ_crit
  double rolling_break = 0.0;
  double rolling_stiffening = 0.0;
  double twisting_damping = 0.0;
  double twisting_slip = 0.0;
  double twisting_break = 0.0;
  double twisting_stiffening = 0.0;
  double jkr_hysteresis = 0.0;    // make/break jumps of U(δ): W = U(-δ_C) per JKR break, O(dt) at makes
  double sleep = 0.0;             // kinetic energy removed when particles were put to sleep

  double sliding() const { return sliding_damping + sliding_slip + sliding_break + sliding_stiffening; }
  double rolling() const { return rolling_damping + rolling_plastic + rolling_break + rolling_stiffening; }
  double twisting() const { return twisting_damping + twisting_slip + twisting_break + twisting_stiffening; }
  double dissipated() const { return normal_damping + sliding() + rolling() + twisting() + jkr_hysteresis + sleep; }
};

// The state functions, evaluated now.
struct EnergyState {
  double kinetic_translational = 0.0;
  double kinetic_rotational = 0.0;
  double potential = 0.0;  // gravitational, m·g·z
  double stored_normal = 0.0, stored_sliding = 0.0, stored_rolling = 0.0, stored_twisting = 0.0;

  double stored() const { return stored_normal + stored_sliding + stored_rolling + stored_twisting; }
  double total() const { return kinetic_translational + kinetic_rotational + potential + stored(); }
};

struct EnergyBudget {
  EnergyState now;
  EnergyCounters counters;

  double residual() const { return now.total() - counters.injected + counters.dissipated(); }
  // residual / E_injected (0 before the first release).
  double relative_residual() const { return counters.injected > 0.0 ? residual() / counters.injected : 0.0; }
  // residual / the energy turnover max(E_injected, D): with strong adhesion the contacts release far more energy
  // (U < 0 in the well) than the releases inject, and the dissipation passes it all (ω = 250 mJ/m² at 0.2 m/s:
  // D = 72 E_injected at N = 200), so this is the scale the integration error is relative to.
  double turnover() const { return std::max(counters.injected, counters.dissipated()); }
  double relative_to_turnover() const { return turnover() > 0.0 ? residual() / turnover() : 0.0; }
};

// The dissipative parts of a particle's force and torque in the last force evaluation.
struct DampingLoad {
  Vec3 normal_force = Vec3::Zero();
  Vec3 sliding_force = Vec3::Zero(), sliding_torque = Vec3::Zero();
  Vec3 rolling_torque = Vec3::Zero();
  Vec3 twisting_torque = Vec3::Zero();
};

class EnergyLedger {
 public:
  // Off: nothing is booked (the kicks and the force pass skip their bookkeeping).
  void enable(std::size_t particles) {
    on_ = true;
    damping_.assign(particles, DampingLoad{});
  }
  bool on() const { return on_; }
  EnergyCounters& counters() { return c_; }
  const EnergyCounters& counters() const { return c_; }
  std::vector<DampingLoad>& damping() { return damping_; }
  const std::vector<DampingLoad>& damping() const { return damping_; }
  void clear(std::uint32_t i) {
    if (on_) damping_[i] = DampingLoad{};
  }
  DampingLoad& load(std::uint32_t i) { return damping_[i]; }

  // A kick moved particle i by dx and turned it by dq (the trapezoid of its velocities over the half step): the
  // dashpot parts of its last forces did their work on it.
  void realise_kick(std::uint32_t i, const Vec3& dx, const Vec3& dq) {
    const DampingLoad& d = damping_[i];
    c_.normal_damping -= d.normal_force.dot(dx);
    c_.sliding_damping -= d.sliding_force.dot(dx) + d.sliding_torque.dot(dq);
    c_.rolling_damping -= d.rolling_torque.dot(dq);
    c_.twisting_damping -= d.twisting_torque.dot(dq);
  }

  // A contact broke: the energy it took with it (contact::ContactLaw::break_loss).
  void book_break(const contact::ContactEnergy& b) {
    c_.jkr_hysteresis += b.normal;
    c_.sliding_break += b.sliding;
    c_.rolling_break += b.rolling;
    c_.twisting_break += b.twisting;
  }
  // One evaluation of a contact that exists after it: the make jump (at a make the springs start from zero,
  // before = empty history: the losses are then those of their first step, nonzero when the contact slips at once,
  // an oblique impact whose dashpot exceeds F_crit) and the springs' losses (contact::ContactLaw::spring_losses).
  template <class Law>
  void book_limits(const Law& law, const contact::PairConstants& pc, const contact::Kinematics& k,
                   const contact::ContactHistory& before, const contact::ContactHistory& after,
                   const contact::ContactForces& cf, double dt) {
    if (cf.made) c_.jkr_hysteresis += law.make_loss(pc, k, cf.elastic_normal_force, dt);
    const contact::SpringLosses sl = law.spring_losses(pc, k, before, after, cf, dt);
    c_.sliding_stiffening += sl.stiffening.sliding;
    c_.rolling_stiffening += sl.stiffening.rolling;
    c_.twisting_stiffening += sl.stiffening.twisting;
    c_.sliding_slip += sl.limit.sliding;
    c_.rolling_plastic += sl.limit.rolling;
    c_.twisting_slip += sl.limit.twisting;
  }

 private:
  bool on_ = false;
  EnergyCounters c_;
  std::vector<DampingLoad> damping_;
};

}  // namespace adem::core
