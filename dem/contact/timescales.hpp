#pragma once
// Contact time scales of a pair, from which the time step follows (never a magic constant):
//   collision  Hertz impact duration t_H = c_H·δ_max/v, δ_max = (15 m* v²/(16 E sqrt(R)))^(2/5),
//              c_H = 2∫₀¹(1 - s^(5/2))^(-1/2) ds = (4/5)·B(2/5, 1/2)   (Johnson 1985, §11.4)
//   normal     2π·sqrt(m*/K) at the stiffest normal state of the impact, K = max(K_JKR(x = 1), 2E·a_max)
//   jkr        2π·sqrt(m*/K_JKR), K_JKR = dF/dδ at x = 1 = (9/5)·F_C/(6^(1/3)·δ_C): oscillation about the
//              JKR equilibrium (the contact's ringing after capture)
//   sliding    2π·sqrt(m_t/k_T(a_max)), 1/m_t = Σ_b (1/m_b + l_b²/I_b) (translation + rotation of both bodies)
//   rolling    2π·sqrt(I*/(k_r(a_max)·R))
//   twisting   2π·sqrt(I*/k_Q(a_max)), k_Q = ½k_T a²
// The step is dt = fraction·min(periods). Velocity Verlet on a damped oscillator of angular frequency ω and
// damping ratio ζ is stable for ω·dt < 2(sqrt(1 + ζ²) - ζ); stability_limit() is that bound over the modes.
#include "dem/contact/material.hpp"
#include "dem/contact/pair.hpp"

namespace adem::contact {

struct TimeScales {
  double collision = 0.0;
  double normal = 0.0;
  double jkr = 0.0;  // +inf for Hertz
  double sliding = 0.0;
  double rolling = 0.0;  // +inf without rolling resistance
  double twisting = 0.0;
  double stability_limit = 0.0;  // largest stable dt [s]
  // The slowest period among the modes that ring (damping ratio < 1): how long a settled particle must stay
  // still before it is known not to be at the turning point of an oscillation [s].
  double slowest_ringing = 0.0;
  double shortest() const;
};

// impact_speed: the largest relative normal speed expected [m/s] (>= 0; 0: no impact, the collision time is
// then infinite and the periods are those of the resting contact). min_contact_radius: a contact radius the
// periods must also cover [m] (a contact already pressed wider than the impact would press it: a loaded bed).
TimeScales time_scales(const PairConstants& pc, NormalModel model, double impact_speed,
                       double min_contact_radius = 0.0);

}  // namespace adem::contact
