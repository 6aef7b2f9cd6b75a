#pragma once
// The adaptive time step (run.max_step_ratio, docs/deposition.md "The adaptive time step").
//
// The fixed step dt0 = fraction·T_min(U_impact) resolves the fastest impact the scene can have. Most of a
// settling run has no impact in progress: its contacts sit near the JKR equilibrium, whose periods are longer
// (T ∝ a^(-1/2) for the normal and sliding springs, a0 ≪ a_max(U_impact)), and what approaches does so slowly.
// After each force pass the step of the next one is the same fraction of the shortest time scale the scene then
// needs (contact::time_scales at the pass's StepDemand):
//   dt = clamp( min( fraction·T_min(v, a), T_stable(v, a), skin/(4·s_max) ), dt0, ratio·dt0 )
// with v the largest normal rate |dδ/dt| of a contact, or closing-speed bound of a pair (or a particle and the
// floor) about to touch, and a the widest contact radius, pairs and floor contacts apart (T_min the smaller of the
// pairs' and the floor's, as in dt0). The last bound keeps every particle's move under a
// quarter skin a step, so no pair can reach contact unseen by the threat test of the pass (ForcePass: an
// approaching pair whose gap its speeds could close within `horizon`). The step never falls below dt0: at an
// impact's speeds and radii the rule gives dt0 back, and the collision laws are verified at dt0.
#include <algorithm>
#include <cmath>

#include "dem/contact/material.hpp"
#include "dem/contact/pair.hpp"
#include "dem/contact/timescales.hpp"

namespace adem::core {

// What the contacts of one force pass ask of the next step (ForceEvents::demand); zeros: nothing asked.
struct StepDemand {
  double pair_speed = 0.0;   // largest |dδ/dt| of a pair contact, or speed bound of a pair about to touch [m/s]
  double pair_radius = 0.0;  // widest pair contact radius a [m]
  double floor_speed = 0.0;  // the same for the floor contacts
  double floor_radius = 0.0;
  double max_speed = 0.0;    // fastest active particle |v| [m/s]
};

class StepSize {
 public:
  StepSize() = default;
  // dt0: the fixed step; ratio >= 1: the largest dt/dt0 (1: the step stays dt0); skin [m].
  StepSize(const contact::PairConstants& pp, const contact::PairConstants& pw, contact::NormalModel model,
           double fraction, double dt0, double ratio, double skin)
      : pp_(pp), pw_(pw), model_(model), fraction_(fraction), dt0_(dt0), dt_max_(ratio * dt0), skin_(skin) {}

  bool adaptive() const { return dt_max_ > dt0_; }
  double base() const { return dt0_; }
  double largest() const { return dt_max_; }
  // The approach horizon of the threat test: a pair counts as about to touch when its speeds could close its gap
  // within two of the largest steps.
  double horizon() const { return adaptive() ? 2.0 * dt_max_ : 0.0; }

  double next(const StepDemand& d) const {
    if (!adaptive()) return dt0_;
    // One speed for both kinds of contact, as dt0 takes the smaller of the two at the impact speed: an impact at
    // v, pair or floor, gets the step dt0 gets at v.
    const double v = std::max(d.pair_speed, d.floor_speed);
    double dt = std::min({dt_max_, allowed(pp_, v, d.pair_radius), allowed(pw_, v, d.floor_radius)});
    if (d.max_speed > 0.0) dt = std::min(dt, 0.25 * skin_ / d.max_speed);
    return std::max(dt, dt0_);
  }

 private:
  double allowed(const contact::PairConstants& pc, double v, double a) const {
    const contact::TimeScales ts = contact::time_scales(pc, model_, v, a);
    return std::min(fraction_ * ts.shortest(), ts.stability_limit);
  }

  contact::PairConstants pp_{}, pw_{};
  contact::NormalModel model_ = contact::NormalModel::jkr;
  double fraction_ = 0.0, dt0_ = 0.0, dt_max_ = 0.0, skin_ = 0.0;
};

}  // namespace adem::core
