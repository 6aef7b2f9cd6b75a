#include "dem/core/force_pass.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/contact/hertz.hpp"

namespace adem::core {

namespace {

// A pair's history as the pair sees it when listed from its larger index (contact::seen_from_other_side).
contact::ContactHistory as_seen(bool mirrored, const contact::ContactHistory& h) {
  return mirrored ? contact::seen_from_other_side(h) : h;
}

// Below this many listed pairs a pass stays on one thread: a parallel region costs a few microseconds, the
// evaluation of a pair about a tenth of one (docs/benchmarks.md, "Threads").
constexpr std::size_t parallel_pairs = 64;

}  // namespace

ForcePass::ForcePass(contact::AnyContactLaw law, const contact::PairConstants& pp,
                     const std::optional<contact::PairConstants>& pw, double skin, double max_overlap,
                     std::size_t particles)
    : law_(law), pp_(pp), pw_(pw.value_or(pp)), floor_(pw.has_value()), skin_(skin), max_overlap_(max_overlap) {
  range_ = std::visit([&](const auto& l) { return l.range(pp_); }, law_);
  if (floor_) range_ = std::max(range_, std::visit([&](const auto& l) { return l.range(pw_); }, law_));
  reset(particles);
}

void ForcePass::reset(std::size_t particles) {
  pairs_.clear();
  table_.floor.assign(particles, ContactRecord{});
  table_.pairs.clear();
  count_.assign(particles, 0);
  kick_ahead_.assign(particles, Vec3::Zero());
  speed_.assign(particles, 0.0);
  x_at_build_.assign(particles, Vec3::Zero());
  joining_.assign(particles, 0);
}

void ForcePass::build(const ParticleStore& p, std::vector<std::uint32_t>& active, CellGrid& grid,
                      const PeriodicBox& box) {
  std::sort(active.begin(), active.end());
  pairs_.clear();
  for (std::uint32_t i : active) grid.move(i, p.x[i]);
  for (std::uint32_t i : active) {
    const Vec3 xi = p.x[i];
    grid.for_each_near(xi, [&](std::uint32_t j) {
      if (j == i) return;
      if (p.state[j] == State::active && j < i) return;  // the pair is listed from j's side
      const double c = p.radius[i] + p.radius[j] + range_ + skin_;
      if (box.min_image(p.x[j] - xi).squaredNorm() >= c * c) return;
      auto it = table_.pairs.find(pair_key(i, j));
      pairs_.push_back({i, j, it == table_.pairs.end() ? nullptr : &it->second});
    });
    x_at_build_[i] = xi;
  }
}

void ForcePass::build_all(const ParticleStore& p, std::vector<std::uint32_t>& active) {
  std::sort(active.begin(), active.end());
  pairs_.clear();
  for (std::uint32_t i : active) {
    for (std::uint32_t j = 0; j < p.size(); ++j) {
      if (j == i || (p.state[j] != State::active && p.state[j] != State::sleeping)) continue;
      if (p.state[j] == State::active && j < i) continue;  // the pair is listed from j's side
      auto it = table_.pairs.find(pair_key(i, j));
      pairs_.push_back({i, j, it == table_.pairs.end() ? nullptr : &it->second});
    }
    x_at_build_[i] = p.x[i];
  }
}

void ForcePass::left_active(const ParticleStore& p) {
  // Every entry is listed from an active particle, so an entry whose i is not active now has just left.
  std::size_t kept = 0;
  for (PairEntry e : pairs_) {
    if (p.state[e.i] == State::flying || p.state[e.j] == State::flying) continue;
    if (p.state[e.i] != State::active) {
      if (p.state[e.j] != State::active) continue;  // two sleepers: not evaluated
      std::swap(e.i, e.j);                          // from the active partner (the history is keyed by the pair)
    }
    pairs_[kept++] = e;
  }
  pairs_.resize(kept);
}

void ForcePass::woke(const ParticleStore& p, const std::vector<std::uint32_t>& woken, const CellGrid& grid,
                     const PeriodicBox& box) {
  if (woken.empty()) return;
  for (std::uint32_t j : woken) joining_[j] = 1;
  // The pairs of the woken listed already: from an active particle that listed them while they slept.
  present_.clear();
  for (const PairEntry& e : pairs_)
    if (joining_[e.j]) present_.push_back(pair_key(e.i, e.j));
  std::sort(present_.begin(), present_.end());
  for (std::uint32_t j : woken) {
    const Vec3 xj = p.x[j];
    grid.for_each_near(xj, [&](std::uint32_t k) {
      // (the grid holds only landed particles: k is active from before, woken now, or asleep)
      if (k == j || (joining_[k] && k < j)) return;  // a pair of two woken: once, from the smaller index
      const bool old_active = p.state[k] == State::active && !joining_[k];
      // The Verlet bound: until the next build j moves less than skin/2 from here and an active k less than skin/2
      // from where it was binned (x_at_build_), a sleeper not at all; a pair farther apart than reach + skin over
      // those positions cannot come within reach. The grid holds the active at x_at_build_ and the rest where
      // they lie, so the block around j finds every k closer than a cell.
      const Vec3 xk = old_active ? x_at_build_[k] : p.x[k];
      const double c = p.radius[j] + p.radius[k] + range_ + skin_;
      if (box.min_image(xk - xj).squaredNorm() >= c * c) return;
      const std::uint64_t key = pair_key(j, k);
      if (old_active && std::binary_search(present_.begin(), present_.end(), key)) return;
      auto it = table_.pairs.find(key);
      pairs_.push_back({j, k, it == table_.pairs.end() ? nullptr : &it->second});
    });
    x_at_build_[j] = xj;
  }
  for (std::uint32_t j : woken) joining_[j] = 0;
}

template <bool General>
void ForcePass::pass(ParticleStore& p, const std::vector<std::uint32_t>& active, const PeriodicBox& box,
                     const PassStep& s, EnergyLedger& ledger, const ExternalLoads* loads, ContactProbe* probe) {
  ForceEvents& ev = events_;
  // Locals: the stores into the particle arrays below could alias members and arguments, which would make the
  // compiler reload them at every pair.
  const double dt = s.dt, wake_force = s.wake_force, time = s.time, max_overlap = max_overlap_;
  const std::int64_t step = s.step;
  const PeriodicBox bx = box;
  auto image = [&bx](const Vec3& d) {
    if constexpr (General)
      return bx.min_image(d);
    else
      return bx.periodic_image(d);
  };
  std::int64_t checks = 0, evaluations = 0;
  if (General && probe) probe->entries.clear();
  const double half_dt = 0.5 * dt;
  const bool energy_on = ledger.on();
  const double horizon = s.horizon;
  StepDemand& demand = ev.demand;
  demand = StepDemand{};
  if (horizon > 0.0)
    for (std::uint32_t i : active) {
      speed_[i] = p.v[i].norm();
      demand.max_speed = std::max(demand.max_speed, speed_[i]);
    }
  for (std::uint32_t i : active) {
    kick_ahead_[i] = p.f[i] * (half_dt * p.inv_mass[i]);  // the last forces (a sleeping j does not move: zero below)
    if (General && loads) {
      p.f[i] = loads->force[i];
      p.t[i] = loads->torque[i];
    } else {
      p.f[i] = p.mass[i] * s.gravity;
      p.t[i] = Vec3::Zero();
    }
    count_[i] = 0;
    ledger.clear(i);
  }
  std::visit(
      [&](const auto& law) {
        // Each listed pair in two halves: `assess` evaluates the law and writes only into its outcome; `apply`
        // books the outcome (forces on the particles, the contact table, the events) in the list's order. The
        // halves of different pairs do not touch each other's data, so assessing every pair first — on several
        // threads — and applying them after, in order, gives the same bits as one pair after the other.
        auto assess = [&](const PairEntry& e, PairOutcome& o) __attribute__((always_inline)) {
          const std::uint32_t i = e.i, j = e.j;
          const Vec3 d = image(p.x[j] - p.x[i]);
          const double dist2 = d.squaredNorm();
          const double touch = p.radius[i] + p.radius[j];
          if (!e.rec && dist2 >= touch * touch) {  // apart and no neck: nothing to evaluate
            o.kind = PairOutcome::apart;
            o.threat = 0.0;
            if (horizon > 0.0) {
              // About to touch: approaching ((v_j - v_i)·d < 0) with a gap |d| - touch that the speeds' sum
              // closes within the horizon (a sleeping j does not move).
              const double closing = speed_[i] + (p.state[j] == State::active ? speed_[j] : 0.0);
              const double reach = touch + closing * horizon;
              if (dist2 < reach * reach && (p.v[j] - p.v[i]).dot(d) < 0.0) o.threat = closing;
            }
            return;
          }
          const double dist = std::sqrt(dist2);
          o.j_active = p.state[j] == State::active;
          o.k = contact::sphere_sphere(d, dist, p.v[i], p.v[j], p.w[i], p.w[j], p.radius[i], p.radius[j]);
          contact::add_predicted_rate(o.k, kick_ahead_[i], o.j_active ? kick_ahead_[j] : Vec3::Zero());
          if (o.k.delta > max_overlap) {
            o.kind = PairOutcome::blown;
            return;
          }
          o.h = e.rec ? as_seen(i > j, e.rec->history) : contact::ContactHistory{};
          o.cf = law.evaluate(pp_, o.k, o.h, dt);
          o.kind = PairOutcome::evaluated;
        };
        auto apply = [&](PairEntry& e, const PairOutcome& o) __attribute__((always_inline)) {
          const std::uint32_t i = e.i, j = e.j;
          ++checks;
          if (o.kind == PairOutcome::apart) {
            demand.pair_speed = std::max(demand.pair_speed, o.threat);
            return;
          }
          const contact::Kinematics& k = o.k;
          const bool j_active = o.j_active;
          if (o.kind == PairOutcome::blown)
            // What tells a missed contact (no record: the pair was not evaluated while it closed) from a collision
            // too fast for the model (a record, and an approach rate of tens of m/s): both are in the message.
            throw NumericalError("overlap " + check::format_value(k.delta / p.radius[i]) + " r_p between particles " +
                                 std::to_string(i) + " and " + std::to_string(j) +
                                 " at t = " + check::format_value(time) + " s (step " + std::to_string(step) +
                                 "; approach rate " + check::format_value(k.delta_rate) + " m/s, " +
                                 (e.rec ? "in contact before this step" : "not in contact before this step") + ", j " +
                                 (j_active ? "active" : "asleep") + "): the run blew up or dt is too large");
          const bool mirrored = i > j;  // listed from its larger index: the table's history is seen from j
          const contact::ContactHistory& h = o.h;
          const contact::ContactForces& cf = o.cf;
          ++evaluations;
          if (General && probe) probe->entries.push_back({i, static_cast<std::int64_t>(j), k, cf});
          if (!cf.in_contact) {
            if (e.rec) {  // broken
              if (energy_on) ledger.book_break(law.break_loss(pp_, k, as_seen(mirrored, e.rec->history), dt));
              table_.pairs.erase(pair_key(i, j));
              e.rec = nullptr;
              ev.disturbed.push_back(i);
              if (j_active)
                ev.disturbed.push_back(j);
              else
                ev.wake.push_back({j, WakeCause::broken});
            }
            return;
          }
          if (horizon > 0.0) {
            demand.pair_speed = std::max(demand.pair_speed, std::abs(k.delta_rate));
            demand.pair_radius = std::max(demand.pair_radius, cf.contact_radius);
          }
          if (!e.rec) e.rec = &table_.pairs[pair_key(i, j)];
          if (energy_on)
            ledger.book_limits(law, pp_, k, as_seen(mirrored, e.rec->history), h, cf, dt);  // (before it is overwritten)
          e.rec->history = as_seen(mirrored, h);
          ++count_[i];
          p.f[i] += cf.force_i;
          p.t[i] += cf.torque_i;
          if (energy_on) {
            // Dashpot parts, assembled as in the composite: force -F_nd·n + F_sd on i (j: the opposite), torques
            // l·n × F_sd on both, the rolling and twisting couples +M on i and -M on j. A sleeping j does not move.
            const Vec3 fn = -cf.normal_damping_force * k.n;
            const Vec3 nxFs = k.n.cross(cf.sliding_damping_force);
            const Vec3 mt = cf.twisting_damping_moment * k.n;
            DampingLoad& di = ledger.load(i);
            di.normal_force += fn;
            di.sliding_force += cf.sliding_damping_force;
            di.sliding_torque += k.lever_i * nxFs;
            di.rolling_torque += cf.rolling_damping_torque;
            di.twisting_torque += mt;
            if (j_active) {
              DampingLoad& dj = ledger.load(j);
              dj.normal_force -= fn;
              dj.sliding_force -= cf.sliding_damping_force;
              dj.sliding_torque += k.lever_j * nxFs;
              dj.rolling_torque -= cf.rolling_damping_torque;
              dj.twisting_torque -= mt;
            }
          }
          if (j_active) {
            ++count_[j];
#ifdef ADEM_FAULT_HALF_REACTION  // a deliberately broken pass (tests/twobody: the fault-injection test must fail)
            p.f[j] -= 0.5 * cf.force_i;
#else
            p.f[j] -= cf.force_i;
#endif
            p.t[j] += cf.torque_j;
            if (cf.made) {
              ev.disturbed.push_back(i);
              ev.disturbed.push_back(j);
            }
          } else if (cf.made) {
            ev.disturbed.push_back(i);
            ev.wake.push_back({j, WakeCause::made});
          } else if (e.rec->ref_epoch != p.sleep_epoch[j]) {
            // The reference force of the wake rule: the force when the partner fell asleep (taken at the first
            // evaluation after it did).
            e.rec->ref_epoch = p.sleep_epoch[j];
            e.rec->force_ref = cf.force_i;
          } else if ((cf.force_i - e.rec->force_ref).squaredNorm() > wake_force * wake_force) {
            ev.wake.push_back({j, WakeCause::force});
          }
        };
        const std::size_t n = pairs_.size();
        if (threads_ > 1 && n >= parallel_pairs) {
          outcomes_.resize(n);
          ++threaded_passes_;
#pragma omp parallel for num_threads(threads_) schedule(static)
          for (std::size_t m = 0; m < n; ++m) assess(pairs_[m], outcomes_[m]);
          for (std::size_t m = 0; m < n; ++m) apply(pairs_[m], outcomes_[m]);
        } else {
          PairOutcome o;
          for (PairEntry& e : pairs_) {
            assess(e, o);
            apply(e, o);
          }
        }
        if (!floor_) return;
        const Vec3 up = Vec3::UnitZ();
        for (std::uint32_t i : active) {
          ContactRecord& rec = table_.floor[i];
          const double r = p.radius[i];
          if (!rec.history.in_contact && p.x[i].z() >= r) {
            // About to touch the floor: falling with a gap z - r its speed closes within the horizon.
            if (horizon > 0.0 && p.v[i].z() < 0.0 && p.x[i].z() - r < speed_[i] * horizon)
              demand.floor_speed = std::max(demand.floor_speed, speed_[i]);
            continue;
          }
          contact::Kinematics k = contact::sphere_plane(p.x[i].z(), up, p.v[i], p.w[i], r);
          contact::add_predicted_rate(k, kick_ahead_[i], Vec3::Zero());
          if (k.delta > max_overlap)
            throw NumericalError("overlap " + check::format_value(k.delta / r) + " r_p between particle " +
                                 std::to_string(i) + " and the floor at t = " + check::format_value(time) +
                                 " s: the run blew up or dt is too large");
          const bool was = rec.history.in_contact;
          const contact::ContactHistory before = energy_on ? rec.history : contact::ContactHistory{};
          const contact::ContactForces cf = law.evaluate(pw_, k, rec.history, dt);
          ++evaluations;
          if (General && probe) probe->entries.push_back({i, -1, k, cf});
          if (cf.in_contact != was) ev.disturbed.push_back(i);
          if (!cf.in_contact) {
            if (was && energy_on) ledger.book_break(law.break_loss(pw_, k, before, dt));
            continue;
          }
          if (horizon > 0.0) {
            demand.floor_speed = std::max(demand.floor_speed, std::abs(k.delta_rate));
            demand.floor_radius = std::max(demand.floor_radius, cf.contact_radius);
          }
          ++count_[i];
          p.f[i] += cf.force_i;
          p.t[i] += cf.torque_i;
          if (energy_on) {
            ledger.book_limits(law, pw_, k, before, rec.history, cf, dt);
            DampingLoad& di = ledger.load(i);
            di.normal_force -= cf.normal_damping_force * k.n;
            di.sliding_force += cf.sliding_damping_force;
            di.sliding_torque += k.lever_i * k.n.cross(cf.sliding_damping_force);
            di.rolling_torque += cf.rolling_damping_torque;
            di.twisting_torque += cf.twisting_damping_moment * k.n;
          }
        }
      },
      law_);
  // The lid (set_lid): a frictionless elastic Hertz push down on what reaches it; conservative (its energy is in
  // stored_energy), so the ledger books nothing.
  if (lid_ < std::numeric_limits<double>::infinity())
    for (std::uint32_t i : active) {
      const double d = p.x[i].z() + p.radius[i] - lid_;
      if (d <= 0.0) continue;
      if (d > max_overlap)
        throw NumericalError("overlap " + check::format_value(d / p.radius[i]) + " r_p between particle " +
                             std::to_string(i) + " and the lid at t = " + check::format_value(time) +
                             " s: the run blew up or dt is too large");
      p.f[i].z() -= contact::hertz::force(p.radius[i], pw_.E, d);
      ++evaluations;
    }
  ev.pair_checks = checks;
  ev.evaluations = evaluations;
}

template void ForcePass::pass<false>(ParticleStore&, const std::vector<std::uint32_t>&, const PeriodicBox&,
                                     const PassStep&, EnergyLedger&, const ExternalLoads*, ContactProbe*);
template void ForcePass::pass<true>(ParticleStore&, const std::vector<std::uint32_t>&, const PeriodicBox&,
                                    const PassStep&, EnergyLedger&, const ExternalLoads*, ContactProbe*);

std::vector<std::uint64_t> ForcePass::sorted_pair_keys() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(table_.pairs.size());
  for (const auto& [key, rec] : table_.pairs) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<OutputContact> ForcePass::contacts(const ParticleStore& p, const PeriodicBox& box) const {
  std::vector<OutputContact> out;
  const std::vector<std::uint64_t> keys = sorted_pair_keys();
  std::visit(
      [&](const auto& law) {
        for (std::uint32_t i = 0; floor_ && i < p.size(); ++i) {
          const ContactRecord& rec = table_.floor[i];
          if (!rec.history.in_contact) continue;
          const auto k = contact::sphere_plane(p.x[i].z(), Vec3::UnitZ(), p.v[i], p.w[i], p.radius[i]);
          contact::ContactHistory h = rec.history;
          const auto cf = law.evaluate(pw_, k, h, 0.0);
          out.push_back(
              {i, -1, k.n, cf.normal_force, cf.elastic_normal_force, cf.tangential_force, k.delta, cf.contact_radius});
        }
        for (std::uint64_t key : keys) {
          const auto i = static_cast<std::uint32_t>(key >> 32), j = static_cast<std::uint32_t>(key & 0xffffffffu);
          const Vec3 d = box.min_image(p.x[j] - p.x[i]);
          const double dist = d.norm();
          const auto k = contact::sphere_sphere(d, dist, p.v[i], p.v[j], p.w[i], p.w[j], p.radius[i], p.radius[j]);
          contact::ContactHistory h = table_.pairs.at(key).history;
          const auto cf = law.evaluate(pp_, k, h, 0.0);
          if (!cf.in_contact) continue;
          out.push_back(
              {i, j, k.n, cf.normal_force, cf.elastic_normal_force, cf.tangential_force, k.delta, cf.contact_radius});
        }
      },
      law_);
  std::sort(out.begin(), out.end(), [](const OutputContact& a, const OutputContact& b) {
    return std::tie(a.i, a.j) < std::tie(b.i, b.j);  // floor (j = -1) first
  });
  return out;
}

contact::ContactEnergy ForcePass::stored_energy(const ParticleStore& p, const PeriodicBox& box) const {
  contact::ContactEnergy s;
  auto add = [&](const contact::ContactEnergy& e) {
    s.normal += e.normal;
    s.sliding += e.sliding;
    s.rolling += e.rolling;
    s.twisting += e.twisting;
  };
  const std::vector<std::uint64_t> keys = sorted_pair_keys();  // canonical order: the same sums after a resume
  std::visit(
      [&](const auto& law) {
        for (std::uint32_t i = 0; floor_ && i < p.size(); ++i) {
          const auto& h = table_.floor[i].history;
          if (h.in_contact) add(law.stored_energy(pw_, p.radius[i] - p.x[i].z(), h));
        }
        for (std::uint64_t key : keys) {
          const auto i = static_cast<std::uint32_t>(key >> 32), j = static_cast<std::uint32_t>(key & 0xffffffffu);
          const double dist = box.min_image(p.x[j] - p.x[i]).norm();
          add(law.stored_energy(pp_, p.radius[i] + p.radius[j] - dist, table_.pairs.at(key).history));
        }
      },
      law_);
  if (lid_ < std::numeric_limits<double>::infinity())
    for (std::uint32_t i = 0; i < p.size(); ++i)
      if (p.state[i] == State::active)
        s.normal += contact::hertz::energy(p.radius[i], pw_.E, p.x[i].z() + p.radius[i] - lid_);
  return s;
}

void ForcePass::tear_overstretched(const ParticleStore& p, const PeriodicBox& box) {
  std::visit(
      [&](const auto& law) {
        const double pair_range = law.range(pp_), floor_range = law.range(pw_);
        std::erase_if(table_.pairs, [&](const auto& kv) {
          const auto i = static_cast<std::uint32_t>(kv.first >> 32);
          const auto j = static_cast<std::uint32_t>(kv.first & 0xffffffffu);
          return box.min_image(p.x[j] - p.x[i]).norm() - p.radius[i] - p.radius[j] > pair_range;
        });
        for (std::uint32_t i = 0; floor_ && i < p.size(); ++i)
          if (p.x[i].z() - p.radius[i] > floor_range) table_.floor[i] = ContactRecord{};
      },
      law_);
  pairs_.clear();
}

}  // namespace adem::core
