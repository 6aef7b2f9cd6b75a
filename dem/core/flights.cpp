#include "dem/core/flights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace adem::core {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The index of member i in its rigid flight.
std::size_t member_slot(const std::vector<std::uint32_t>& members, std::uint32_t i) {
  return static_cast<std::size_t>(std::lower_bound(members.begin(), members.end(), i) - members.begin());
}

// The time until a body at height z0 rising at vz comes within reach of the lid, z0 + vz τ - ½ g τ² = z_reach (the
// earlier root); +inf if it turns back below it, 0 if it is there already. z_reach = lid - (radius + skin).
double time_to_lid(double z0, double vz, double z_reach, double g) {
  if (!std::isfinite(z_reach)) return inf;
  if (z0 >= z_reach) return 0.0;
  const double disc = vz * vz - 2.0 * g * (z_reach - z0);
  if (vz <= 0.0 || disc < 0.0) return inf;
  return (vz - std::sqrt(disc)) / g;
}

// Positive root τ of z0 + vz τ - ½ g τ² = z_target, for z0 > z_target (the particle gets there on the way down).
double time_to_height(double z0, double vz, double z_target, double g) {
  const double drop = z0 - z_target;
  if (drop <= 0.0) return 0.0;
  return (vz + std::sqrt(vz * vz + 2.0 * g * drop)) / g;
}

}  // namespace

Flights::Flights(const FlightSettings& s, std::size_t particles)
    : s_(s),
      g_vec_(0.0, 0.0, -s.gravity),
      x0_(particles, Vec3::Zero()),
      v0_(particles, Vec3::Zero()),
      t0_(particles, 0.0),
      rigid_of_(particles, -1),
      rigid_quiet_(particles, 0.0),
      local_(particles, 0),
      blocker_(particles, -1) {
  reset();
  // Free clusters are looked for 8 times per quiet time (the rigid motion must hold at every look).
  rigid_check_every_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(s_.quiet_time / (8.0 * s_.dt)));
}

void Flights::reset() {
  const std::size_t n = x0_.size();
  wake_.assign(n, 0.0);
  static_wake_.assign(n, 0.0);
  recheck_.assign(n, 0);
  rigid_.clear();
  rigid_of_.assign(n, -1);
  rigid_quiet_.assign(n, 0.0);
  rigid_members_ = 0;
}

double Flights::next_due() const {
  double t = inf;
  for (std::uint32_t i : flying_) t = std::min(t, wake_[i]);
  for (const auto& [key, f] : rigid_) t = std::min(t, f.wake);
  return t;
}

void Flights::rebuild(const Population& pop) {
  flying_.clear();
  for (std::uint32_t i = 0; i < pop.p.size(); ++i)
    if (pop.p.state[i] == State::flying && rigid_of_[i] < 0) flying_.push_back(i);
}

// ---------------------------------------------------------------------------------------------------------------
// Where a flight is

Vec3 Flights::position(const ParticleStore& p, std::uint32_t i, double t) const {
  (void)p;
  if (rigid_of_[i] >= 0) {
    const RigidFlight& f = rigid_.at(static_cast<std::uint32_t>(rigid_of_[i]));
    return s_.box.wrap(f.body.member_position(member_slot(f.members, i), t));
  }
  const double tau = t - t0_[i];
  return s_.box.wrap(x0_[i] + v0_[i] * tau + 0.5 * tau * tau * g_vec_);
}

Vec3 Flights::velocity(const ParticleStore& p, std::uint32_t i, double t) const {
  (void)p;
  if (rigid_of_[i] >= 0) {
    const RigidFlight& f = rigid_.at(static_cast<std::uint32_t>(rigid_of_[i]));
    return f.body.member_velocity(member_slot(f.members, i), t);
  }
  return v0_[i] + (t - t0_[i]) * g_vec_;
}

Vec3 Flights::spin(const ParticleStore& p, std::uint32_t i, double t) const {
  if (rigid_of_[i] >= 0) return rigid_.at(static_cast<std::uint32_t>(rigid_of_[i])).body.omega(t);
  return p.w[i];
}

double Flights::top_of_flights(const ParticleStore& p, double t, double r) const {
  double top = -inf;
  for (std::uint32_t k : flying_) top = std::max(top, position(p, k, t).z() + p.radius[k] + r + s_.skin);
  for (const auto& [key, f] : rigid_)
    top = std::max(top, f.body.centre(t).z() + f.body.bounding_radius() + r + s_.skin);
  return top;
}

// ---------------------------------------------------------------------------------------------------------------
// Single flights

void Flights::start(Population& pop, std::uint32_t i, double t) {
  ParticleStore& p = pop.p;
  if (pop.grid.contains(i)) pop.grid.remove(i);
  if (p.state[i] == State::active) {
    pop.active.erase(std::find(pop.active.begin(), pop.active.end(), i));
    pop.lists_stale = true;
  }
  p.state[i] = State::flying;
  x0_[i] = p.x[i];
  v0_[i] = p.v[i];
  t0_[i] = t;
  flying_.push_back(i);
  schedule(pop, i, t);
}

void Flights::maybe_take_off(Population& pop, std::uint32_t i, std::uint32_t contacts, double t) {
  if (!s_.single || contacts != 0) return;
  if (pop.p.x[i].z() + pop.p.radius[i] + 3.0 * s_.skin > s_.lid) return;  // at the lid: its contact is integrated
  if (!clear_of_obstacles(pop, i, pop.p.x[i], 3.0 * s_.skin)) return;
  if (near_a_flight(pop.p, pop.p.x[i], pop.p.radius[i], t, 3.0 * s_.skin)) return;
  start(pop, i, t);
}

// The time at which a flight must be integrated again: when the particle could first come within contact + skin
// of anything. A vertical flight (a release) is checked exactly against the particles in its column; any other
// flight against the packing's top plane and against the gap to its nearest obstacle. Either bound is safe, so
// the later one is used.
void Flights::schedule(const Population& pop, std::uint32_t i, double t) {
  const ParticleStore& p = pop.p;
  const Vec3 x = position(p, i, t), v = velocity(p, i, t);
  const double ri = p.radius[i], skin = s_.skin, g = s_.gravity;
  double tau = 0.0;
  if (v.x() == 0.0 && v.y() == 0.0 && v.z() <= 0.0) {
    // Falling straight down: it enters the reach (radius D) of column obstacle k at height z_k + sqrt(D² - ρ²);
    // obstacles it has already passed are behind it.
    double z_hit = ri + skin;  // the floor
    pop.grid.for_each_in_column(x, [&](std::uint32_t k) {
      if (k == i) return;
      const Vec3 d = s_.box.min_image(p.x[k] - x);
      const double D = ri + p.radius[k] + skin;
      const double rho2 = d.x() * d.x() + d.y() * d.y();
      if (rho2 >= D * D) return;
      const double h = std::sqrt(D * D - rho2);
      if (x.z() >= p.x[k].z() + h)
        z_hit = std::max(z_hit, p.x[k].z() + h);
      else if (x.z() > p.x[k].z() - h)
        z_hit = x.z();  // within reach now
    });
    tau = time_to_height(x.z(), v.z(), z_hit, g);
  } else {
    const double tau_top = time_to_height(x.z(), v.z(), pop.packing_top(i) + ri + skin, g);
    const double free = gap_to_obstacles(pop, i, x) - skin;
    double tau_gap = 0.0;
    if (free > 0.0) {
      const double u = v.norm();
      tau_gap = 2.0 * free / (u + std::sqrt(u * u + 2.0 * g * free));  // u τ + ½ g τ² = free
    }
    tau = std::max(tau_top, tau_gap);
    tau = std::min(tau, time_to_lid(x.z(), v.z(), s_.lid - ri - skin, g));
  }
  static_wake_[i] = t + tau;
  schedule_against_flights(p, i, t);
}

// The other flights' part of the schedule alone (when a periodic-image horizon has come): the packing and floor
// part stays valid until the next list build, which reschedules everything.
void Flights::schedule_against_flights(const ParticleStore& p, std::uint32_t i, double t) {
  const FlightReach other = reach_of_flights(p, position(p, i, t), velocity(p, i, t), p.radius[i], t, i, -1);
  const double tau = std::min(static_wake_[i] - t, other.tau);
  recheck_[i] = other.horizon < tau && other.horizon > 0.0;
  wake_[i] = t + std::min(tau, other.horizon);
}

// Other flights (flight_reach.hpp): the earliest reach over every other flight, single or rigid (a rigid flight
// counts as its bounding sphere about its centre of mass, which is on a parabola too), and the nearest
// periodic-image horizon.
FlightReach Flights::reach_of_flights(const ParticleStore& p, const Vec3& x, const Vec3& v, double r, double t,
                                      std::int64_t self_single, std::int64_t self_rigid) const {
  FlightReach out;
  auto against = [&](const Vec3& xk, const Vec3& vk, double rk, bool rotating) {
    const FlightReach k = reach_between(s_.box.min_image(xk - x), vk - v, r + rk + s_.skin, s_.box.L, rotating);
    out.tau = std::min(out.tau, k.tau);
    out.horizon = std::min(out.horizon, k.horizon);
  };
  const bool self_rotating = self_rigid >= 0;
  for (std::uint32_t k : flying_)
    if (static_cast<std::int64_t>(k) != self_single)
      against(position(p, k, t), velocity(p, k, t), p.radius[k], self_rotating);
  for (const auto& [key, f] : rigid_)
    if (static_cast<std::int64_t>(key) != self_rigid)
      against(s_.box.wrap(f.body.centre(t)), f.body.centre_velocity(t), f.body.bounding_radius(), true);
  return out;
}

void Flights::reschedule(const Population& pop, double t) {
  for (std::uint32_t i : flying_) schedule(pop, i, t);
  for (auto& [key, f] : rigid_) schedule_rigid(pop, key, t);
}

void Flights::land_due(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, double t) {
  if (!flying_.empty()) {
    std::vector<std::uint32_t> due_now;
    for (std::uint32_t i : flying_)
      if (wake_[i] <= t) due_now.push_back(i);
    std::sort(due_now.begin(), due_now.end());
    for (std::uint32_t i : due_now) due(pop, ledger, stats, i, t);
  }
  if (!rigid_.empty()) {
    std::vector<std::uint32_t> due_now;
    for (const auto& [key, f] : rigid_)
      if (f.wake <= t) due_now.push_back(key);
    for (std::uint32_t key : due_now) rigid_due(pop, pass, ledger, stats, key, t);
  }
}

// A flight whose wake time has come: land it, unless only the periodic-image horizon was due and the other flights,
// checked again, leave it time.
void Flights::due(Population& pop, EnergyLedger& ledger, RunStats& stats, std::uint32_t i, double t) {
  if (recheck_[i]) {
    schedule_against_flights(pop.p, i, t);
    if (wake_[i] > t) return;
  }
  land(pop, ledger, stats, i, t);
}

void Flights::land(Population& pop, EnergyLedger& ledger, RunStats& stats, std::uint32_t i, double t) {
  ParticleStore& p = pop.p;
  p.x[i] = position(p, i, t);
  p.v[i] = velocity(p, i, t);
  p.f[i] = p.mass[i] * g_vec_;  // nothing touches it yet
  p.t[i] = Vec3::Zero();
  ledger.clear(i);
  stats.flight_steps_skipped += (t - t0_[i]) / s_.dt;
  p.quiet_time[i] = 0.0;
  flying_.erase(std::find(flying_.begin(), flying_.end(), i));
  pop.activate(i);
  pop.grid.insert(i, p.x[i]);
}

// Distance from a sphere of radius r_i at x to the surface of the nearest particle or the floor (a lower bound
// when nothing lies within the searched block of cells).
double Flights::gap_to_obstacles(const Population& pop, std::uint32_t i, const Vec3& x,
                                 const std::vector<std::uint32_t>* exclude) const {
  const ParticleStore& p = pop.p;
  const double ri = p.radius[i];
  constexpr int k = 2;
  double gap = std::max(0.0, k * pop.grid.min_cell() - ri - s_.max_radius);
  gap = std::min(gap, x.z() - ri);
  pop.grid.for_each_within(x, k, [&](std::uint32_t j) {
    if (j == i) return;
    if (exclude && std::binary_search(exclude->begin(), exclude->end(), j)) return;
    gap = std::min(gap, s_.box.min_image(p.x[j] - x).norm() - ri - p.radius[j]);
  });
  return gap;
}

bool Flights::clear_of_obstacles(const Population& pop, std::uint32_t i, const Vec3& x, double margin,
                                 const std::vector<std::uint32_t>* exclude) {
  const ParticleStore& p = pop.p;
  const double ri = p.radius[i];
  if (x.z() - ri <= margin) return false;
  // The block of gap_to_obstacles (k = 2): beyond it every particle is more than 2·min_cell from x, the lower bound
  // that decides when the block holds nothing within the margin.
  constexpr int k = 2;
  if (!(std::max(0.0, k * pop.grid.min_cell() - ri - s_.max_radius) > margin)) return false;
  auto blocks = [&](std::uint32_t j) {
    if (j == i || (exclude && std::binary_search(exclude->begin(), exclude->end(), j))) return false;
    return !(s_.box.min_image(p.x[j] - x).norm() - ri - p.radius[j] > margin);
  };
  // The last blocker first: the answer is the scan's, which would meet it (it is in the grid and in the block).
  const std::int64_t b = blocker_[i];
  if (b >= 0 && pop.grid.within(x, k, static_cast<std::uint32_t>(b)) && blocks(static_cast<std::uint32_t>(b)))
    return false;
  bool clear = true;
  pop.grid.for_each_within(x, k, [&](std::uint32_t j) {
    if (clear && blocks(j)) {
      clear = false;
      blocker_[i] = j;
    }
  });
  return clear;
}

bool Flights::near_a_flight(const ParticleStore& p, const Vec3& x, double r, double t, double margin) const {
  for (std::uint32_t k : flying_)
    if (!(s_.box.min_image(position(p, k, t) - x).norm() - r - p.radius[k] > margin)) return true;
  for (const auto& [key, f] : rigid_)
    if (!(s_.box.min_image(s_.box.wrap(f.body.centre(t)) - x).norm() - r - f.body.bounding_radius() > margin))
      return true;
  return false;
}

// ---------------------------------------------------------------------------------------------------------------
// Rigid flights

void Flights::try_rigid(Population& pop, const ForcePass& pass, EnergyLedger& ledger, RunStats& stats, double t,
                        std::int64_t step) {
  if (!(s_.single && s_.rigid) || step % rigid_check_every_ != 0) return;
  if (pop.lists_stale) return;  // the pair list is stale (a sleep, wake or take-off this step): look next time
  ParticleStore& p = pop.p;
  const std::vector<std::uint32_t>& active = pop.active;
  const std::size_t n = active.size();
  if (n < 2) {
    for (std::uint32_t i : active) rigid_quiet_[i] = 0.0;
    return;
  }
  for (std::size_t a = 0; a < n; ++a) local_[active[a]] = static_cast<std::uint32_t>(a);
  std::vector<std::uint32_t> parent(n);
  for (std::size_t a = 0; a < n; ++a) parent[a] = static_cast<std::uint32_t>(a);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<char> bound(n, 0);  // touches, or is within reach of, something outside its cluster
  for (const PairEntry& e : pass.pairs()) {
    const std::uint32_t a = local_[e.i];
    if (p.state[e.j] != State::active) {
      bound[a] = 1;  // a sleeper within reach
      continue;
    }
    if (e.rec && e.rec->history.in_contact) parent[find(a)] = find(local_[e.j]);
  }
  for (const PairEntry& e : pass.pairs())
    if (p.state[e.j] == State::active && find(local_[e.i]) != find(local_[e.j]))
      bound[local_[e.i]] = bound[local_[e.j]] = 1;  // another body within reach
  const double floor_clear = s_.range + 3.0 * s_.skin;
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t i = active[a];
    if (pass.table().floor[i].history.in_contact || p.x[i].z() - p.radius[i] < floor_clear) bound[a] = 1;
  }
  for (std::size_t a = 0; a < n; ++a)
    if (bound[a]) bound[find(static_cast<std::uint32_t>(a))] = 1;
  std::map<std::uint32_t, std::vector<std::uint32_t>> clusters;  // root -> members
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t root = find(static_cast<std::uint32_t>(a));
    if (!bound[root]) clusters[root].push_back(active[a]);
  }
  const double look = static_cast<double>(rigid_check_every_) * s_.dt;
  std::vector<std::uint32_t> quiet;  // members of free clusters that move rigidly now
  std::vector<std::pair<std::vector<std::uint32_t>, RigidFit>> to_fly;
  for (auto& [root, members] : clusters) {
    if (members.size() < 2) continue;  // a lone particle touches nothing: maybe_take_off's business
    std::sort(members.begin(), members.end());
    const Vec3 x_ref = p.x[members.front()];
    std::vector<Vec3> x, v, w;
    std::vector<double> m, r;
    bool compact = true;
    for (std::uint32_t i : members) {
      const Vec3 d = s_.box.min_image(p.x[i] - x_ref);
      compact = compact && d.norm() < 0.25 * s_.box.L;  // nearest images are the cluster's own members
      x.push_back(x_ref + d);
      v.push_back(p.v[i]);
      w.push_back(p.w[i]);
      m.push_back(p.mass[i]);
      r.push_back(p.radius[i]);
    }
    if (!compact) continue;
    RigidFit fit = fit_rigid_motion(x, v, w, m, r);
    if (fit.residual >= s_.sleep_speed) continue;
    bool ripe = true;
    for (std::uint32_t i : members) {
      quiet.push_back(i);
      ripe = ripe && rigid_quiet_[i] + look >= s_.quiet_time;
    }
    if (!ripe) continue;
    bool clear = true;  // room to fly: as for a lone take-off, three skins to anything else
    for (std::uint32_t i : members)
      clear = clear && clear_of_obstacles(pop, i, p.x[i], 3.0 * s_.skin, &members) &&
              !near_a_flight(p, p.x[i], p.radius[i], t, 3.0 * s_.skin);
    if (clear) to_fly.emplace_back(members, std::move(fit));
  }
  std::sort(quiet.begin(), quiet.end());
  for (std::uint32_t i : active)
    rigid_quiet_[i] = std::binary_search(quiet.begin(), quiet.end(), i) ? rigid_quiet_[i] + look : 0.0;
  for (auto& [members, fit] : to_fly) {
    const std::uint32_t key = members.front();
    if (ledger.on()) ledger.counters().sleep += fit.kinetic_energy - fit.rigid_kinetic_energy;  // the relative motion
    const Vec3 x_c = s_.box.wrap(fit.x_c);
    RigidFlight f{members, RigidBody(fit, x_c, t, g_vec_)};
    for (std::uint32_t i : members) {
      pop.grid.remove(i);
      p.state[i] = State::flying;
      rigid_of_[i] = key;
      rigid_quiet_[i] = 0.0;
      ledger.clear(i);
    }
    rigid_members_ += static_cast<std::int64_t>(members.size());
    ++stats.rigid_flights;
    rigid_.emplace(key, std::move(f));
    schedule_rigid(pop, key, t);
  }
  if (!to_fly.empty()) pop.prune_active();
}

// As schedule for a body: the bounding sphere about the centre of mass against the packing's top plane, each member
// against its nearest obstacle (a member moves at most (|v_c| + u_orbit) τ + ½ g τ² in τ, with the bound u_orbit of
// RigidBody::max_orbital_speed), the later of the two; then against the other flights.
void Flights::schedule_rigid(const Population& pop, std::uint32_t key, double t) {
  RigidFlight& f = rigid_.at(key);
  const RigidBody& b = f.body;
  const double g = s_.gravity;
  const Vec3 x_c = s_.box.wrap(b.centre(t)), v_c = b.centre_velocity(t);
  const double R = b.bounding_radius();
  const double tau_top = time_to_height(x_c.z(), v_c.z(), pop.packing_top(-1) + R + s_.skin, g);
  double tau_gap = inf;
  f.gap = inf;
  for (std::size_t k = 0; k < f.members.size(); ++k) {
    const std::uint32_t i = f.members[k];
    const Vec3 x = s_.box.wrap(b.member_position(k, t));
    const double gap = gap_to_obstacles(pop, i, x, &f.members);
    f.gap = std::min(f.gap, gap);
    const double free = gap - s_.skin;
    if (free <= 0.0) {
      tau_gap = 0.0;
      continue;
    }
    const double u = v_c.norm() + b.max_orbital_speed(k);
    tau_gap = std::min(tau_gap, 2.0 * free / (u + std::sqrt(u * u + 2.0 * g * free)));
  }
  f.static_wake = t + std::min(std::max(tau_top, tau_gap), time_to_lid(x_c.z(), v_c.z(), s_.lid - R - s_.skin, g));
  schedule_rigid_against_flights(pop.p, f, t);
}

void Flights::schedule_rigid_against_flights(const ParticleStore& p, RigidFlight& f, double t) {
  const std::uint32_t key = f.members.front();
  const FlightReach other = reach_of_flights(p, s_.box.wrap(f.body.centre(t)), f.body.centre_velocity(t),
                                             f.body.bounding_radius(), t, -1, key);
  const double tau = std::min(f.static_wake - t, other.tau);
  f.recheck = other.horizon < tau && other.horizon > 0.0;
  f.wake = t + std::min(tau, other.horizon);
}

// A rigid flight whose wake time has come is rescheduled from where it is now, and flies on while it still has
// the room it took off with (three skins to anything else) and a fresh schedule gives it time: taking off again
// would cost another quiet time of integration, a single flight only one step.
void Flights::rigid_due(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, std::uint32_t key,
                        double t) {
  RigidFlight& f = rigid_.at(key);
  if (f.recheck) {
    schedule_rigid_against_flights(pop.p, f, t);
    if (f.wake > t) return;
  }
  schedule_rigid(pop, key, t);
  if (f.wake > t && (f.recheck || f.gap > 3.0 * s_.skin)) return;
  land_rigid(pop, pass, ledger, stats, key, t);
}

// The members take up the rigid motion at this instant: positions, velocities, spins Ω, and as their last forces
// the ones that keep them on it (m a_rigid, and I_s dΩ/dt), so that the next half kick continues the motion. The
// springs of the contacts between them turn with the body.
void Flights::land_rigid(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, std::uint32_t key,
                         double t) {
  ParticleStore& p = pop.p;
  const RigidFlight f = std::move(rigid_.at(key));
  rigid_.erase(key);
  const RigidBody& b = f.body;
  const Eigen::Matrix3d R = b.orientation(t).toRotationMatrix();
  const Vec3 om = b.omega(t), om_dot = b.omega_dot(t);
  for (std::size_t k = 0; k < f.members.size(); ++k) {
    const std::uint32_t i = f.members[k];
    p.x[i] = s_.box.wrap(b.member_position(k, t));
    p.v[i] = b.member_velocity(k, t);
    p.w[i] = om;
    p.f[i] = p.mass[i] * b.member_acceleration(k, t);
    p.t[i] = om_dot / p.inv_inertia[i];
    ledger.clear(i);
    stats.flight_steps_skipped += (t - b.t0()) / s_.dt;
    p.quiet_time[i] = 0.0;
    rigid_of_[i] = -1;
    rigid_quiet_[i] = 0.0;
    pop.activate(i);
    pop.grid.insert(i, p.x[i]);
    for (std::size_t l = k + 1; l < f.members.size(); ++l) {
      auto it = pass.table().pairs.find(pair_key(i, f.members[l]));
      if (it == pass.table().pairs.end()) continue;
      contact::ContactHistory& h = it->second.history;
      h.sliding_spring = R * h.sliding_spring;
      h.rolling_spring = R * h.rolling_spring;
    }
  }
  rigid_members_ -= static_cast<std::int64_t>(f.members.size());
  pop.lists_stale = true;
}

void Flights::land_all_rigid(Population& pop, ForcePass& pass, EnergyLedger& ledger, RunStats& stats, double t) {
  while (!rigid_.empty()) land_rigid(pop, pass, ledger, stats, rigid_.begin()->first, t);
}

}  // namespace adem::core
