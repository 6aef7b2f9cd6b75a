// Small depositions: physical sanity, determinism, checkpoint/resume equivalence, the skips against full runs.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "dem/common/error.hpp"
#include "dem/scene/deposition.hpp"

using namespace adem;
using namespace adem::scene;

namespace {
SceneConfig small_scene(std::int64_t n, std::int64_t seed = 1) {
  SceneConfig c;
  c.deposition.count = n;
  c.run.seed = seed;
  resolve(c);
  return c;
}
// A stream of n spheres of r_p = 50 µm at U0 = 1 m/s (Ad = 0.04 with ω = 5 mJ/m²) in a box of box_rp r_p, released
// from height_rp r_p: the release and lid tests' scene, not yet resolved.
SceneConfig stream_50um(std::int64_t n, double box_rp, double height_rp) {
  SceneConfig c;
  c.particle.radius = 5e-5;
  c.deposition.velocity = 1.0;
  c.material.work_of_adhesion = 0.005;
  c.deposition.count = n;
  c.deposition.box_length = box_rp * c.particle.radius;
  c.deposition.release_height = height_rp * c.particle.radius;
  c.deposition.mode = "stream";
  return c;
}
bool same_state(const Deposition& a, const Deposition& b) {
  const auto &pa = a.particles(), &pb = b.particles();
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa.x[i] != pb.x[i] || pa.v[i] != pb.v[i] || pa.w[i] != pb.w[i]) return false;
  return a.time() == b.time() && a.stats().steps == b.stats().steps;
}
}  // namespace

TEST_CASE("a small deposition comes to rest with every particle above the floor", "[deposition]") {
  Deposition d(small_scene(30));
  REQUIRE(d.run());
  const auto& p = d.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(p.state[i] == core::State::sleeping);
    CHECK(p.x[i].z() > 0.9 * p.radius[i]);
    CHECK(p.x[i].x() >= 0.0);
    CHECK(p.x[i].x() < d.config().deposition.box_length);
  }
  // adhesive case a: every particle sticks where it lands, so each has at least one contact
  std::vector<int> z(p.size(), 0);
  for (const auto& c : d.contacts()) {
    ++z[static_cast<std::size_t>(c.i)];
    if (c.j >= 0) ++z[static_cast<std::size_t>(c.j)];
    CHECK(std::abs(c.overlap) < 0.05 * p.radius[0]);
  }
  for (int zi : z) CHECK(zi >= 1);
  CHECK(d.stats().flight_steps_skipped > 0.0);
}

TEST_CASE("same configuration and seed give bit-identical results, another seed differs", "[deposition]") {
  Deposition a(small_scene(20, 3)), b(small_scene(20, 3)), c(small_scene(20, 4));
  a.run();
  b.run();
  c.run();
  CHECK(same_state(a, b));
  CHECK_FALSE(same_state(a, c));
}

TEST_CASE("a run resumed from a checkpoint ends bit-identical to an uninterrupted one", "[deposition][checkpoint]") {
  const auto dir = std::filesystem::temp_directory_path() / "adem_resume_test";
  std::filesystem::create_directories(dir);
  const auto ckpt = dir / "checkpoint.bin";
  SceneConfig cfg = small_scene(25, 5);
  // The adaptive step restarts from dt0 at every release boundary, and a patched pair list is rebuilt there.
  const int variant = GENERATE(0, 1, 2);
  cfg.run.max_step_ratio = variant == 1 ? 4.0 : 1.0;
  cfg.run.patch_lists = variant == 2;
  CAPTURE(cfg.run.max_step_ratio, cfg.run.patch_lists);
  Deposition full(cfg);
  full.run();
  // Interrupted run: stop it at the checkpoint taken at the 12th release by throwing from the callback.
  struct Stop {};
  cfg.run.checkpoint_interval = 1e-9;  // checkpoint at every release boundary
  {
    Deposition part(cfg);
    int calls = 0;
    try {
      part.run({}, [&](const Deposition& d) {
        d.save(ckpt);
        if (++calls == 12) throw Stop{};
      });
    } catch (const Stop&) {}
    CHECK(part.released() == 11);
  }
  Deposition resumed(cfg);
  resumed.load(ckpt);
  resumed.run();
  CHECK(same_state(full, resumed));
  const WakeStats &wf = full.wake_stats(), &wr = resumed.wake_stats();  // (checkpointed too)
  CHECK(wr.by_force == wf.by_force);
  CHECK(wr.by_contact_made == wf.by_contact_made);
  CHECK(std::equal(std::begin(wr.displacement), std::end(wr.displacement), std::begin(wf.displacement)));
  // a checkpoint of another scene is refused
  SceneConfig other = small_scene(26, 5);
  Deposition wrong(other);
  CHECK_THROWS_AS(wrong.load(ckpt), InputError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the a(delta) solvers: Newton from the previous root and the closed form give the same sticking packing",
          "[deposition]") {
  // Case a: every impact sticks, so the rounding-level difference of the two solvers (<= 4.4e-16 in a) does not
  // grow into another path (at N = 1000: phi equal to 3e-10, the same steps).
  SceneConfig newton = small_scene(30), closed = small_scene(30);
  closed.run.jkr_solver = "closed";
  Deposition a(newton), b(closed);
  REQUIRE(a.run());
  REQUIRE(b.run());
  CHECK(a.stats().steps == b.stats().steps);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    worst = std::max(worst, (a.particles().x[i] - b.particles().x[i]).norm() / a.particles().radius[i]);
  INFO("largest position difference " << worst << " r_p");
  CHECK(worst < 1e-12);  // (measured 2.7e-14 r_p)
  CHECK(worst > 0.0);    // (the two are different arithmetic)
}

TEST_CASE("wake statistics: every wake-up has one cause, and each is counted once more when it sleeps",
          "[deposition]") {
  // Ad = 0.004 corner (1 um, 10 m/s, w = 1 mJ/m^2): impacts wake the packing.
  SceneConfig cfg;
  cfg.deposition.count = 20;
  cfg.deposition.velocity = 10.0;
  cfg.material.work_of_adhesion = 1e-3;
  resolve(cfg);
  Deposition d(cfg);
  REQUIRE(d.run());
  const WakeStats& w = d.wake_stats();
  CHECK(d.stats().wake_ups > 0);
  CHECK(w.by_contact_made + w.by_contact_broken + w.by_force == d.stats().wake_ups);
  std::int64_t slept = 0;
  for (auto c : w.displacement) slept += c;
  CHECK(slept == d.stats().wake_ups);  // at rest: every woken particle slept again
  // the decades: < 1e-6, [1e-6, 1e-5), ..., [0.1, 1), >= 1
  CHECK(WakeStats::bin_of(0.0) == 0);
  CHECK(WakeStats::bin_of(5e-7) == 0);
  CHECK(WakeStats::bin_of(2e-6) == 1);
  CHECK(WakeStats::bin_of(5e-3) == 4);
  CHECK(WakeStats::bin_of(0.5) == 6);
  CHECK(WakeStats::bin_of(1.5) == 7);
  CHECK(WakeStats::bin_of(1e6) == 7);
}

TEST_CASE("stream mode deposits everything and comes to rest", "[deposition]") {
  SceneConfig c;
  c.deposition.count = 20;
  c.deposition.mode = "stream";
  c.deposition.release_period = 2e-6;
  resolve(c);
  Deposition d(c);
  CHECK(d.run());
  CHECK(d.released() == 20);
}

// The release height z = max(H, z_top + 2 r_p) clears the packing, not a rebound in the air (docs/deposition.md,
// "Release"). r_p = 50 um, U0 = 1 m/s, w = 5 mJ/m^2 (Ad = 0.04): the first particle falls from H = 4 r_p and
// rebounds off the floor at ~0.48 m/s, ~10 ms up to ~1.2 cm; the second is released 5 ms after the first, while
// the first is ~2 mm up. With the analytic flights off the rebound is integrated as an active particle touching
// nothing: the second release must still be at H (an engine that counts it as the packing's top releases at ~2 mm),
// and once the first particle rests on the floor the top is that of a particle touching something.
TEST_CASE("a stream release clears the packing, not a rebound in the air", "[deposition][release]") {
  for (const bool flights : {false, true}) {
    SceneConfig c = stream_50um(2, 10.0, 4.0);
    c.deposition.release_period = 5e-3;
    c.run.analytic_flight = flights;
    resolve(c);
    Deposition d(c);
    d.stop_at(c.deposition.release_period + 1e-6);  // just after the second release
    CHECK_FALSE(d.run());
    CHECK(d.stopped_by() == Deposition::Stop::stop_time);
    REQUIRE(d.released() == 2);
    const auto& p = d.particles();
    if (!flights) {  // both integrated: the first is the rebound, the second is where it was released
      CHECK(p.x[0].z() > 20.0 * c.particle.radius);
      // On its free fall since its release (at the step nearest the release time: within a step's fall).
      const double tau = d.time() - c.deposition.release_period;
      CHECK(p.x[1].z() ==
            Approx(c.deposition.release_height - c.deposition.velocity * tau - 0.5 * c.deposition.gravity * tau * tau)
                .margin(c.deposition.velocity * d.time_step()));
    }
  }
}

// A release with no clear (x, y) at its height goes above everything. A stream in a 4 r_p box releasing every
// 0.1 r_p/U0 finds some twenty particles, still falling, within two diameters of the release height, and their
// discs of exclusion cover the box: no draw of (x, y) is clear. With the flights off those particles are active ones
// in the air, not flights: the release must clear them all the same (an engine that only clears flights releases
// into them, and the next force pass stops on the overlap).
TEST_CASE("a crowded release goes above every particle in the air, flight or not", "[deposition][release]") {
  for (const bool flights : {false, true}) {
    SceneConfig c = stream_50um(30, 4.0, 100.0);
    c.material.work_of_adhesion = contact::Material{}.work_of_adhesion;
    c.deposition.release_period = 0.1 * c.particle.radius / c.deposition.velocity;
    c.run.analytic_flight = flights;
    resolve(c);
    Deposition d(c);
    d.stop_at(c.deposition.release_period * 29.5);  // the last released, nothing landed yet
    REQUIRE_NOTHROW(d.run());
    REQUIRE(d.released() == 30);
    if (!flights) {  // all integrated: no two of them closer than touching
      const auto& p = d.particles();
      double closest = std::numeric_limits<double>::infinity();
      const double L = c.deposition.box_length;
      for (std::size_t a = 0; a < 30; ++a)
        for (std::size_t b = a + 1; b < 30; ++b) {
          Vec3 r = p.x[b] - p.x[a];
          for (int k = 0; k < 2; ++k) r[k] -= L * std::round(r[k] / L);
          closest = std::min(closest, r.norm());
        }
      CHECK(closest >= 2.0 * c.particle.radius);
    }
  }
}

// The lid (deposition.lid_height) mirrors a rebound: frictionless, elastic and without adhesion, it sends a particle
// back down with the speed it arrived with. r_p = 50 µm released at U0 = 1 m/s from H = 4 r_p rebounds off the floor
// at ~0.48 m/s, which would take it ~1.2 cm up; under a lid at 20 r_p it turns there instead. Followed step by step
// (flights off): it goes no deeper into the lid than a Hertz contact at that speed allows, its vertical speed after
// the lid equals the one before to the integration error, and it comes to rest sooner than without the lid; with
// the flights on (the flight stopped short of the lid and the contact integrated) it comes to rest at the same time.
TEST_CASE("a lid mirrors a rebound elastically, with the flights on or off", "[deposition][lid]") {
  auto scene = [](bool flights, double lid) {
    SceneConfig c = stream_50um(1, 10.0, 4.0);
    c.material.work_of_adhesion = 1e-4;
    c.deposition.lid_height = lid;
    c.run.analytic_flight = flights;
    resolve(c);
    return c;
  };
  const double r = 5e-5, lid = 20.0 * r;
  Deposition d(scene(false, lid));
  double z_max = 0.0, vz_up = 0.0, vz_down = 0.0;
  for (double t = 1e-5; t < 0.012 && !d.converged(); t += 1e-5) {
    d.stop_at(t);
    d.run();
    const auto& p = d.particles();
    z_max = std::max(z_max, p.x[0].z());
    if (p.x[0].z() > 15.0 * r && p.x[0].z() < lid - 2.0 * r) {  // the first way up to the lid and back
      if (p.v[0].z() > 0.0 && vz_down == 0.0)
        vz_up = p.v[0].z();
      else if (p.v[0].z() < 0.0 && vz_up > 0.0 && vz_down == 0.0)
        vz_down = p.v[0].z();
    }
  }
  REQUIRE(vz_up > 0.1);
  REQUIRE(vz_down < 0.0);
  CHECK(z_max + r > lid);  // it reached the lid
  // and only as deep as a Hertz impact at ~0.45 m/s goes: δ_max = (15 m v²/(16 E* sqrt(r)))^(2/5) ≈ 0.04 r_p.
  CHECK(z_max + r - lid < 0.05 * r);
  // The last sample up and the first down lie at heights within a few 1e-5 s of flight of each other, where gravity
  // changes the speed by g·Δz/v: a few mm/s. An inelastic lid (e = 0.5) would halve it.
  CHECK(std::abs(vz_down + vz_up) < 0.01 * vz_up);
  Deposition off(scene(false, lid)), on(scene(true, lid)), open_box(scene(true, 0.0));
  REQUIRE(off.run());
  REQUIRE(on.run());
  REQUIRE(open_box.run());
  CHECK(on.time() == Approx(off.time()).epsilon(0.02));
  CHECK(open_box.time() > 2.0 * on.time());  // 0.20 s against 0.06 s
  // A lid that leaves no room for a release under it is refused (H + r_p (1 + skin) = 5.025 r_p here).
  CHECK_THROWS_AS(scene(false, 5.0 * r), InputError);
  CHECK_NOTHROW(scene(false, 5.1 * r));
  CHECK_THROWS_AS(scene(false, -1.0), InputError);
}

// A jump over a time with nothing to integrate stops at the stop time, not at the next event past it: the first
// particle of a stream is still falling (in an analytic flight) at t = 50 us, 100 us before it lands.
TEST_CASE("a run stopped during a jump ends at the stop time, with the flight in the air", "[deposition][release]") {
  SceneConfig c = stream_50um(2, 10.0, 4.0);
  c.material.work_of_adhesion = contact::Material{}.work_of_adhesion;
  c.deposition.release_period = 5e-3;
  resolve(c);
  Deposition d(c);
  d.stop_at(5e-5);
  CHECK_FALSE(d.run());
  CHECK(d.time() == 5e-5);
  CHECK(d.stopped_by() == Deposition::Stop::stop_time);
  CHECK(d.released() == 1);
  CHECK(d.stats().steps == 0);  // nothing was integrated: the whole way was one jump
  // run.max_time inside the same jump: stopped by it, at it.
  c.run.max_time = 4e-5;
  Deposition m(c);
  CHECK_FALSE(m.run());
  CHECK(m.time() == 4e-5);
  CHECK(m.stopped_by() == Deposition::Stop::max_time);
}

TEST_CASE("a time step above the stability limit is refused", "[deposition]") {
  SceneConfig c = small_scene(5);
  c.run.time_step_fraction = 0.9;
  CHECK_THROWS_AS(Deposition(c), InputError);
  c = small_scene(5);
  c.run.time_step = 1e-6;
  CHECK_THROWS_AS(Deposition(c), InputError);
}

TEST_CASE("a full reference run (no skips) releases everything, comes to rest and skips nothing", "[deposition]") {
  SceneConfig c;
  c.deposition.count = 12;
  c.deposition.release_height = 4e-6;
  c.run.sleep = false;
  c.run.analytic_flight = false;
  resolve(c);
  Deposition d(c);
  REQUIRE(d.run());
  CHECK(d.released() == 12);
  CHECK(d.stats().flight_steps_skipped == 0.0);
  CHECK(d.stats().sleeping_steps_skipped == 0.0);
  CHECK(d.stats().particle_steps > 12 * d.stats().steps / 2);  // everything is integrated
}

TEST_CASE("run.sleep_periods sets the automatic quiet time in slowest ringing periods", "[deposition]") {
  // The automatic sleep time is sleep_periods × the slowest ringing period: the same run as that time given
  // explicitly, and a different one from the default's one period.
  SceneConfig two = small_scene(30);
  two.run.sleep_periods = 2.0;
  resolve(two);
  SceneConfig explicit_time = small_scene(30);
  explicit_time.run.sleep_time = 2.0 * Deposition(explicit_time).time_scales().slowest_ringing;
  resolve(explicit_time);
  REQUIRE(small_scene(30).run.sleep_periods == 1.0);
  Deposition a(two), b(explicit_time), c(small_scene(30));
  REQUIRE(a.run());
  REQUIRE(b.run());
  REQUIRE(c.run());
  CHECK(same_state(a, b));
  CHECK_FALSE(same_state(a, c));
  CHECK(c.stats().particle_steps < a.stats().particle_steps);  // shorter quiet time, fewer steps before sleeping
}

TEST_CASE("similar scenes give the same packing in units of r_p: Ad, omega/(E R), the weight number and dU kept",
          "[deposition][similarity]") {
  // Case e's Ad = 0.96 at two sizes (docs/deposition.md, "Gravity and the 50 um packings"): r_p = 10 um at
  // U0 = 1.118 m/s, E = 1e8 Pa, g = 9.81 m/s², against r_p x 5 with U0 / sqrt(5) (Ad = omega/(2 rho U0² R) kept), E / 5
  // (omega/(E R) kept) and g / 25 (the weight over the rolling yield, rho g r_p² / (omega theta_crit), and
  // g H / U0² kept). Every other scale of the engine is relative (L, H, the skin in r_p, dt in contact periods, the
  // sleep energy in yield energies, the quiet time in ringing periods), so the two runs are one dimensionless
  // motion: positions / r_p agree up to rounding, amplified by the contacts. A constant typed in SI anywhere in
  // the engine (a length, a speed, an acceleration) would break it. Many impacts rebound here (the rebound
  // flights, the snap-off, the rolling and sliding limits all take part).
  SceneConfig small = small_scene(12, 2), big = small_scene(12, 2);
  small.particle.radius = 1e-5;
  small.deposition.velocity = std::sqrt(1.25);
  big.particle.radius = 5e-5;
  big.deposition.velocity = 0.5;
  big.material.youngs_modulus = 2e7;
  big.deposition.gravity = 9.81 / 25.0;
  for (auto* c : {&small, &big}) {
    c->material.work_of_adhesion = 0.03;
    c->deposition.box_length = 0.0;      // 20 r_p
    c->deposition.release_height = 0.0;  // 4 L
    c->run.max_time = 0.0;
    resolve(*c);
  }
  Deposition a(small), b(big);
  REQUIRE(a.run());
  REQUIRE(b.run());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    worst = std::max(worst, (a.particles().x[i] / 1e-5 - b.particles().x[i] / 5e-5).norm());
  INFO("largest difference of x / r_p " << worst << "; steps " << a.stats().steps << " and " << b.stats().steps);
  // Measured 2.6e-6 r_p at 12 particles, the same steps; rounding alone gives 4e-15 r_p with up to 3 particles
  // (one contact at a time), 2.8e-8 with 6: the contacts amplify it. A broken similarity moves particles by r_p.
  CHECK(worst < 1e-4);
  CHECK(a.stats().steps == b.stats().steps);
  // Against the same big scene at g = 9.81 m/s² (only the weight number and dU differ): another packing.
  big.deposition.gravity = 9.81;
  big.run.max_time = 0.0;
  resolve(big);
  Deposition c(big);
  REQUIRE(c.run());
  double apart = 0.0;
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    apart = std::max(apart, (a.particles().x[i] / 1e-5 - c.particles().x[i] / 5e-5).norm());
  INFO("at 9.81 m/s²: " << apart);
  CHECK(apart > 1e-3);
}

TEST_CASE("a non-adhesive (Hertz) deposition comes to rest, with sleep thresholds from the Hertz law", "[deposition]") {
  // The paper's law without adhesion has no F_C and no rolling resistance: spheres set rolling on the floor roll
  // until they jam, which 40 spheres on a floor of 5 x 5 diameters cannot; with rolling friction they stop
  // (docs/physics.md, "Rolling friction"). Stream release: a sequential one waits ~0.5 s of simulated time per
  // sphere for its spin about the contact normal to die down (docs/deposition.md).
  SceneConfig c;
  for (const char* s : {"contact.model=hertz", "material.work_of_adhesion=0", "particle.radius=5e-5",
                        "deposition.velocity=1", "deposition.count=40", "deposition.box_length=5e-4",
                        "deposition.mode=stream", "material.rolling_friction=0.05"})
    apply_override(c, s);
  resolve(c);
  Deposition d(c);
  REQUIRE(d.run());
  CHECK(d.released() == 40);
  // No tension without adhesion: every contact force is repulsive.
  const auto contacts = d.contacts();
  REQUIRE(!contacts.empty());
  for (const auto& k : contacts) CHECK(k.elastic_normal_force >= 0.0);
  // The sleep speed comes from the Hertz energies under the particle's weight W = m g (sleep.hpp), far below the
  // 1e-3 U0 the JKR energies' absence once fell back to: (2/5) W δ_W is ~1e-17 J for 50 um at E = 1e8 Pa.
  const double m = c.particle.mass(), W = m * c.deposition.gravity;
  const contact::PairConstants pp = contact::make_pair(c.material, c.particle, c.particle);
  const double delta_W = std::pow(3.0 * W / (4.0 * pp.E * std::sqrt(pp.R)), 2.0 / 3.0);
  const double lift = 0.4 * W * delta_W;
  CHECK(d.sleep_rule().speed <= std::sqrt(2.0 * c.run.sleep_energy_fraction * lift / m) * (1.0 + 1e-12));
  CHECK(d.sleep_rule().speed > 0.0);
  CHECK(d.sleep_rule().speed < 1e-3 * c.deposition.velocity);
  CHECK(d.sleep_rule().wake_force == Approx(c.run.wake_force_fraction * W).epsilon(1e-12));
}

TEST_CASE("the pair loop on threads gives the same bits as on one", "[deposition][threads]") {
  // A stream of 100 spheres in a box of 10 r_p: from the first landings on, more than the 64 listed pairs from
  // which a pass goes on threads. Stopped at 10 ms (about 5e4 passes, most of them threaded).
  SceneConfig one = stream_50um(100, 10.0, 40.0);
  resolve(one);
  SceneConfig two = one;
  two.run.threads = 2;
  Deposition a(one), b(two);
  a.stop_at(0.01);
  b.stop_at(0.01);
  a.run();
  b.run();
  CHECK(a.threaded_passes() == 0);
  INFO(b.threaded_passes() << " of " << b.stats().steps << " passes threaded");
  CHECK(b.threaded_passes() > 1000);
  CHECK(a.stats().contact_evaluations == b.stats().contact_evaluations);
  CHECK(a.stats().wake_ups == b.stats().wake_ups);
  CHECK(same_state(a, b));
}

TEST_CASE("run.threads outside 1..64 is refused", "[deposition][threads]") {
  SceneConfig c = small_scene(10);
  for (std::int64_t n : {0, -1, 65}) {
    c.run.threads = n;
    CHECK_THROWS_WITH(resolve(c), Catch::Contains("run.threads") && Catch::Contains("[1, 64]"));
  }
}

TEST_CASE("a particle touching nothing beside a flight does not take off (no take-off/landing thrash)",
          "[deposition][flight][rigid]") {
  // The corner bench scene (docs/benchmarks.md, "The random-close corner"): a stream of 100 spheres at Ad = 0.04 in
  // a box of 10 r_p, released 4 r_p above the packing, to 40 ms. The flights are not in the cell grid, so the
  // obstacle test of a take-off does not see them: a particle touching nothing beside a flight would fly, be due at
  // once (the other flight within reach) and land, step after step, each landing with a list build. With rigid
  // flights on, that took 4.9 times the list builds of the same run without them (39 892 against 8127); a take-off
  // now also needs three skins to every flight, and what is left (1.8 times) is the builds of the rigid flights
  // themselves, 322 of them (4 with the thrash).
  auto builds = [](bool rigid) {
    SceneConfig c = stream_50um(100, 10.0, 4.0);
    c.run.seed = 1;
    c.run.rigid_flight = rigid;
    resolve(c);
    Deposition d(c);
    d.stop_at(0.04);
    d.run();
    return std::pair{d.stats().list_builds, d.stats().rigid_flights};
  };
  const auto [with_rigid, rigid_count] = builds(true);
  const auto [without_rigid, none] = builds(false);
  INFO(with_rigid << " list builds with rigid flights (" << rigid_count << " of them), " << without_rigid
                  << " without");
  CHECK(none == 0);
  CHECK(rigid_count > 0);  // the rigid flights are in the run, so the test can see the thrash
  CHECK(static_cast<double>(with_rigid) < 3.0 * static_cast<double>(without_rigid));
}

// The adaptive step (run.max_step_ratio, core/step_size.hpp): a sphere of r_p = 50 µm at 1 m/s falls on the floor
// and rebounds (ω = 0.1 mJ/m²: e ≈ 0.5), integrated all the way (flights off), so only the pass's threat test
// (a particle falling to the floor within the horizon) brings the step back to dt0 before the contact is made.
// The rebound is then the fixed step's, to the phase of the step grid at the contact (measured: 3e-4 relative);
// without the threat test the impact starts at the long step and the rebound is off by 3.7 % (shown once).
TEST_CASE("the adaptive step integrates an impact at the fixed step and the flight before it at a longer one",
          "[deposition][adaptive]") {
  auto scene = [](double ratio) {
    SceneConfig c = stream_50um(1, 10.0, 40.0);
    c.material.work_of_adhesion = 1e-4;
    c.run.analytic_flight = false;
    c.run.max_step_ratio = ratio;
    resolve(c);
    return c;
  };
  auto rebound = [](Deposition& d) {  // the first upward speed after the impact, and the steps to it
    const double r = 5e-5;
    for (double t = 2e-5;; t += 2e-5) {
      d.stop_at(t);
      d.run();
      const auto& p = d.particles();
      if (p.v[0].z() > 0.0 && p.x[0].z() > 1.5 * r) return std::pair(p.v[0].z(), d.stats().steps);
      REQUIRE(t < 0.05);
    }
  };
  Deposition fixed(scene(1.0)), adaptive(scene(8.0));
  const auto [v_fixed, steps_fixed] = rebound(fixed);
  const auto [v_adaptive, steps_adaptive] = rebound(adaptive);
  CHECK(v_fixed > 0.3);  // e ≈ 0.5 of the ~1 m/s impact
  CHECK(std::abs(v_adaptive / v_fixed - 1.0) < 1e-3);
  CHECK(steps_adaptive < steps_fixed / 3);  // the 2 mm fall at up to 8 dt0
  CHECK(adaptive.mean_step_ratio() > 3.0);
  CHECK(fixed.mean_step_ratio() == Approx(1.0).epsilon(1e-9));
  CHECK(adaptive.time_step() == fixed.time_step());  // dt0 itself does not change
}

TEST_CASE("run.max_step_ratio outside 1..64, or with a lid, is refused", "[deposition][adaptive]") {
  auto key_of = [](double ratio, double lid) {
    SceneConfig c = stream_50um(1, 10.0, 4.0);
    c.run.max_step_ratio = ratio;
    c.deposition.lid_height = lid;
    try {
      resolve(c);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  CHECK(key_of(1.0, 0.0) == "no error");
  CHECK(key_of(64.0, 0.0) == "no error");
  CHECK(key_of(0.5, 0.0) == "run.max_step_ratio");
  CHECK(key_of(65.0, 0.0) == "run.max_step_ratio");
  CHECK(key_of(std::nan(""), 0.0) == "run.max_step_ratio");
  CHECK(key_of(4.0, 20.0 * 5e-5) == "run.max_step_ratio");
  CHECK(key_of(1.0, 20.0 * 5e-5) == "no error");
}

// run.patch_lists (docs/deposition.md, "Neighbours"): with weak adhesion, r_p = 50 um, ω = 0.1 mJ/m² (F_C ≈ mg), a
// stream at 2 m/s, particles fall asleep, wake and take off while others move, and those changes patch the list.
// The run comes to rest above the floor, repeats to the bit, and differs from the rebuilt run's bits (the forces
// are summed in another order). (How many builds the patches save depends on what else triggers them: motion
// beyond skin/2 and landings dominate a bed of a few dozen, the sleep-wake churn one of a thousand;
// docs/benchmarks.md.)
TEST_CASE("patched pair lists: a creeping corner stream comes to rest, repeatably", "[deposition][pairlist]") {
  SceneConfig c = stream_50um(25, 10, 4);
  c.material.work_of_adhesion = 1e-4;
  c.deposition.velocity = 2.0;
  SceneConfig patched = c;
  patched.run.patch_lists = true;
  resolve(c);
  resolve(patched);
  Deposition rebuilt(c), a(patched), b(patched);
  REQUIRE(rebuilt.run());
  REQUIRE(a.run());
  REQUIRE(b.run());
  CHECK(same_state(a, b));
  CHECK_FALSE(same_state(a, rebuilt));
  CHECK(rebuilt.list_patches() == 0);
  CHECK(a.list_patches() > 100);
  for (std::size_t i = 0; i < a.particles().size(); ++i) CHECK(a.particles().x[i].z() > 0.0);
}
