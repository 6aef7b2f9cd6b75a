#include "dem/scene/deposition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/contact/scaling.hpp"
#include "dem/io/atomic_file.hpp"

namespace adem::scene {

using core::State;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

contact::TimeScales min_scales(const contact::TimeScales& a, const contact::TimeScales& b) {
  contact::TimeScales t;
  t.collision = std::min(a.collision, b.collision);
  t.normal = std::min(a.normal, b.normal);
  t.jkr = std::min(a.jkr, b.jkr);
  t.sliding = std::min(a.sliding, b.sliding);
  t.rolling = std::min(a.rolling, b.rolling);
  t.twisting = std::min(a.twisting, b.twisting);
  t.stability_limit = std::min(a.stability_limit, b.stability_limit);
  t.slowest_ringing = std::max(a.slowest_ringing, b.slowest_ringing);
  return t;
}

// Positive root τ of z0 + vz τ - ½ g τ² = z_target, for z0 > z_target (the particle gets there on the way down).
double time_to_height(double z0, double vz, double z_target, double g) {
  const double drop = z0 - z_target;
  if (drop <= 0.0) return 0.0;
  return (vz + std::sqrt(vz * vz + 2.0 * g * drop)) / g;
}

// The speed below which a particle counts as settled: its kinetic energy is a small fraction of the smallest
// energy that would make a contact yield — break the JKR neck (W = 0.9355 F_C δ_C), roll plastically
// (½ k_r ξ_crit²/R = 2 F_C θ_crit² R at a = a0) or slide (F_crit²/(2k_T) at zero load, F_crit = 2μF_C) — for the
// particle–particle and the floor contacts. Such a particle cannot change the contact network by itself.
// Without adhesion these vanish and 1e-3 U0 is used.
double settled_speed(const contact::PairConstants& pp, const contact::PairConstants& pw, const SceneConfig& cfg) {
  double e_min = inf;
  for (const auto* pc : {&pp, &pw}) {
    if (pc->F_C <= 0.0) continue;
    const double W = contact::jkr::hysteresis_energy_ratio() * pc->F_C * pc->delta_C;
    const double k_r = contact::rolling::stiffness(pc->F_C, 1.0);
    const double roll = 0.5 * k_r * pc->xi_crit * pc->xi_crit / pc->R;
    const double F_crit = contact::sliding::critical_force(pc->friction, 0.0, pc->F_C);
    const double slide = F_crit * F_crit / (2.0 * contact::sliding::stiffness(pc->G, pc->a0));
    for (double e : {W, roll, slide})
      if (e > 0.0) e_min = std::min(e_min, e);
  }
  if (!std::isfinite(e_min)) return 1e-3 * cfg.deposition.velocity;
  return std::sqrt(2.0 * cfg.run.sleep_energy_fraction * e_min / cfg.particle.mass());
}

}  // namespace

Deposition::Deposition(const SceneConfig& cfg) : cfg_(cfg) {
  g_ = cfg_.deposition.gravity;
  g_vec_ = Vec3(0.0, 0.0, -g_);
  // The pair constants of the material actually run: E/k with the compensations (docs/parameters.md).
  const contact::Material m = contact::reduce_stiffness(cfg_.material, cfg_.run.stiffness_reduction);
  model_ = m.work_of_adhesion > 0.0 ? cfg_.normal_model() : contact::NormalModel::hertz;
  law_ = contact::make_contact_law(model_, m.work_of_adhesion, cfg_.closed_form_jkr());
  pp_ = contact::make_pair(m, cfg_.particle, cfg_.particle);
  pw_ = contact::make_plane_pair(m, cfg_.particle);
  const auto& d = cfg_.deposition;
  // The fastest impact: a release at U0 falling the whole release height.
  const double v_impact = std::sqrt(d.velocity * d.velocity + 2.0 * g_ * d.release_height);
  ts_ = min_scales(contact::time_scales(pp_, model_, v_impact), contact::time_scales(pw_, model_, v_impact));
  dt_ = cfg_.run.time_step > 0.0 ? cfg_.run.time_step : cfg_.run.time_step_fraction * ts_.shortest();
  if (dt_ > ts_.stability_limit)
    throw InputError(cfg_.run.time_step > 0.0 ? "run.time_step" : "run.time_step_fraction",
                     "gives dt = " + check::format_value(dt_) + " s above the stability limit " +
                         check::format_value(ts_.stability_limit) + " s of this scene (fraction <= " +
                         check::format_value(ts_.stability_limit / ts_.shortest()) + ")");
  L_ = d.box_length;
  const double r = cfg_.particle.radius;
  range_ = std::visit([&](const auto& law) { return law.range(pp_); }, law_);
  range_ = std::max(range_, std::visit([&](const auto& law) { return law.range(pw_); }, law_));
  skin_ = cfg_.run.skin * r;
  cutoff_ = 2.0 * r + range_ + skin_;
  sleep_v_ = cfg_.run.sleep_velocity > 0.0 ? cfg_.run.sleep_velocity : settled_speed(pp_, pw_, cfg_);
  sleep_time_ = cfg_.run.sleep_time > 0.0 ? cfg_.run.sleep_time : cfg_.run.sleep_periods * ts_.slowest_ringing;
  const double weight = cfg_.particle.mass() * g_;
  wake_force_ = cfg_.run.wake_force_fraction * std::max(pp_.F_C, weight);

  const auto n = static_cast<std::size_t>(d.count);
  p_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p_.radius[i] = r;
    p_.mass[i] = cfg_.particle.mass();
    p_.inv_mass[i] = 1.0 / cfg_.particle.mass();
    p_.inv_inertia[i] = 1.0 / cfg_.particle.moment_of_inertia();
  }
  contacts_.floor.assign(n, core::ContactRecord{});
  contact_count_.assign(n, 0);
  kick_ahead_.assign(n, Vec3::Zero());
  rigid_of_.assign(n, -1);
  rigid_quiet_.assign(n, 0.0);
  wake_x_.assign(n, Vec3::Zero());
  woken_.assign(n, 0);
  local_.assign(n, 0);
  // Free clusters are looked for 8 times per sleep time (the rigid motion must hold at every look).
  rigid_check_every_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(sleep_time_ / (8.0 * dt_)));
  energy_on_ = cfg_.run.energy_budget;
  if (energy_on_) damping_.assign(n, DampingLoad{});
  rng_.seed(static_cast<std::uint64_t>(cfg_.run.seed));
  next_release_time_ = 0.0;
}

// ---------------------------------------------------------------------------------------------------------------
// Protocol

bool Deposition::quiescent() const {
  if (!flying_.empty() || !rigid_.empty()) return false;
  if (active_.empty()) return true;
  return !cfg_.run.sleep && quiet_all_ >= sleep_time_;
}

double Deposition::packing_top(std::int64_t except) const {
  double top = top_sleeping_;
  for (std::uint32_t i : active_)
    if (static_cast<std::int64_t>(i) != except) top = std::max(top, p_.x[i].z() + p_.radius[i]);
  return top;
}

void Deposition::rebuild_all() {
  active_.clear();
  flying_.clear();
  top_sleeping_ = 0.0;
  for (std::uint32_t i = 0; i < p_.size(); ++i) {
    if (p_.state[i] == State::active) active_.push_back(i);
    if (p_.state[i] == State::flying && rigid_of_[i] < 0) flying_.push_back(i);
    if (p_.state[i] == State::sleeping) top_sleeping_ = std::max(top_sleeping_, p_.x[i].z() + p_.radius[i]);
  }
  const double top = packing_top(-1);
  grid_.reset(L_, L_, top + 2.0 * cutoff_, cutoff_, p_.size());
  for (std::uint32_t i = 0; i < p_.size(); ++i)
    if (p_.state[i] == State::active || p_.state[i] == State::sleeping) grid_.insert(i, p_.x[i]);
  build_lists();
}

// A release at random (x, y) at height max(H, z_top + 2 r_p), at least a skin away from every particle,
// including those still in flight (up to 100 draws of (x, y); then above the highest of them).
void Deposition::release_next() {
  const auto i = static_cast<std::uint32_t>(next_release_++);
  std::uniform_real_distribution<double> u(0.0, L_);
  const double r = p_.radius[i];
  const double z = std::max(cfg_.deposition.release_height, packing_top(-1) + 2.0 * r);
  auto clear_of_others = [&](const Vec3& x) {
    for (std::uint32_t k = 0; k < p_.size(); ++k) {
      if (k == i || p_.state[k] == State::pending) continue;
      const Vec3 xk = p_.state[k] == State::flying ? flight_position(k, time_) : p_.x[k];
      const double D = r + p_.radius[k] + skin_;
      if (min_image(xk - x).squaredNorm() < D * D) return false;
    }
    return true;
  };
  Vec3 x(u(rng_), u(rng_), z);
  for (int attempt = 1; attempt < 100 && !clear_of_others(x); ++attempt) x = Vec3(u(rng_), u(rng_), z);
  if (!clear_of_others(x)) {
    double top = z;
    for (std::uint32_t k : flying_) top = std::max(top, flight_position(k, time_).z() + p_.radius[k] + r + skin_);
    for (const auto& [key, f] : rigid_)
      top = std::max(top, f.body.centre(time_).z() + f.body.bounding_radius() + r + skin_);
    x.z() = top;
  }
  p_.x[i] = x;
  p_.v[i] = Vec3(0.0, 0.0, -cfg_.deposition.velocity);
  p_.w[i] = Vec3::Zero();
  p_.f[i] = p_.mass[i] * g_vec_;
  p_.t[i] = Vec3::Zero();
  clear_damping(i);
  // The release injects ½m·U0² + m·g·z (the energy budget's reference).
  if (energy_on_) energy_.injected += p_.mass[i] * (0.5 * p_.v[i].squaredNorm() + g_ * x.z());
  p_.quiet_time[i] = 0.0;
  if (cfg_.run.analytic_flight) {
    start_flight(i);
  } else {
    p_.state[i] = State::active;
    active_.push_back(i);
    grid_.insert(i, p_.x[i]);
    lists_dirty_ = true;
  }
  quiet_all_ = 0.0;
}

void Deposition::start_flight(std::uint32_t i) {
  if (grid_.contains(i)) grid_.remove(i);
  if (p_.state[i] == State::active) {
    active_.erase(std::find(active_.begin(), active_.end(), i));
    lists_dirty_ = true;
  }
  p_.state[i] = State::flying;
  p_.flight_x0[i] = p_.x[i];
  p_.flight_v0[i] = p_.v[i];
  p_.flight_t0[i] = time_;
  flying_.push_back(i);
  schedule_flight(i);
}

// The time at which a flight must be integrated again: when the particle could first come within contact + skin
// of anything. A vertical flight (a release) is checked exactly against the particles in its column; any other
// flight against the packing's top plane (exact while above it) and against the gap to its nearest obstacle
// (conservative advancement: the particle cannot move farther than |v|τ + ½gτ² in τ). Either bound is safe, so
// the later one is used. Obstacles move less than skin/2 between list builds, and every list build reschedules.
void Deposition::schedule_flight(std::uint32_t i) {
  const Vec3 x = flight_position(i, time_), v = flight_velocity(i, time_);
  const double ri = p_.radius[i];
  double tau = 0.0;
  if (v.x() == 0.0 && v.y() == 0.0 && v.z() <= 0.0) {
    // Falling straight down: it enters the reach (radius D) of column obstacle k at height z_k + sqrt(D² - ρ²);
    // obstacles it has already passed are behind it.
    double z_hit = ri + skin_;  // the floor
    grid_.for_each_in_column(x, [&](std::uint32_t k) {
      if (k == i) return;
      const Vec3 d = min_image(p_.x[k] - x);
      const double D = ri + p_.radius[k] + skin_;
      const double rho2 = d.x() * d.x() + d.y() * d.y();
      if (rho2 >= D * D) return;
      const double h = std::sqrt(D * D - rho2);
      if (x.z() >= p_.x[k].z() + h) z_hit = std::max(z_hit, p_.x[k].z() + h);
      else if (x.z() > p_.x[k].z() - h) z_hit = x.z();  // within reach now
    });
    tau = time_to_height(x.z(), v.z(), z_hit, g_);
  } else {
    const double tau_top = time_to_height(x.z(), v.z(), packing_top(i) + ri + skin_, g_);
    const double free = gap_to_obstacles(i, x) - skin_;
    double tau_gap = 0.0;
    if (free > 0.0) {
      const double u = v.norm();
      tau_gap = 2.0 * free / (u + std::sqrt(u * u + 2.0 * g_ * free));  // u τ + ½ g τ² = free
    }
    tau = std::max(tau_top, tau_gap);
  }
  p_.flight_static_wake[i] = time_ + tau;
  schedule_against_flights(i);
}

// The other flights' part of the schedule alone (when a periodic-image horizon has come): the packing and floor
// part stays valid until the next list build, which reschedules everything.
void Deposition::schedule_against_flights(std::uint32_t i) {
  const FlightReach other = reach_of_flights(flight_position(i, time_), flight_velocity(i, time_), p_.radius[i], i, -1);
  const double tau = std::min(p_.flight_static_wake[i] - time_, other.tau);
  p_.flight_recheck[i] = other.horizon < tau && other.horizon > 0.0;
  p_.flight_wake[i] = time_ + std::min(tau, other.horizon);
}

// Other flights (flight_reach.hpp): the earliest reach over every other flight, single or rigid (a rigid flight
// counts as its bounding sphere about its centre of mass, which is on a parabola too), and the nearest
// periodic-image horizon.
FlightReach Deposition::reach_of_flights(const Vec3& x, const Vec3& v, double r, std::int64_t self_single,
                                         std::int64_t self_rigid) const {
  FlightReach out;
  auto against = [&](const Vec3& xk, const Vec3& vk, double rk, bool rotating) {
    const FlightReach k = reach_between(min_image(xk - x), vk - v, r + rk + skin_, L_, rotating);
    out.tau = std::min(out.tau, k.tau);
    out.horizon = std::min(out.horizon, k.horizon);
  };
  const bool self_rotating = self_rigid >= 0;
  for (std::uint32_t k : flying_)
    if (static_cast<std::int64_t>(k) != self_single)
      against(flight_position(k, time_), flight_velocity(k, time_), p_.radius[k], self_rotating);
  for (const auto& [key, f] : rigid_)
    if (static_cast<std::int64_t>(key) != self_rigid)
      against(wrap(f.body.centre(time_)), f.body.centre_velocity(time_), f.body.bounding_radius(), true);
  return out;
}

// A flight whose wake time has come: land it, unless only the periodic-image horizon was due and the other flights,
// checked again, leave it time.
void Deposition::flight_due(std::uint32_t i) {
  if (p_.flight_recheck[i]) {
    schedule_against_flights(i);
    if (p_.flight_wake[i] > time_) return;
  }
  land(i);
}

// Distance from a sphere of radius r_i at x to the surface of the nearest particle or the floor (a lower bound
// when nothing lies within the searched block of cells).
double Deposition::gap_to_obstacles(std::uint32_t i, const Vec3& x, const std::vector<std::uint32_t>* exclude) const {
  const double ri = p_.radius[i];
  constexpr int k = 2;
  double gap = std::max(0.0, k * grid_.min_cell() - ri - cfg_.particle.radius);
  gap = std::min(gap, x.z() - ri);
  grid_.for_each_within(x, k, [&](std::uint32_t j) {
    if (j == i) return;
    if (exclude && std::binary_search(exclude->begin(), exclude->end(), j)) return;
    gap = std::min(gap, min_image(p_.x[j] - x).norm() - ri - p_.radius[j]);
  });
  return gap;
}

// The index of member i in its rigid flight.
namespace {
std::size_t member_slot(const std::vector<std::uint32_t>& members, std::uint32_t i) {
  return static_cast<std::size_t>(std::lower_bound(members.begin(), members.end(), i) - members.begin());
}
}  // namespace

Vec3 Deposition::flight_position(std::uint32_t i, double t) const {
  if (rigid_of_[i] >= 0) {
    const RigidFlight& f = rigid_.at(static_cast<std::uint32_t>(rigid_of_[i]));
    return wrap(f.body.member_position(member_slot(f.members, i), t));
  }
  const double tau = t - p_.flight_t0[i];
  Vec3 x = p_.flight_x0[i] + p_.flight_v0[i] * tau + 0.5 * tau * tau * g_vec_;
  x.x() -= L_ * std::floor(x.x() / L_);
  x.y() -= L_ * std::floor(x.y() / L_);
  return x;
}

Vec3 Deposition::flight_velocity(std::uint32_t i, double t) const {
  if (rigid_of_[i] >= 0) {
    const RigidFlight& f = rigid_.at(static_cast<std::uint32_t>(rigid_of_[i]));
    return f.body.member_velocity(member_slot(f.members, i), t);
  }
  return p_.flight_v0[i] + (t - p_.flight_t0[i]) * g_vec_;
}

Vec3 Deposition::flight_spin(std::uint32_t i, double t) const {
  if (rigid_of_[i] >= 0) return rigid_.at(static_cast<std::uint32_t>(rigid_of_[i])).body.omega(t);
  return p_.w[i];
}

void Deposition::land(std::uint32_t i) {
  p_.x[i] = flight_position(i, time_);
  p_.v[i] = flight_velocity(i, time_);
  p_.f[i] = p_.mass[i] * g_vec_;  // nothing touches it yet
  p_.t[i] = Vec3::Zero();
  clear_damping(i);
  stats_.flight_steps_skipped += (time_ - p_.flight_t0[i]) / dt_;
  p_.state[i] = State::active;
  p_.quiet_time[i] = 0.0;
  flying_.erase(std::find(flying_.begin(), flying_.end(), i));
  active_.push_back(i);
  grid_.insert(i, p_.x[i]);
  lists_dirty_ = true;
}

// An active particle that touches nothing and has room to move (more than three skins to its nearest obstacle)
// flies analytically.
void Deposition::maybe_take_off(std::uint32_t i) {
  if (!cfg_.run.analytic_flight || contact_count_[i] != 0) return;
  if (gap_to_obstacles(i, p_.x[i]) <= 3.0 * skin_) return;
  start_flight(i);
}

// ---------------------------------------------------------------------------------------------------------------
// Rigid flights: a bound cluster in free flight (a dimer knocked off a weakly adhesive packing, two rebounds that
// met and stuck) is integrated step by step for as long as it flies — at Ad ~ 1e-3 for milliseconds, millions of
// steps, while nothing else moves. Once its members touch only each other, nothing else is within three skins,
// and their motion relative to the best rigid motion has stayed below the sleep speed for the sleep time (checked
// 8 times per sleep time), it flies as one rigid body (dem/core/rigid_body.hpp) until its bounding sphere could
// reach anything, by the rules of single flights. The relative motion it gives up is at most what a sleeper gives
// up (booked as such in the energy budget); the rigid motion itself is exact under gravity alone.

void Deposition::try_rigid_flights() {
  if (lists_dirty_) return;  // the pair list is stale (a sleep, wake or take-off this step): look next time
  const std::size_t n = active_.size();
  if (n < 2) {
    for (std::uint32_t i : active_) rigid_quiet_[i] = 0.0;
    return;
  }
  for (std::size_t a = 0; a < n; ++a) local_[active_[a]] = static_cast<std::uint32_t>(a);
  std::vector<std::uint32_t> parent(n);
  for (std::size_t a = 0; a < n; ++a) parent[a] = static_cast<std::uint32_t>(a);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<char> bound(n, 0);  // touches, or is within reach of, something outside its cluster
  for (const PairEntry& e : pairs_) {
    const std::uint32_t a = local_[e.i];
    if (p_.state[e.j] != State::active) {
      bound[a] = 1;  // a sleeper within reach
      continue;
    }
    if (e.rec && e.rec->history.in_contact) parent[find(a)] = find(local_[e.j]);
  }
  for (const PairEntry& e : pairs_)
    if (p_.state[e.j] == State::active && find(local_[e.i]) != find(local_[e.j]))
      bound[local_[e.i]] = bound[local_[e.j]] = 1;  // another body within reach
  const double floor_clear = range_ + 3.0 * skin_;
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t i = active_[a];
    if (contacts_.floor[i].history.in_contact || p_.x[i].z() - p_.radius[i] < floor_clear) bound[a] = 1;
  }
  for (std::size_t a = 0; a < n; ++a)
    if (bound[a]) bound[find(static_cast<std::uint32_t>(a))] = 1;
  std::map<std::uint32_t, std::vector<std::uint32_t>> clusters;  // root -> members
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t root = find(static_cast<std::uint32_t>(a));
    if (!bound[root]) clusters[root].push_back(active_[a]);
  }
  std::vector<std::uint32_t> quiet;  // members of free clusters that move rigidly now
  std::vector<std::pair<std::vector<std::uint32_t>, core::RigidFit>> to_fly;
  for (auto& [root, members] : clusters) {
    if (members.size() < 2) continue;  // a lone particle touches nothing: maybe_take_off's business
    std::sort(members.begin(), members.end());
    const Vec3 x_ref = p_.x[members.front()];
    std::vector<Vec3> x, v, w;
    std::vector<double> m, r;
    bool compact = true;
    for (std::uint32_t i : members) {
      const Vec3 d = min_image(p_.x[i] - x_ref);
      compact = compact && d.norm() < 0.25 * L_;  // nearest images are the cluster's own members
      x.push_back(x_ref + d);
      v.push_back(p_.v[i]);
      w.push_back(p_.w[i]);
      m.push_back(p_.mass[i]);
      r.push_back(p_.radius[i]);
    }
    if (!compact) continue;
    core::RigidFit fit = core::fit_rigid_motion(x, v, w, m, r);
    if (fit.residual >= sleep_v_) continue;
    bool ripe = true;
    for (std::uint32_t i : members) {
      quiet.push_back(i);
      ripe = ripe && rigid_quiet_[i] + static_cast<double>(rigid_check_every_) * dt_ >= sleep_time_;
    }
    if (!ripe) continue;
    bool clear = true;  // room to fly: as for a lone take-off, three skins to anything else
    for (std::uint32_t i : members) clear = clear && gap_to_obstacles(i, p_.x[i], &members) > 3.0 * skin_;
    if (clear) to_fly.emplace_back(members, std::move(fit));
  }
  std::sort(quiet.begin(), quiet.end());
  for (std::uint32_t i : active_)
    rigid_quiet_[i] = std::binary_search(quiet.begin(), quiet.end(), i)
                          ? rigid_quiet_[i] + static_cast<double>(rigid_check_every_) * dt_
                          : 0.0;
  for (auto& [members, fit] : to_fly) {
    const std::uint32_t key = members.front();
    if (energy_on_) energy_.sleep += fit.kinetic_energy - fit.rigid_kinetic_energy;  // the relative motion
    const Vec3 x_c = wrap(fit.x_c);
    RigidFlight f{members, core::RigidBody(fit, x_c, time_, g_vec_)};
    for (std::uint32_t i : members) {
      grid_.remove(i);
      p_.state[i] = State::flying;
      rigid_of_[i] = key;
      rigid_quiet_[i] = 0.0;
      clear_damping(i);
    }
    rigid_members_ += static_cast<std::int64_t>(members.size());
    ++stats_.rigid_flights;
    rigid_.emplace(key, std::move(f));
    schedule_rigid_flight(key);
  }
  if (!to_fly.empty()) {
    std::erase_if(active_, [&](std::uint32_t i) { return p_.state[i] != State::active; });
    lists_dirty_ = true;
  }
}

// As schedule_flight for a body: the bounding sphere about the centre of mass against the packing's top plane,
// each member against its nearest obstacle (a member moves at most (|v_c| + u_orbit) τ + ½ g τ² in τ, with the
// bound u_orbit of RigidBody::max_orbital_speed), the later of the two; then against the other flights.
void Deposition::schedule_rigid_flight(std::uint32_t key) {
  RigidFlight& f = rigid_.at(key);
  const core::RigidBody& b = f.body;
  const Vec3 x_c = wrap(b.centre(time_)), v_c = b.centre_velocity(time_);
  const double R = b.bounding_radius();
  const double tau_top = time_to_height(x_c.z(), v_c.z(), packing_top(-1) + R + skin_, g_);
  double tau_gap = inf;
  f.gap = inf;
  for (std::size_t k = 0; k < f.members.size(); ++k) {
    const std::uint32_t i = f.members[k];
    const Vec3 x = wrap(b.member_position(k, time_));
    const double gap = gap_to_obstacles(i, x, &f.members);
    f.gap = std::min(f.gap, gap);
    const double free = gap - skin_;
    if (free <= 0.0) {
      tau_gap = 0.0;
      continue;
    }
    const double u = v_c.norm() + b.max_orbital_speed(k);
    tau_gap = std::min(tau_gap, 2.0 * free / (u + std::sqrt(u * u + 2.0 * g_ * free)));
  }
  f.static_wake = time_ + std::max(tau_top, tau_gap);
  schedule_rigid_against_flights(f);
}

// The other flights' part of the schedule alone (a periodic-image horizon has come): the packing and floor part
// stays valid until the next list build, which reschedules everything.
void Deposition::schedule_rigid_against_flights(RigidFlight& f) {
  const std::uint32_t key = f.members.front();
  const FlightReach other =
      reach_of_flights(wrap(f.body.centre(time_)), f.body.centre_velocity(time_), f.body.bounding_radius(), -1, key);
  const double tau = std::min(f.static_wake - time_, other.tau);
  f.recheck = other.horizon < tau && other.horizon > 0.0;
  f.wake = time_ + std::min(tau, other.horizon);
}

// A rigid flight whose wake time has come is rescheduled from where it is now, and flies on while it still has
// the room it took off with (three skins to anything else) and a fresh schedule gives it time: taking off again
// would cost another sleep time of integration, a single flight only one step.
void Deposition::rigid_due(std::uint32_t key) {
  RigidFlight& f = rigid_.at(key);
  if (f.recheck) {
    schedule_rigid_against_flights(f);
    if (f.wake > time_) return;
  }
  schedule_rigid_flight(key);
  if (f.wake > time_ && (f.recheck || f.gap > 3.0 * skin_)) return;
  land_rigid_flight(key);
}

// The members take up the rigid motion at this instant: positions, velocities, spins Ω, and as their last forces
// the ones that keep them on it (m a_rigid, and I_s dΩ/dt), so that the next half kick continues the motion. The
// springs of the contacts between them turn with the body.
void Deposition::land_rigid_flight(std::uint32_t key) {
  const RigidFlight f = std::move(rigid_.at(key));
  rigid_.erase(key);
  const core::RigidBody& b = f.body;
  const Eigen::Matrix3d R = b.orientation(time_).toRotationMatrix();
  const Vec3 om = b.omega(time_), om_dot = b.omega_dot(time_);
  for (std::size_t k = 0; k < f.members.size(); ++k) {
    const std::uint32_t i = f.members[k];
    p_.x[i] = wrap(b.member_position(k, time_));
    p_.v[i] = b.member_velocity(k, time_);
    p_.w[i] = om;
    p_.f[i] = p_.mass[i] * b.member_acceleration(k, time_);
    p_.t[i] = om_dot / p_.inv_inertia[i];
    clear_damping(i);
    stats_.flight_steps_skipped += (time_ - b.t0()) / dt_;
    p_.state[i] = State::active;
    p_.quiet_time[i] = 0.0;
    rigid_of_[i] = -1;
    rigid_quiet_[i] = 0.0;
    active_.push_back(i);
    grid_.insert(i, p_.x[i]);
    for (std::size_t l = k + 1; l < f.members.size(); ++l) {
      auto it = contacts_.pairs.find(core::pair_key(i, f.members[l]));
      if (it == contacts_.pairs.end()) continue;
      contact::ContactHistory& h = it->second.history;
      h.sliding_spring = R * h.sliding_spring;
      h.rolling_spring = R * h.rolling_spring;
    }
  }
  rigid_members_ -= static_cast<std::int64_t>(f.members.size());
  lists_dirty_ = true;
}

void Deposition::land_all_rigid_flights() {
  while (!rigid_.empty()) land_rigid_flight(rigid_.begin()->first);
}

bool Deposition::run(const std::function<void(const Progress&)>& progress,
                     const std::function<void(const Deposition&)>& checkpoint) {
  using clock = std::chrono::steady_clock;
  const auto wall0 = clock::now();
  auto last_checkpoint = wall0, last_progress = wall0;
  const auto N = cfg_.deposition.count;
  const bool stream = cfg_.release_mode() == ReleaseMode::stream;
  auto seconds_since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };

  // A release boundary: checkpoint if due, then rebuild the derived state canonically, then release.
  auto release = [&] {
    land_all_rigid_flights();  // (stream mode; sequential releases wait for every flight to end)
    if (checkpoint && cfg_.run.checkpoint_interval > 0.0 &&
        seconds_since(last_checkpoint) >= cfg_.run.checkpoint_interval) {
      checkpoint(*this);
      last_checkpoint = clock::now();
    }
    rebuild_all();
    release_next();
  };

  rebuild_all();
  converged_ = false;
  while (true) {
    if (stream) {
      while (next_release_ < N && next_release_time_ <= time_ + 0.5 * dt_) {
        release();
        next_release_time_ = static_cast<double>(next_release_) * cfg_.deposition.release_period;
      }
      if (next_release_ >= N && quiescent()) {
        converged_ = true;
        break;
      }
    } else if (quiescent()) {
      if (next_release_ >= N) {
        converged_ = true;
        break;
      }
      release();
    }
    if (time_ > cfg_.run.max_time || time_ > stop_time_) break;

    if (active_.empty()) {
      // Nothing to integrate: jump to the next event (the end of a flight, or the next release).
      double t_next = stream && next_release_ < N ? next_release_time_ : inf;
      for (std::uint32_t i : flying_) t_next = std::min(t_next, p_.flight_wake[i]);
      for (const auto& [key, f] : rigid_) t_next = std::min(t_next, f.wake);
      if (std::isfinite(t_next) && t_next > time_) {
        stats_.time_jumps += static_cast<std::int64_t>((t_next - time_) / dt_);
        stats_.time_jumped += t_next - time_;
        stats_.sleeping_steps_skipped +=
            static_cast<double>(next_release_ - static_cast<std::int64_t>(flying_.size()) - rigid_members_) *
            (t_next - time_) / dt_;
        time_ = t_next;
      }
      if (!std::isfinite(t_next) && flying_.empty() && rigid_.empty())
        throw NumericalError("internal: nothing active, in flight or due for release at t = " +
                             check::format_value(time_) + " s");
      std::vector<std::uint32_t> due;
      for (std::uint32_t i : flying_)
        if (p_.flight_wake[i] <= time_) due.push_back(i);
      std::sort(due.begin(), due.end());
      for (std::uint32_t i : due) flight_due(i);
      std::vector<std::uint32_t> due_rigid;
      for (const auto& [key, f] : rigid_)
        if (f.wake <= time_) due_rigid.push_back(key);
      for (std::uint32_t key : due_rigid) rigid_due(key);
      if (active_.empty()) continue;
    }
    step();

    if (progress && seconds_since(last_progress) >= 0.5) {
      last_progress = clock::now();
      progress({next_release_, N, time_, static_cast<std::int64_t>(active_.size()),
                static_cast<std::int64_t>(p_.size()) - static_cast<std::int64_t>(active_.size() + flying_.size()) -
                    rigid_members_ - (N - next_release_)});
    }
  }
  if (!converged_) land_all_rigid_flights();  // (at max_time: the outputs read the particles' state)
  return converged_;
}

// ---------------------------------------------------------------------------------------------------------------
// Dynamics

void Deposition::build_lists() {
  std::sort(active_.begin(), active_.end());
  pairs_.clear();
  for (std::uint32_t i : active_) grid_.move(i, p_.x[i]);
  for (std::uint32_t i : active_) {
    const Vec3 xi = p_.x[i];
    grid_.for_each_near(xi, [&](std::uint32_t j) {
      if (j == i) return;
      const State sj = p_.state[j];
      if (sj == State::active && j < i) return;  // the pair is listed from j's side
      const double c = p_.radius[i] + p_.radius[j] + range_ + skin_;
      if (min_image(p_.x[j] - xi).squaredNorm() >= c * c) return;
      auto it = contacts_.pairs.find(core::pair_key(i, j));
      pairs_.push_back({i, j, it == contacts_.pairs.end() ? nullptr : &it->second});
    });
    p_.x_at_build[i] = xi;
  }
  // Flights were scheduled against the obstacles where they are now; they may move by skin/2 until the next build.
  for (std::uint32_t i : flying_) schedule_flight(i);
  for (auto& [key, f] : rigid_) schedule_rigid_flight(key);
  lists_dirty_ = false;
  ++stats_.list_builds;
}

int WakeStats::bin_of(double d) {
  int k = 0;
  for (double edge = 1e-6; k < bins - 1 && d >= edge; edge *= 10.0) ++k;
  return k;
}

void Deposition::wake(std::uint32_t i, WakeCause why) {
  if (p_.state[i] != State::sleeping) return;
  switch (why) {
    case WakeCause::made: ++wake_stats_.by_contact_made; break;
    case WakeCause::broken: ++wake_stats_.by_contact_broken; break;
    case WakeCause::force: ++wake_stats_.by_force; break;
  }
  wake_x_[i] = p_.x[i];
  woken_[i] = 1;
  p_.state[i] = State::active;
  p_.quiet_time[i] = 0.0;
  p_.f[i] = p_.mass[i] * g_vec_;  // recomputed at the next force evaluation; v = 0 so the half kick is harmless
  p_.t[i] = Vec3::Zero();
  clear_damping(i);
  active_.push_back(i);
  lists_dirty_ = true;
  ++stats_.wake_ups;
}

void Deposition::compute_forces() {
  const double half_dt = 0.5 * dt_;
  for (std::uint32_t i : active_) {
    kick_ahead_[i] = p_.f[i] * (half_dt * p_.inv_mass[i]);  // the last forces (a sleeping j does not move: zero below)
    p_.f[i] = p_.mass[i] * g_vec_;
    p_.t[i] = Vec3::Zero();
    contact_count_[i] = 0;
    clear_damping(i);
  }
  // Energy bookkeeping of one evaluation (energy.hpp): the limits' and the make/break jumps go to the counters
  // at once; the dashpot parts of the force go to the particles, whose kicks realise their work.
  auto book_break = [&](const contact::ContactEnergy& b) {
    energy_.jkr_hysteresis += b.normal;
    energy_.sliding_break += b.sliding;
    energy_.rolling_break += b.rolling;
    energy_.twisting_break += b.twisting;
  };
  auto book_limits = [&](const auto& law, const contact::PairConstants& pc, const contact::Kinematics& k,
                         const contact::ContactHistory& before, const contact::ContactHistory& after,
                         const contact::ContactForces& cf) {
    // At a make the springs start from zero (before = empty history): the losses below are then those of their
    // first step, nonzero when the contact slips at once (an oblique impact whose dashpot exceeds F_crit).
    if (cf.made) energy_.jkr_hysteresis += law.make_loss(pc, k, cf.elastic_normal_force, dt_);
    const contact::SpringLosses sl = law.spring_losses(pc, k, before, after, cf, dt_);
    energy_.sliding_stiffening += sl.stiffening.sliding;
    energy_.rolling_stiffening += sl.stiffening.rolling;
    energy_.twisting_stiffening += sl.stiffening.twisting;
    energy_.sliding_slip += sl.limit.sliding;
    energy_.rolling_plastic += sl.limit.rolling;
    energy_.twisting_slip += sl.limit.twisting;
  };
  const double max_overlap = cfg_.run.max_overlap * cfg_.particle.radius;
  std::visit(
      [&](const auto& law) {
        for (PairEntry& e : pairs_) {
          const std::uint32_t i = e.i, j = e.j;
          ++stats_.pair_checks;
          const Vec3 d = min_image(p_.x[j] - p_.x[i]);
          const double dist2 = d.squaredNorm();
          const double touch = p_.radius[i] + p_.radius[j];
          if (!e.rec && dist2 >= touch * touch) continue;  // apart and no neck: nothing to evaluate
          const double dist = std::sqrt(dist2);
          const bool j_active = p_.state[j] == State::active;
          contact::Kinematics k =
              contact::sphere_sphere(d, dist, p_.v[i], p_.v[j], p_.w[i], p_.w[j], p_.radius[i], p_.radius[j]);
          contact::add_predicted_rate(k, kick_ahead_[i], j_active ? kick_ahead_[j] : Vec3::Zero());
          if (k.delta > max_overlap)
            // What tells a missed contact (no record: the pair was not evaluated while it closed) from a collision
            // too fast for the model (a record, and an approach rate of tens of m/s): both are in the message.
            throw NumericalError("overlap " + check::format_value(k.delta / cfg_.particle.radius) +
                                 " r_p between particles " + std::to_string(i) + " and " + std::to_string(j) +
                                 " at t = " + check::format_value(time_) + " s (step " +
                                 std::to_string(stats_.steps) + "; approach rate " +
                                 check::format_value(k.delta_rate) + " m/s, " +
                                 (e.rec ? "in contact before this step" : "not in contact before this step") +
                                 ", j " + (j_active ? "active" : "asleep") +
                                 "): the run blew up or dt is too large");
          // The table keeps a pair's history as seen from its smaller index (contacts() reads it so). A pair is
          // listed from its larger index when that one is active and the smaller one sleeps (build_lists), and the
          // evaluation then sees the history from the other side.
          const bool mirrored = i > j;
          auto as_seen = [mirrored](const contact::ContactHistory& hh) {
            return mirrored ? contact::seen_from_other_side(hh) : hh;
          };
          contact::ContactHistory h = e.rec ? as_seen(e.rec->history) : contact::ContactHistory{};
          const contact::ContactForces cf = law.evaluate(pp_, k, h, dt_);
          ++stats_.contact_evaluations;
          if (!cf.in_contact) {
            if (e.rec) {  // broken
              if (energy_on_) book_break(law.break_loss(pp_, k, as_seen(e.rec->history), dt_));
              contacts_.pairs.erase(core::pair_key(i, j));
              e.rec = nullptr;
              p_.quiet_time[i] = 0.0;
              if (j_active) p_.quiet_time[j] = 0.0; else to_wake_.push_back({j, WakeCause::broken});
            }
            continue;
          }
          if (!e.rec) e.rec = &contacts_.pairs[core::pair_key(i, j)];
          if (energy_on_) book_limits(law, pp_, k, as_seen(e.rec->history), h, cf);  // (before it is overwritten)
          e.rec->history = as_seen(h);
          ++contact_count_[i];
          p_.f[i] += cf.force_i;
          p_.t[i] += cf.torque_i;
          if (energy_on_) {
            // Dashpot parts, assembled as in the composite: force -F_nd·n + F_sd on i (j: the opposite), torques
            // l·n × F_sd on both, the rolling and twisting couples +M on i and -M on j. A sleeping j does not move.
            const Vec3 fn = -cf.normal_damping_force * k.n;
            const Vec3 nxFs = k.n.cross(cf.sliding_damping_force);
            const Vec3 mt = cf.twisting_damping_moment * k.n;
            DampingLoad& di = damping_[i];
            di.normal_force += fn;
            di.sliding_force += cf.sliding_damping_force;
            di.sliding_torque += k.lever_i * nxFs;
            di.rolling_torque += cf.rolling_damping_torque;
            di.twisting_torque += mt;
            if (j_active) {
              DampingLoad& dj = damping_[j];
              dj.normal_force -= fn;
              dj.sliding_force -= cf.sliding_damping_force;
              dj.sliding_torque += k.lever_j * nxFs;
              dj.rolling_torque -= cf.rolling_damping_torque;
              dj.twisting_torque -= mt;
            }
          }
          if (j_active) {
            ++contact_count_[j];
            p_.f[j] -= cf.force_i;
            p_.t[j] += cf.torque_j;
            if (cf.made) p_.quiet_time[i] = p_.quiet_time[j] = 0.0;
          } else if (cf.made) {
            p_.quiet_time[i] = 0.0;
            to_wake_.push_back({j, WakeCause::made});
          } else if (e.rec->ref_epoch != p_.sleep_epoch[j]) {
            e.rec->ref_epoch = p_.sleep_epoch[j];
            e.rec->force_ref = cf.force_i;
          } else if ((cf.force_i - e.rec->force_ref).squaredNorm() > wake_force_ * wake_force_) {
            to_wake_.push_back({j, WakeCause::force});
          }
        }
        const Vec3 up = Vec3::UnitZ();
        for (std::uint32_t i : active_) {
          core::ContactRecord& rec = contacts_.floor[i];
          const double r = p_.radius[i];
          if (!rec.history.in_contact && p_.x[i].z() >= r) continue;
          contact::Kinematics k = contact::sphere_plane(p_.x[i].z(), up, p_.v[i], p_.w[i], r);
          contact::add_predicted_rate(k, kick_ahead_[i], Vec3::Zero());
          if (k.delta > max_overlap)
            throw NumericalError("overlap " + check::format_value(k.delta / r) + " r_p between particle " +
                                 std::to_string(i) + " and the floor at t = " + check::format_value(time_) +
                                 " s: the run blew up or dt is too large");
          const bool was = rec.history.in_contact;
          const contact::ContactHistory before = energy_on_ ? rec.history : contact::ContactHistory{};
          const contact::ContactForces cf = law.evaluate(pw_, k, rec.history, dt_);
          ++stats_.contact_evaluations;
          if (cf.in_contact != was) p_.quiet_time[i] = 0.0;
          if (!cf.in_contact) {
            if (was && energy_on_) book_break(law.break_loss(pw_, k, before, dt_));
            continue;
          }
          ++contact_count_[i];
          p_.f[i] += cf.force_i;
          p_.t[i] += cf.torque_i;
          if (energy_on_) {
            book_limits(law, pw_, k, before, rec.history, cf);
            DampingLoad& di = damping_[i];
            di.normal_force -= cf.normal_damping_force * k.n;
            di.sliding_force += cf.sliding_damping_force;
            di.sliding_torque += k.lever_i * k.n.cross(cf.sliding_damping_force);
            di.rolling_torque += cf.rolling_damping_torque;
            di.twisting_torque += cf.twisting_damping_moment * k.n;
          }
        }
      },
      law_);
}

void Deposition::check_health(std::uint32_t i) const {
  if (p_.x[i].allFinite() && p_.v[i].allFinite() && p_.w[i].allFinite()) return;
  std::ostringstream os;
  os << "particle " << i << " has a non-finite state at t = " << time_ << " s (step " << stats_.steps
     << "): x = (" << p_.x[i].transpose() << "), v = (" << p_.v[i].transpose() << ")";
  throw NumericalError(os.str());
}

// Quiet = speed and rim speed below the sleep threshold; it must last sleep_time (by default run.sleep_periods = 1
// of the slowest ringing periods), which also bounds the net force: |F| < m·v_sleep/t_sleep, or the speed would
// leave the band.
void Deposition::update_sleep(std::uint32_t i) {
  const double vs2 = sleep_v_ * sleep_v_;
  const double r = p_.radius[i];
  if (p_.v[i].squaredNorm() < vs2 && p_.w[i].squaredNorm() * r * r < vs2)
    p_.quiet_time[i] += dt_;
  else
    p_.quiet_time[i] = 0.0;
}

void Deposition::step() {
  const double h = 0.5 * dt_;
  for (std::uint32_t i : active_) {
    half_kick(i, h);
    Vec3& x = p_.x[i];
    x += p_.v[i] * dt_;
    if (x.x() >= L_) x.x() -= L_; else if (x.x() < 0.0) x.x() += L_;  // |v dt| ≪ L
    if (x.y() >= L_) x.y() -= L_; else if (x.y() < 0.0) x.y() += L_;
  }
  if (!lists_dirty_) {
    const double lim2 = 0.25 * skin_ * skin_;
    for (std::uint32_t i : active_)
      if (min_image(p_.x[i] - p_.x_at_build[i]).squaredNorm() > lim2) {
        lists_dirty_ = true;
        break;
      }
  }
  if (lists_dirty_) build_lists();
  compute_forces();
  for (std::uint32_t i : active_) half_kick(i, h);
  time_ += dt_;
  ++stats_.steps;
  stats_.particle_steps += static_cast<std::int64_t>(active_.size());
  const auto landed = next_release_ - static_cast<std::int64_t>(flying_.size()) - rigid_members_;
  stats_.sleeping_steps_skipped += static_cast<double>(landed - static_cast<std::int64_t>(active_.size()));

  // Sleep, wake, take off, land.
  bool all_quiet = true;
  std::vector<std::uint32_t> asleep, off;
  for (std::uint32_t i : active_) {
    check_health(i);
    update_sleep(i);
    if (p_.quiet_time[i] == 0.0) all_quiet = false;
    if (cfg_.run.sleep && p_.quiet_time[i] >= sleep_time_ && contact_count_[i] > 0) asleep.push_back(i);
    else if (contact_count_[i] == 0) off.push_back(i);
  }
  quiet_all_ = all_quiet ? quiet_all_ + dt_ : 0.0;
  for (std::uint32_t i : asleep) {
    if (energy_on_)  // the kinetic energy a sleeper gives up
      energy_.sleep += 0.5 * (p_.mass[i] * p_.v[i].squaredNorm() + p_.w[i].squaredNorm() / p_.inv_inertia[i]);
    if (woken_[i]) {
      ++wake_stats_.displacement[WakeStats::bin_of(min_image(p_.x[i] - wake_x_[i]).norm() / p_.radius[i])];
      woken_[i] = 0;
    }
    p_.state[i] = State::sleeping;
    p_.v[i] = p_.w[i] = Vec3::Zero();
    ++p_.sleep_epoch[i];
    top_sleeping_ = std::max(top_sleeping_, p_.x[i].z() + p_.radius[i]);
    ++stats_.sleeps;
  }
  if (!asleep.empty()) {
    std::erase_if(active_, [&](std::uint32_t i) { return p_.state[i] != State::active; });
    lists_dirty_ = true;
  }
  for (std::uint32_t i : off) maybe_take_off(i);
  if (!to_wake_.empty()) {
    std::sort(to_wake_.begin(), to_wake_.end());  // by particle, then cause: the first of a particle's causes
    for (const auto& [j, why] : to_wake_) wake(j, why);  // (wake() ignores the repeats: j is no longer asleep)
    to_wake_.clear();
  }
  if (!flying_.empty()) {
    std::vector<std::uint32_t> due;
    for (std::uint32_t i : flying_)
      if (p_.flight_wake[i] <= time_) due.push_back(i);
    std::sort(due.begin(), due.end());
    for (std::uint32_t i : due) flight_due(i);
  }
  if (!rigid_.empty()) {
    std::vector<std::uint32_t> due;
    for (const auto& [key, f] : rigid_)
      if (f.wake <= time_) due.push_back(key);
    for (std::uint32_t key : due) rigid_due(key);
  }
  if (cfg_.run.analytic_flight && cfg_.run.rigid_flight && stats_.steps % rigid_check_every_ == 0) try_rigid_flights();
}

// Velocity Verlet's kick v1 = v0 + F·h/m changes the kinetic energy by exactly F·(v0 + v1)/2·h, force by force
// (likewise for the spin), so the dashpot parts of the last evaluation are charged with their share of it: the
// dissipation is the work the integrator actually realised with them, not an estimate of η·v².
void Deposition::half_kick(std::uint32_t i, double h) {
  const Vec3 v0 = p_.v[i], w0 = p_.w[i];
  p_.v[i] += p_.f[i] * (h * p_.inv_mass[i]);
  p_.w[i] += p_.t[i] * (h * p_.inv_inertia[i]);
  if (!energy_on_) return;
  const Vec3 dx = (v0 + p_.v[i]) * (0.5 * h), dq = (w0 + p_.w[i]) * (0.5 * h);
  const DampingLoad& d = damping_[i];
  energy_.normal_damping -= d.normal_force.dot(dx);
  energy_.sliding_damping -= d.sliding_force.dot(dx) + d.sliding_torque.dot(dq);
  energy_.rolling_damping -= d.rolling_torque.dot(dq);
  energy_.twisting_damping -= d.twisting_torque.dot(dq);
}

void Deposition::clear_damping(std::uint32_t i) {
  if (energy_on_) damping_[i] = DampingLoad{};
}

EnergyBudget Deposition::energy() const {
  EnergyBudget b;
  b.counters = energy_;
  EnergyState& s = b.now;
  for (std::uint32_t i = 0; i < p_.size(); ++i) {
    if (p_.state[i] == State::pending) continue;
    const bool flying = p_.state[i] == State::flying;
    const Vec3 x = flying ? flight_position(i, time_) : p_.x[i];
    const Vec3 v = flying ? flight_velocity(i, time_) : p_.v[i];
    s.kinetic_translational += 0.5 * p_.mass[i] * v.squaredNorm();
    s.kinetic_rotational += 0.5 / p_.inv_inertia[i] * (flying ? flight_spin(i, time_) : p_.w[i]).squaredNorm();
    s.potential += p_.mass[i] * g_ * x.z();
  }
  auto add = [&](const contact::ContactEnergy& e) {
    s.stored_normal += e.normal;
    s.stored_sliding += e.sliding;
    s.stored_rolling += e.rolling;
    s.stored_twisting += e.twisting;
  };
  const std::vector<std::uint64_t> keys = sorted_pair_keys();  // canonical order: the same sums after a resume
  std::visit(
      [&](const auto& law) {
        for (std::uint32_t i = 0; i < p_.size(); ++i) {
          const auto& h = contacts_.floor[i].history;
          if (h.in_contact) add(law.stored_energy(pw_, p_.radius[i] - p_.x[i].z(), h));
        }
        for (std::uint64_t key : keys) {
          const auto i = static_cast<std::uint32_t>(key >> 32), j = static_cast<std::uint32_t>(key & 0xffffffffu);
          const double dist = min_image(p_.x[j] - p_.x[i]).norm();
          add(law.stored_energy(pp_, p_.radius[i] + p_.radius[j] - dist, contacts_.pairs.at(key).history));
        }
      },
      law_);
  return b;
}

void Deposition::perturb(double amplitude, std::uint64_t seed) {
  const double before = energy().now.total();
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (std::uint32_t i = 0; i < p_.size(); ++i) {
    if (p_.state[i] != State::active && p_.state[i] != State::sleeping) continue;
    Vec3& x = p_.x[i];
    x += Vec3(u(g), u(g), u(g));
    x.x() -= L_ * std::floor(x.x() / L_);
    x.y() -= L_ * std::floor(x.y() / L_);
    x.z() = std::max(x.z(), 0.0);
    p_.state[i] = State::active;
    p_.quiet_time[i] = 0.0;
    p_.f[i] = p_.mass[i] * g_vec_;
    p_.t[i] = Vec3::Zero();
    clear_damping(i);
  }
  // A move that pulls a neck beyond its range tears it: the contact goes with its energy, as in any external act
  // (counted in `before`, absent after). Left to the next evaluation, its break loss would extrapolate the force
  // at the break point over the distance the particles jumped rather than travelled.
  std::visit(
      [&](const auto& law) {
        const double pair_range = law.range(pp_), floor_range = law.range(pw_);
        std::erase_if(contacts_.pairs, [&](const auto& kv) {
          const auto i = static_cast<std::uint32_t>(kv.first >> 32);
          const auto j = static_cast<std::uint32_t>(kv.first & 0xffffffffu);
          return min_image(p_.x[j] - p_.x[i]).norm() - p_.radius[i] - p_.radius[j] > pair_range;
        });
        for (std::uint32_t i = 0; i < p_.size(); ++i)
          if (p_.x[i].z() - p_.radius[i] > floor_range) contacts_.floor[i] = core::ContactRecord{};
      },
      law_);
  rebuild_all();
  if (energy_on_) energy_.injected += energy().now.total() - before;
}

double Deposition::kinetic_energy() const {
  double e = 0.0;
  for (std::uint32_t i = 0; i < p_.size(); ++i) {
    if (p_.state[i] == State::pending) continue;
    const bool flying = p_.state[i] == State::flying;
    const Vec3 v = flying ? flight_velocity(i, time_) : p_.v[i];
    const Vec3 w = flying ? flight_spin(i, time_) : p_.w[i];
    e += 0.5 * p_.mass[i] * v.squaredNorm() + 0.5 / p_.inv_inertia[i] * w.squaredNorm();
  }
  return e;
}

// The keys of the pair-contact table in ascending order: the hash table's iteration order is not canonical, and
// sums, outputs and checkpoints must not depend on it.
std::vector<std::uint64_t> Deposition::sorted_pair_keys() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(contacts_.pairs.size());
  for (const auto& [key, rec] : contacts_.pairs) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<OutputContact> Deposition::contacts() const {
  std::vector<OutputContact> out;
  const std::vector<std::uint64_t> keys = sorted_pair_keys();
  std::visit(
      [&](const auto& law) {
        for (std::uint32_t i = 0; i < p_.size(); ++i) {
          const core::ContactRecord& rec = contacts_.floor[i];
          if (!rec.history.in_contact) continue;
          const auto k = contact::sphere_plane(p_.x[i].z(), Vec3::UnitZ(), p_.v[i], p_.w[i], p_.radius[i]);
          contact::ContactHistory h = rec.history;
          const auto cf = law.evaluate(pw_, k, h, 0.0);
          out.push_back({i, -1, k.n, cf.normal_force, cf.elastic_normal_force, cf.tangential_force, k.delta,
                         cf.contact_radius});
        }
        for (std::uint64_t key : keys) {
          const auto i = static_cast<std::uint32_t>(key >> 32), j = static_cast<std::uint32_t>(key & 0xffffffffu);
          const Vec3 d = min_image(p_.x[j] - p_.x[i]);
          const double dist = d.norm();
          const auto k = contact::sphere_sphere(d, dist, p_.v[i], p_.v[j], p_.w[i], p_.w[j], p_.radius[i], p_.radius[j]);
          contact::ContactHistory h = contacts_.pairs.at(key).history;
          const auto cf = law.evaluate(pp_, k, h, 0.0);
          if (!cf.in_contact) continue;
          out.push_back({i, j, k.n, cf.normal_force, cf.elastic_normal_force, cf.tangential_force, k.delta,
                         cf.contact_radius});
        }
      },
      law_);
  std::sort(out.begin(), out.end(), [](const OutputContact& a, const OutputContact& b) {
    return std::tie(a.i, a.j) < std::tie(b.i, b.j);  // floor (j = -1) first
  });
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Checkpoints: raw little-endian dumps of the primary state, taken at a release boundary.

namespace {

// 2: the energy counters; 3: rigid flights; 4: the contact-radius root in the contact history, the wake
// statistics. Version 3 is still read (its records without the root, which then starts from the closed form;
// the wake statistics count from the resume).
constexpr char magic[8] = {'A', 'D', 'E', 'M', 'C', 'K', 'P', '4'};
constexpr char magic_v3[8] = {'A', 'D', 'E', 'M', 'C', 'K', 'P', '3'};

// The contact record as version 3 stored it.
struct ContactRecordV3 {
  struct {
    bool in_contact;
    Vec3 sliding_spring, rolling_spring;
    double twisting_angle;
  } history;
  Vec3 force_ref;
  std::uint32_t ref_epoch;

  core::ContactRecord upgraded() const {
    core::ContactRecord r;
    r.history.in_contact = history.in_contact;
    r.history.sliding_spring = history.sliding_spring;
    r.history.rolling_spring = history.rolling_spring;
    r.history.twisting_angle = history.twisting_angle;
    r.force_ref = force_ref;
    r.ref_epoch = ref_epoch;
    return r;
  }
};
static_assert(sizeof(ContactRecordV3) == 96, "the version-3 record layout (x86-64)");

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::istream& in, T& v) {
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
}
template <class T>
void put_vec(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get_vec(std::istream& in, std::vector<T>& v) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > (std::uint64_t{1} << 36)) throw std::runtime_error("corrupt checkpoint");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
void put_str(std::ostream& o, const std::string& s) {
  put(o, static_cast<std::uint64_t>(s.size()));
  o.write(s.data(), static_cast<std::streamsize>(s.size()));
}
std::string get_str(std::istream& in) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > (std::uint64_t{1} << 30)) throw std::runtime_error("corrupt checkpoint");
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  return s;
}

}  // namespace

void Deposition::save(const std::filesystem::path& file) const {
  if (!rigid_.empty()) throw std::logic_error("Deposition::save: a rigid flight is under way (land them first)");
  io::write_atomically(file, [&](std::ostream& o) {
    o.write(magic, sizeof magic);
    put_str(o, scene_identity(cfg_));  // the scene it belongs to (checkpoint interval and a(δ) arithmetic aside)
    put(o, time_);
    put(o, next_release_time_);
    put(o, next_release_);
    put(o, quiet_all_);
    put(o, stats_);
    put(o, energy_);
    std::ostringstream rs;
    rs << rng_;
    put_str(o, rs.str());
    put_vec(o, p_.x);
    put_vec(o, p_.v);
    put_vec(o, p_.w);
    put_vec(o, p_.f);
    put_vec(o, p_.t);
    put_vec(o, p_.state);
    put_vec(o, p_.flight_x0);
    put_vec(o, p_.flight_v0);
    put_vec(o, p_.flight_t0);
    put_vec(o, p_.quiet_time);
    put_vec(o, p_.sleep_epoch);
    const std::vector<std::uint64_t> keys = sorted_pair_keys();
    put(o, static_cast<std::uint64_t>(keys.size()));
    for (auto key : keys) {
      put(o, key);
      put(o, contacts_.pairs.at(key));
    }
    put_vec(o, contacts_.floor);
    put_vec(o, damping_);
    put(o, wake_stats_);
    put_vec(o, wake_x_);
    put_vec(o, woken_);
  });
}

void Deposition::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("resume", "cannot read the checkpoint " + file.string());
  char m[8];
  in.read(m, sizeof m);
  const bool v3 = in && std::equal(m, m + 8, magic_v3);
  if (!in || !(v3 || std::equal(m, m + 8, magic)))
    throw InputError("resume", file.string() + " is not an adem checkpoint");
  auto get_record = [&](core::ContactRecord& r) {
    if (!v3) return get(in, r);
    ContactRecordV3 old{};
    get(in, old);
    r = old.upgraded();
  };
  if (scene_identity_read_back(get_str(in)) != scene_identity(cfg_))
    throw InputError("resume", "the checkpoint " + file.string() + " belongs to a different scene configuration");
  get(in, time_);
  get(in, next_release_time_);
  get(in, next_release_);
  get(in, quiet_all_);
  get(in, stats_);
  get(in, energy_);
  std::istringstream rs(get_str(in));
  rs >> rng_;
  get_vec(in, p_.x);
  get_vec(in, p_.v);
  get_vec(in, p_.w);
  get_vec(in, p_.f);
  get_vec(in, p_.t);
  get_vec(in, p_.state);
  get_vec(in, p_.flight_x0);
  get_vec(in, p_.flight_v0);
  get_vec(in, p_.flight_t0);
  get_vec(in, p_.quiet_time);
  get_vec(in, p_.sleep_epoch);
  std::uint64_t n = 0;
  get(in, n);
  contacts_.pairs.clear();
  for (std::uint64_t k = 0; k < n; ++k) {
    std::uint64_t key = 0;
    get(in, key);
    get_record(contacts_.pairs[key]);
  }
  if (v3) {
    std::vector<ContactRecordV3> floor;
    get_vec(in, floor);
    contacts_.floor.clear();
    for (const auto& r : floor) contacts_.floor.push_back(r.upgraded());
  } else {
    get_vec(in, contacts_.floor);
  }
  get_vec(in, damping_);
  if (v3) {  // (no wake statistics: they count from the resume)
    wake_stats_ = WakeStats{};
    wake_x_.assign(p_.size(), Vec3::Zero());
    woken_.assign(p_.size(), 0);
  } else {
    get(in, wake_stats_);
    get_vec(in, wake_x_);
    get_vec(in, woken_);
  }
  if (!in || p_.x.size() != p_.radius.size()) throw InputError("resume", "the checkpoint " + file.string() + " is truncated");
  p_.flight_wake.assign(p_.size(), 0.0);
  p_.flight_static_wake.assign(p_.size(), 0.0);
  p_.flight_recheck.assign(p_.size(), 0);
  p_.x_at_build = p_.x;
  rigid_.clear();
  rigid_of_.assign(p_.size(), -1);
  rigid_quiet_.assign(p_.size(), 0.0);
  rigid_members_ = 0;
  rebuild_all();
}

}  // namespace adem::scene
