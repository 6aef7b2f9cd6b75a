#include "dem/core/sleep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dem/contact/hertz.hpp"
#include "dem/contact/jkr.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/sliding.hpp"

namespace adem::core {

double SleepRule::settled_speed(const contact::PairConstants& pp, const contact::PairConstants& pw,
                                double energy_fraction, double mass, double gravity) {
  double e_min = std::numeric_limits<double>::infinity();
  auto consider = [&](double e) {
    if (e > 0.0) e_min = std::min(e_min, e);
  };
  const double weight = mass * gravity;
  for (const auto* pc : {&pp, &pw}) {
    if (pc->F_C > 0.0) {
      consider(contact::jkr::hysteresis_energy_ratio() * pc->F_C * pc->delta_C);
      const double k_r = contact::rolling::stiffness(pc->F_C, 1.0);
      consider(0.5 * k_r * pc->xi_crit * pc->xi_crit / pc->R);
      const double F_crit = contact::sliding::critical_force(pc->friction, 0.0, pc->F_C);
      consider(F_crit * F_crit / (2.0 * contact::sliding::stiffness(pc->G, pc->a0)));
      continue;
    }
    // Hertz under the weight: W = (4/3) E √R δ_W^(3/2).
    const double delta_W = std::pow(3.0 * weight / (4.0 * pc->E * std::sqrt(pc->R)), 2.0 / 3.0);
    const double a_W = contact::hertz::contact_radius(pc->R, delta_W);
    consider(0.4 * weight * delta_W);
    const double F_crit = contact::sliding::critical_force(pc->friction, weight, 0.0);
    consider(F_crit * F_crit / (2.0 * contact::sliding::stiffness(pc->G, a_W)));
    const double k_mu = contact::rolling::friction_stiffness(pc->rolling_friction, pc->R, weight, pc->xi_crit);
    consider(0.5 * k_mu * pc->xi_crit * pc->xi_crit / pc->R);
  }
  return std::sqrt(2.0 * energy_fraction * e_min / mass);
}

int WakeStats::bin_of(double d) {
  int k = 0;
  for (double edge = 1e-6; k < bins - 1 && d >= edge; edge *= 10.0) ++k;
  return k;
}

SleepWake::SleepWake(const SleepRule& rule, std::size_t particles)
    : rule_(rule), wake_x_(particles, Vec3::Zero()), woken_(particles, 0) {}

void SleepWake::update_quiet(ParticleStore& p, std::uint32_t i, double dt) const {
  const double vs2 = rule_.speed * rule_.speed;
  const double r = p.radius[i];
  if (p.v[i].squaredNorm() < vs2 && p.w[i].squaredNorm() * r * r < vs2)
    p.quiet_time[i] += dt;
  else
    p.quiet_time[i] = 0.0;
}

void SleepWake::fall_asleep(Population& pop, const std::vector<std::uint32_t>& asleep, const PeriodicBox& box,
                            EnergyLedger& ledger, RunStats& stats) {
  ParticleStore& p = pop.p;
  for (std::uint32_t i : asleep) {
    if (ledger.on())  // the kinetic energy a sleeper gives up
      ledger.counters().sleep +=
          0.5 * (p.mass[i] * p.v[i].squaredNorm() + p.w[i].squaredNorm() / p.inv_inertia[i]);
    if (woken_[i]) {
      ++stats_.displacement[WakeStats::bin_of(box.min_image(p.x[i] - wake_x_[i]).norm() / p.radius[i])];
      woken_[i] = 0;
    }
    p.state[i] = State::sleeping;
    p.v[i] = p.w[i] = Vec3::Zero();
    ++p.sleep_epoch[i];
    pop.top_sleeping = std::max(pop.top_sleeping, p.x[i].z() + p.radius[i]);
    ++stats.sleeps;
  }
  if (!asleep.empty()) pop.prune_active();
}

const std::vector<std::uint32_t>& SleepWake::wake(Population& pop, std::vector<std::pair<std::uint32_t, WakeCause>>& wake,
                                                  EnergyLedger& ledger, const Vec3& gravity, RunStats& stats) {
  woken_now_.clear();
  if (wake.empty()) return woken_now_;
  ParticleStore& p = pop.p;
  std::sort(wake.begin(), wake.end());  // by particle, then cause: the first of a particle's causes
  for (const auto& [i, why] : wake) {
    if (p.state[i] != State::sleeping) continue;  // a repeat: already woken
    switch (why) {
      case WakeCause::made: ++stats_.by_contact_made; break;
      case WakeCause::broken: ++stats_.by_contact_broken; break;
      case WakeCause::force: ++stats_.by_force; break;
    }
    wake_x_[i] = p.x[i];
    woken_[i] = 1;
    p.quiet_time[i] = 0.0;
    p.f[i] = p.mass[i] * gravity;  // recomputed at the next force evaluation; v = 0 so the half kick is harmless
    p.t[i] = Vec3::Zero();
    ledger.clear(i);
    pop.activate(i);
    woken_now_.push_back(i);
    ++stats.wake_ups;
  }
  wake.clear();
  return woken_now_;
}

}  // namespace adem::core
