#pragma once
// Velocity Verlet for the active particles (LAMMPS nve/sphere's scheme):
//   v ← v + (F/m)·dt/2,  Ω ← Ω + (T/I)·dt/2,  x ← x + v·dt (wrapped into the box),
//   F, T ← the force pass at x, v, Ω (the normal dashpot at the predicted end-of-step rate: force_pass.hpp),
//   v ← v + (F/m)·dt/2,  Ω ← Ω + (T/I)·dt/2.
// A particle with 1/m = 0 (or 1/I = 0) is not kicked: it keeps the velocity (spin) it was given, which drives it
// (the two-body bed's fixed and locked bodies).
//
// Energy (dem/core/energy.hpp): a kick v1 = v0 + F·h/m changes the kinetic energy by exactly F·(v0 + v1)/2·h,
// force by force (likewise for the spin), so the dashpot parts of the last evaluation are charged with their
// share of it: the dissipation is the work the integrator actually realised with them, not an estimate of η·v².
#include <cstdint>

#include "dem/core/box.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/particles.hpp"

namespace adem::core {

inline void half_kick(ParticleStore& p, std::uint32_t i, double h, EnergyLedger& ledger) {
  const Vec3 v0 = p.v[i], w0 = p.w[i];
  p.v[i] += p.f[i] * (h * p.inv_mass[i]);
  p.w[i] += p.t[i] * (h * p.inv_inertia[i]);
  if (!ledger.on()) return;
  ledger.realise_kick(i, (v0 + p.v[i]) * (0.5 * h), (w0 + p.w[i]) * (0.5 * h));
}

// |v·dt| ≪ L: one conditional shift wraps the position.
inline void drift(ParticleStore& p, std::uint32_t i, double dt, const PeriodicBox& box) {
  p.x[i] += p.v[i] * dt;
  box.wrap_step(p.x[i]);
}

}  // namespace adem::core
