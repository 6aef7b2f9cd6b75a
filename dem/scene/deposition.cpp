#include "dem/scene/deposition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/contact/scaling.hpp"
#include "dem/core/integrator.hpp"
#include "dem/io/checkpoint.hpp"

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

}  // namespace

// What the scene's configuration fixes for the rooms, derived once.
struct Deposition::Setup {
  contact::AnyContactLaw law;
  contact::PairConstants pp, pw;  // particle–particle, particle–floor
  contact::TimeScales ts;
  double dt = 0.0, range = 0.0, skin = 0.0;
  core::SleepRule sleep;
  core::FlightSettings flights;
  core::StepSize step;

  explicit Setup(const SceneConfig& cfg) {
    // The pair constants of the material actually run: E/k with the compensations (docs/parameters.md).
    const contact::Material m = contact::reduce_stiffness(cfg.material, cfg.run.stiffness_reduction);
    const contact::NormalModel model = contact::effective_model(cfg.normal_model(), m);
    law = contact::make_contact_law(model, m, cfg.closed_form_jkr());
    pp = contact::make_pair(m, cfg.particle, cfg.particle);
    pw = contact::make_plane_pair(m, cfg.particle);
    const auto& d = cfg.deposition;
    const double g = d.gravity;
    // The fastest impact: a release at U0 falling the whole release height.
    const double v_impact = std::sqrt(d.velocity * d.velocity + 2.0 * g * d.release_height);
    ts = min_scales(contact::time_scales(pp, model, v_impact), contact::time_scales(pw, model, v_impact));
    dt = cfg.run.time_step > 0.0 ? cfg.run.time_step : cfg.run.time_step_fraction * ts.shortest();
    if (dt > ts.stability_limit)
      throw InputError(cfg.run.time_step > 0.0 ? "run.time_step" : "run.time_step_fraction",
                       "gives dt = " + check::format_value(dt) + " s above the stability limit " +
                           check::format_value(ts.stability_limit) + " s of this scene (fraction <= " +
                           check::format_value(ts.stability_limit / ts.shortest()) + ")");
    const double r = cfg.particle.radius;
    range = std::visit([&](const auto& l) { return l.range(pp); }, law);
    range = std::max(range, std::visit([&](const auto& l) { return l.range(pw); }, law));
    skin = cfg.run.skin * r;
    step = core::StepSize(pp, pw, model, dt / ts.shortest(), dt, cfg.run.max_step_ratio, skin);
    const double mass = cfg.particle.mass();
    sleep.speed = cfg.run.sleep_velocity > 0.0
                      ? cfg.run.sleep_velocity
                      : core::SleepRule::settled_speed(pp, pw, cfg.run.sleep_energy_fraction, mass, g);
    sleep.quiet_time = cfg.run.sleep_time > 0.0 ? cfg.run.sleep_time : cfg.run.sleep_periods * ts.slowest_ringing;
    const double weight = mass * g;
    sleep.wake_force = cfg.run.wake_force_fraction * std::max(pp.F_C, weight);
    flights.box = {d.box_length, true};
    flights.gravity = g;
    flights.skin = skin;
    flights.range = range;
    flights.max_radius = r;
    flights.dt = dt;
    flights.sleep_speed = sleep.speed;
    flights.quiet_time = sleep.quiet_time;
    flights.single = cfg.run.analytic_flight;
    flights.rigid = cfg.run.rigid_flight;
    if (d.lid_height > 0.0) flights.lid = d.lid_height;
  }
};

Deposition::Deposition(const SceneConfig& cfg) : Deposition(cfg, Setup(cfg)) {}

Deposition::Deposition(const SceneConfig& cfg, const Setup& s)
    : cfg_(cfg),
      ts_(s.ts),
      box_{cfg.deposition.box_length, true},
      step_size_(s.step),
      dt_(s.dt),
      g_vec_(0.0, 0.0, -cfg.deposition.gravity),
      pass_(s.law, s.pp, s.pw, s.skin, cfg.run.max_overlap * cfg.particle.radius,
            static_cast<std::size_t>(cfg.deposition.count)),
      sleep_(s.sleep, static_cast<std::size_t>(cfg.deposition.count)),
      flights_(s.flights, static_cast<std::size_t>(cfg.deposition.count)) {
  const auto n = static_cast<std::size_t>(cfg_.deposition.count);
  if (cfg_.deposition.lid_height > 0.0) pass_.set_lid(cfg_.deposition.lid_height);
  pass_.set_threads(static_cast<int>(cfg_.run.threads));
  core::ParticleStore& p = pop_.p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.radius[i] = cfg_.particle.radius;
    p.mass[i] = cfg_.particle.mass();
    p.inv_mass[i] = 1.0 / cfg_.particle.mass();
    p.inv_inertia[i] = 1.0 / cfg_.particle.moment_of_inertia();
  }
  if (cfg_.run.energy_budget) ledger_.enable(n);
  rng_.seed(static_cast<std::uint64_t>(cfg_.run.seed));
  next_release_time_ = 0.0;
}

// ---------------------------------------------------------------------------------------------------------------
// Protocol

bool Deposition::quiescent() const {
  if (!flights_.none()) return false;
  if (pop_.active.empty()) return true;
  return !cfg_.run.sleep && quiet_all_ >= sleep_.rule().quiet_time;
}

void Deposition::build_lists() {
  pass_.build(pop_.p, pop_.active, pop_.grid, box_);
  // Flights were scheduled against the obstacles where they are now; they may move by skin/2 until the next build.
  flights_.reschedule(pop_, time_);
  pop_.lists_stale = false;
  ++stats_.list_builds;
}

void Deposition::rebuild_all() {
  const core::ParticleStore& p = pop_.p;
  pop_.active.clear();
  pop_.top_sleeping = 0.0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.state[i] == State::active) pop_.active.push_back(i);
    if (p.state[i] == State::sleeping) pop_.top_sleeping = std::max(pop_.top_sleeping, p.x[i].z() + p.radius[i]);
  }
  flights_.rebuild(pop_);
  const double top = pop_.packing_top(-1);
  const double cutoff = 2.0 * cfg_.particle.radius + pass_.range() + pass_.skin();
  pop_.grid.reset(box_.L, box_.L, top + 2.0 * cutoff, cutoff, p.size());
  for (std::uint32_t i = 0; i < p.size(); ++i)
    if (p.state[i] == State::active || p.state[i] == State::sleeping) pop_.grid.insert(i, p.x[i]);
  build_lists();
}

// A release at random (x, y) at height max(H, z_top + 2 r_p), z_top the top of the packing (packed_top),
// at least a skin away from every particle, including those in the air (up to 100 draws of (x, y); then above the
// highest particle, in the air or not).
// The top (z + r) of the packing that a release must clear (docs/deposition.md, "Release"): the sleepers and the
// active particles joined to the floor or to a sleeper through contacts (touching or in a JKR neck). A particle in
// the air — a rebound integrated step by step when analytic flights are off, or a pair of rebounds that met and
// stuck — is no more part of the packing than a flight is; the release keeps clear of it by its clearance instead.
// Called right after a list build: every contact of an active particle is then a listed pair with a record, so the
// components are found over the active particles and their pairs alone (union–find in storage kept between calls).
double Deposition::packed_top() {
  const core::ParticleStore& p = pop_.p;
  std::vector<std::uint32_t>& parent = packed_parent_;
  std::vector<char>& grounded = packed_grounded_;
  parent.resize(p.size());
  grounded.resize(p.size());
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::uint32_t i : pop_.active) parent[i] = i;
  for (const core::PairEntry& e : pass_.pairs())
    if (e.rec && p.state[e.j] == State::active) parent[find(e.i)] = find(e.j);
  for (std::uint32_t i : pop_.active) grounded[i] = 0;
  for (std::uint32_t i : pop_.active)
    if (pass_.table().floor[i].history.in_contact) grounded[find(i)] = 1;
  for (const core::PairEntry& e : pass_.pairs())
    if (e.rec && p.state[e.j] == State::sleeping) grounded[find(e.i)] = 1;
  double top = pop_.top_sleeping;
  for (std::uint32_t i : pop_.active)
    if (grounded[find(i)]) top = std::max(top, p.x[i].z() + p.radius[i]);
  return top;
}

bool Deposition::release_next() {
  core::ParticleStore& p = pop_.p;
  const auto i = static_cast<std::uint32_t>(next_release_);
  std::uniform_real_distribution<double> u(0.0, box_.L);
  const double r = p.radius[i];
  const double skin = pass_.skin();
  const double z = std::max(cfg_.deposition.release_height, packed_top() + 2.0 * r);
  auto clear_of_others = [&](const Vec3& x) {
    for (std::uint32_t k = 0; k < p.size(); ++k) {
      if (k == i || p.state[k] == State::pending) continue;
      const Vec3 xk = p.state[k] == State::flying ? flights_.position(p, k, time_) : p.x[k];
      const double D = r + p.radius[k] + skin;
      if (box_.min_image(xk - x).squaredNorm() < D * D) return false;
    }
    return true;
  };
  Vec3 x(u(rng_), u(rng_), z);
  for (int attempt = 1; attempt < 100 && !clear_of_others(x); ++attempt) x = Vec3(u(rng_), u(rng_), z);
  // No clear (x, y) at that height (a crowd of rebounds around it): above everything, flights and particles — or,
  // under a lid that leaves no room above them, not now: the inlet is blocked, and the release is tried again at
  // the next step.
  if (!clear_of_others(x)) {
    const double above = std::max({z, flights_.top_of_flights(p, time_, r), pop_.packing_top(-1) + r + skin});
    if (above + r + skin <= pass_.lid())
      x.z() = above;
    else if (z + r + skin <= pass_.lid())
      return false;
  }
  if (x.z() + r + skin > pass_.lid())
    throw NumericalError("deposition.lid_height: the packing has grown to the lid (release " + std::to_string(i) +
                         " at z = " + check::format_value(x.z()) + " m, t = " + check::format_value(time_) +
                         " s); raise the lid above the packing's height + 3 r_p");
  ++next_release_;
  p.x[i] = x;
  p.v[i] = Vec3(0.0, 0.0, -cfg_.deposition.velocity);
  p.w[i] = Vec3::Zero();
  p.f[i] = p.mass[i] * g_vec_;
  p.t[i] = Vec3::Zero();
  ledger_.clear(i);
  // The release injects ½m·U0² + m·g·z (the energy budget's reference).
  if (ledger_.on())
    ledger_.counters().injected += p.mass[i] * (0.5 * p.v[i].squaredNorm() + cfg_.deposition.gravity * x.z());
  p.quiet_time[i] = 0.0;
  if (cfg_.run.analytic_flight) {
    flights_.start(pop_, i, time_);
  } else {
    pop_.activate(i);
    pop_.grid.insert(i, p.x[i]);
  }
  quiet_all_ = 0.0;
  return true;
}

bool Deposition::run(const std::function<void(const Progress&)>& progress,
                     const std::function<void(const Deposition&)>& checkpoint) {
  using clock = std::chrono::steady_clock;
  const auto wall0 = clock::now();
  auto last_checkpoint = wall0, last_progress = wall0;
  const auto N = cfg_.deposition.count;
  const bool stream = cfg_.release_mode() == ReleaseMode::stream;
  auto seconds_since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  auto landed = [&] {
    return next_release_ - static_cast<std::int64_t>(flights_.singles()) - flights_.rigid_members();
  };

  // A release boundary: checkpoint if due, then rebuild the derived state canonically, then release.
  auto release = [&] {
    flights_.land_all_rigid(pop_, pass_, ledger_, stats_,
                            time_);  // (stream mode; sequential releases wait for every flight to end)
    if (checkpoint && cfg_.run.checkpoint_interval > 0.0 &&
        seconds_since(last_checkpoint) >= cfg_.run.checkpoint_interval) {
      checkpoint(*this);
      last_checkpoint = clock::now();
    }
    rebuild_all();
    dt_ = step_size_.base();  // (canonical at a boundary, as the rest: a resumed run takes the same steps)
    return release_next();
  };

  rebuild_all();
  converged_ = false;
  stopped_by_ = Stop::at_rest;
  while (true) {
    if (stream) {
      while (next_release_ < N && next_release_time_ <= time_ + 0.5 * dt_) {
        if (!release()) break;  // blocked under the lid: again at the next step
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
      if (!release())  // a quiescent scene has nothing in the air at the release height
        throw NumericalError("internal: no room for release " + std::to_string(next_release_) +
                             " at t = " + check::format_value(time_) + " s in a quiescent scene");
    }
    if (time_ > cfg_.run.max_time || time_ > stop_time_) {
      stopped_by_ = time_ > stop_time_ ? Stop::stop_time : Stop::max_time;
      break;
    }

    if (pop_.active.empty()) {
      // Nothing to integrate: jump to the next event (the end of a flight, or the next release), or to the stop time
      // (--until, run.max_time) if that comes first — the run then stops there, with the flights still in the air.
      double t_next = stream && next_release_ < N ? next_release_time_ : inf;
      t_next = std::min(t_next, flights_.next_due());
      if (!std::isfinite(t_next) && flights_.none())
        throw NumericalError(
            "internal: nothing active, in flight or due for release at t = " + check::format_value(time_) + " s");
      auto jump_to = [&](double t) {
        const double dt0 = step_size_.base();
        stats_.time_jumps += static_cast<std::int64_t>((t - time_) / dt0);
        stats_.time_jumped += t - time_;
        stats_.sleeping_steps_skipped += static_cast<double>(landed()) * (t - time_) / dt0;
        time_ = t;
      };
      const double t_stop = std::min(cfg_.run.max_time, stop_time_);
      if (t_next > t_stop) {
        if (t_stop > time_) jump_to(t_stop);
        stopped_by_ = stop_time_ <= cfg_.run.max_time ? Stop::stop_time : Stop::max_time;
        break;
      }
      if (t_next > time_) jump_to(t_next);
      flights_.land_due(pop_, pass_, ledger_, stats_, time_);
      dt_ = step_size_.base();  // (what lands comes in at its flight's speed)
      if (pop_.active.empty()) continue;
    }
    step();

    if (progress && seconds_since(last_progress) >= 0.5) {
      last_progress = clock::now();
      const auto active = static_cast<std::int64_t>(pop_.active.size());
      progress({next_release_, N, time_, active, landed() - active});
    }
  }
  if (!converged_) flights_.land_all_rigid(pop_, pass_, ledger_, stats_, time_);  // (the outputs read the store)
  return converged_;
}

// ---------------------------------------------------------------------------------------------------------------
// One step: kick, drift, (list), forces, kick, then sleep and wake.

void Deposition::step() {
  core::ParticleStore& p = pop_.p;
  const double h = 0.5 * dt_;
  for (std::uint32_t i : pop_.active) {
    core::half_kick(p, i, h, ledger_);
    core::drift(p, i, dt_, box_);
  }
  if (!pop_.lists_stale && pass_.stale(p, pop_.active, box_)) pop_.lists_stale = true;
  if (pop_.lists_stale) build_lists();
  core::ForceEvents& ev = pass_.evaluate(
      p, pop_.active, box_,
      {dt_, g_vec_, sleep_.rule().wake_force, time_, stats_.steps, step_size_.horizon()}, ledger_);
  for (std::uint32_t i : ev.disturbed) p.quiet_time[i] = 0.0;
  stats_.pair_checks += ev.pair_checks;
  stats_.contact_evaluations += ev.evaluations;
  for (std::uint32_t i : pop_.active) core::half_kick(p, i, h, ledger_);
  time_ += dt_;
  ++stats_.steps;
  stats_.particle_steps += static_cast<std::int64_t>(pop_.active.size());
  const auto landed = next_release_ - static_cast<std::int64_t>(flights_.singles()) - flights_.rigid_members();
  stats_.sleeping_steps_skipped += static_cast<double>(landed - static_cast<std::int64_t>(pop_.active.size()));
  const core::StepDemand demand = ev.demand;
  const std::int64_t flying = static_cast<std::int64_t>(flights_.singles()) + flights_.rigid_members();
  settle(ev.wake);
  // The next step: what this pass's contacts ask for, or dt0 when a flight ended (it lands at its flight's speed,
  // from three skins: core/step_size.hpp).
  const bool landing = static_cast<std::int64_t>(flights_.singles()) + flights_.rigid_members() < flying;
  dt_ = landing ? step_size_.base() : step_size_.next(demand);
}

double Deposition::mean_step_ratio() const {
  const double integrated = time_ - stats_.time_jumped;
  return stats_.steps > 0 ? integrated / (static_cast<double>(stats_.steps) * step_size_.base()) : 1.0;
}

void Deposition::settle(std::vector<std::pair<std::uint32_t, core::WakeCause>>& wake) {
  core::ParticleStore& p = pop_.p;
  const bool sleep_on = cfg_.run.sleep;
  bool all_quiet = true;
  std::vector<std::uint32_t>& asleep = ripe_;
  std::vector<std::uint32_t>& off = untouched_;
  asleep.clear();
  off.clear();
  for (std::uint32_t i : pop_.active) {
    check_health(i);
    sleep_.update_quiet(p, i, dt_);
    if (p.quiet_time[i] == 0.0) all_quiet = false;
    const std::uint32_t touching = pass_.contacts_of(i);
    if (sleep_on && sleep_.ripe(p, i) && touching > 0)
      asleep.push_back(i);
    else if (touching == 0)
      off.push_back(i);
  }
  quiet_all_ = all_quiet ? quiet_all_ + dt_ : 0.0;
  // (each room is called only when it has something to do: most steps of a settling packing change nothing)
  // With run.patch_lists a change of the active set by sleep, take-off and wake patches the pair list (ForcePass::
  // left_active, woke) instead of marking it stale; a sleeper is re-binned where it came to rest, which the patch
  // of a later wake reads. (A take-off needs no reschedule of the other flights: its own schedule ends it before it
  // could reach one, and its landing rebuilds the list and reschedules them all.)
  const bool patch = cfg_.run.patch_lists;
  if (!asleep.empty() || !off.empty()) {
    const bool current = !pop_.lists_stale;
    const std::size_t flying = flights_.singles();
    if (!asleep.empty()) {
      sleep_.fall_asleep(pop_, asleep, box_, ledger_, stats_);
      if (patch)
        for (std::uint32_t i : asleep) pop_.grid.move(i, p.x[i]);
    }
    for (std::uint32_t i : off) flights_.maybe_take_off(pop_, i, 0, time_);  // (off: touching nothing)
    if (patch && current && (!asleep.empty() || flights_.singles() != flying)) {
      pass_.left_active(p);
      pop_.lists_stale = false;
      ++list_patches_;
    }
  }
  if (!wake.empty()) {
    const bool current = !pop_.lists_stale;
    const std::vector<std::uint32_t>& woken = sleep_.wake(pop_, wake, ledger_, g_vec_, stats_);
    if (patch && current && !woken.empty()) {
      pass_.woke(p, woken, pop_.grid, box_);
      pop_.lists_stale = false;
      ++list_patches_;
    }
  }
  if (!flights_.none()) flights_.land_due(pop_, pass_, ledger_, stats_, time_);
  if (flights_.rigid_look_due(stats_.steps)) flights_.try_rigid(pop_, pass_, ledger_, stats_, time_, stats_.steps);
}

void Deposition::check_health(std::uint32_t i) const {
  const core::ParticleStore& p = pop_.p;
  if (p.x[i].allFinite() && p.v[i].allFinite() && p.w[i].allFinite()) return;
  std::ostringstream os;
  os << "particle " << i << " has a non-finite state at t = " << time_ << " s (step " << stats_.steps << "): x = ("
     << p.x[i].transpose() << "), v = (" << p.v[i].transpose() << ")";
  throw NumericalError(os.str());
}

// ---------------------------------------------------------------------------------------------------------------
// Observables

EnergyBudget Deposition::energy() const {
  const core::ParticleStore& p = pop_.p;
  EnergyBudget b;
  b.counters = ledger_.counters();
  core::EnergyState& s = b.now;
  const double g = cfg_.deposition.gravity;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.state[i] == State::pending) continue;
    const bool flying = p.state[i] == State::flying;
    const Vec3 x = flying ? flights_.position(p, i, time_) : p.x[i];
    const Vec3 v = flying ? flights_.velocity(p, i, time_) : p.v[i];
    s.kinetic_translational += 0.5 * p.mass[i] * v.squaredNorm();
    s.kinetic_rotational += 0.5 / p.inv_inertia[i] * (flying ? flights_.spin(p, i, time_) : p.w[i]).squaredNorm();
    s.potential += p.mass[i] * g * x.z();
  }
  const contact::ContactEnergy stored = pass_.stored_energy(p, box_);
  s.stored_normal = stored.normal;
  s.stored_sliding = stored.sliding;
  s.stored_rolling = stored.rolling;
  s.stored_twisting = stored.twisting;
  return b;
}

double Deposition::kinetic_energy() const {
  const core::ParticleStore& p = pop_.p;
  double e = 0.0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.state[i] == State::pending) continue;
    const bool flying = p.state[i] == State::flying;
    const Vec3 v = flying ? flights_.velocity(p, i, time_) : p.v[i];
    const Vec3 w = flying ? flights_.spin(p, i, time_) : p.w[i];
    e += 0.5 * p.mass[i] * v.squaredNorm() + 0.5 / p.inv_inertia[i] * w.squaredNorm();
  }
  return e;
}

void Deposition::perturb(double amplitude, std::uint64_t seed) {
  core::ParticleStore& p = pop_.p;
  const double before = energy().now.total();
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.state[i] != State::active && p.state[i] != State::sleeping) continue;
    Vec3& x = p.x[i];
    x += Vec3(u(g), u(g), u(g));
    x = box_.wrap(x);
    x.z() = std::max(x.z(), 0.0);
    p.state[i] = State::active;
    p.quiet_time[i] = 0.0;
    p.f[i] = p.mass[i] * g_vec_;
    p.t[i] = Vec3::Zero();
    ledger_.clear(i);
  }
  // A move that pulls a neck beyond its range tears it: the contact goes with its energy, as in any external act
  // (counted in `before`, absent after). Left to the next evaluation, its break loss would extrapolate the force
  // at the break point over the distance the particles jumped rather than travelled.
  pass_.tear_overstretched(p, box_);
  rebuild_all();
  if (ledger_.on()) ledger_.counters().injected += energy().now.total() - before;
}

// ---------------------------------------------------------------------------------------------------------------
// Checkpoints

void Deposition::save(const std::filesystem::path& file) const {
  if (flights_.rigid_members() > 0)
    throw std::logic_error("Deposition::save: a rigid flight is under way (land them first)");
  const core::ParticleStore& p = pop_.p;
  io::Checkpoint c;
  c.scene = scene_identity(cfg_);  // the scene it belongs to (checkpoint interval and a(δ) arithmetic aside)
  c.time = time_;
  c.next_release_time = next_release_time_;
  c.next_release = next_release_;
  c.quiet_all = quiet_all_;
  c.stats = stats_;
  c.energy = ledger_.counters();
  std::ostringstream rs;
  rs << rng_;
  c.rng = rs.str();
  c.x = p.x;
  c.v = p.v;
  c.w = p.w;
  c.f = p.f;
  c.t = p.t;
  c.state = p.state;
  c.flight_x0 = flights_.start_position();
  c.flight_v0 = flights_.start_velocity();
  c.flight_t0 = flights_.start_time();
  c.quiet_time = p.quiet_time;
  c.sleep_epoch = p.sleep_epoch;
  for (std::uint64_t key : pass_.sorted_pair_keys()) c.pairs.emplace_back(key, pass_.table().pairs.at(key));
  c.floor = pass_.table().floor;
  c.damping = ledger_.damping();
  c.wake = sleep_.stats();
  c.wake_x = sleep_.wake_position();
  c.woken = sleep_.woken();
  io::write_checkpoint(file, c);
}

void Deposition::load(const std::filesystem::path& file) {
  const std::string identity = scene_identity(cfg_);
  io::Checkpoint c = io::read_checkpoint(file, [&](const std::string& stored) {
    return scene_identity_difference(scene_identity_read_back(stored), identity);
  });
  core::ParticleStore& p = pop_.p;
  const std::size_t n = p.size();
  if (c.x.size() != n || c.v.size() != n || c.w.size() != n || c.f.size() != n || c.t.size() != n ||
      c.state.size() != n || c.flight_x0.size() != n || c.flight_v0.size() != n || c.flight_t0.size() != n ||
      c.quiet_time.size() != n || c.sleep_epoch.size() != n || c.floor.size() != n ||
      (c.has_wake_stats && (c.wake_x.size() != n || c.woken.size() != n)))
    throw InputError("resume", "the checkpoint " + file.string() + " is truncated");
  time_ = c.time;
  next_release_time_ = c.next_release_time;
  next_release_ = c.next_release;
  quiet_all_ = c.quiet_all;
  stats_ = c.stats;
  ledger_.counters() = c.energy;
  std::istringstream rs(c.rng);
  rs >> rng_;
  p.x = c.x;
  p.v = c.v;
  p.w = c.w;
  p.f = c.f;
  p.t = c.t;
  p.state = c.state;
  flights_.start_position() = c.flight_x0;
  flights_.start_velocity() = c.flight_v0;
  flights_.start_time() = c.flight_t0;
  p.quiet_time = c.quiet_time;
  p.sleep_epoch = c.sleep_epoch;
  pass_.reset(n);
  for (const auto& [key, rec] : c.pairs) pass_.table().pairs[key] = rec;
  pass_.table().floor = c.floor;
  ledger_.damping() = c.damping;
  if (c.has_wake_stats) {
    sleep_.stats() = c.wake;
    sleep_.wake_position() = c.wake_x;
    sleep_.woken() = c.woken;
  } else {  // (no wake statistics: they count from the resume)
    sleep_.stats() = WakeStats{};
    sleep_.wake_position().assign(n, Vec3::Zero());
    sleep_.woken().assign(n, 0);
  }
  flights_.reset();
  rebuild_all();
}

}  // namespace adem::scene
