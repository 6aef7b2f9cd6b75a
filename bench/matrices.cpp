#include "bench/matrices.hpp"

#include <algorithm>
#include <sstream>

#include "dem/scene/config.hpp"

namespace adem::bench {

bool has_stiffness_key() {
  const auto keys = scene::key_descriptions();
  return std::any_of(keys.begin(), keys.end(), [](const auto& k) { return k.first == stiffness_key; });
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

namespace {

// The bench scenes' box: tall and narrow (L = 10 r_p), so that a few dozen particles already give a packing several
// diameters high, with a low release height (H = 4 r_p) so that the integrated flights of the full runs stay
// affordable (the skips' physics does not depend on the height). r: the particle radius of the scene.
std::vector<std::string> narrow_box(double r, int count) {
  return {"deposition.count=" + std::to_string(count), "deposition.box_length=" + num(10.0 * r),
          "deposition.release_height=" + num(4.0 * r)};
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

// Time-step fraction of the reference: half the default's. Its convergence is part of the table (the `full` row,
// sleep and flight off at the default step, against it; docs/benchmarks.md also compares it with a quarter step).
// Seeds: a skip run and the reference diverge chaotically, so the error of a setting is a difference of ensemble
// means whose standard error is ~0.15/sqrt(n) in Z and ~0.015/sqrt(n) in phi for this 50-particle scene; 64 seeds
// resolve the goals (0.05, 0.005) to about half of themselves.
Matrix settings_matrix(bool quick) {
  Matrix m;
  const scene::SceneConfig defaults;
  const double f0 = defaults.run.time_step_fraction;
  const double e0 = defaults.run.sleep_energy_fraction;
  const double w0 = defaults.run.wake_force_fraction;
  const double s0 = defaults.run.skin;
  const double p0 = defaults.run.sleep_periods;
  m.scene = narrow_box(defaults.particle.radius, quick ? 24 : 50);
  m.reference = {"run.sleep=false", "run.analytic_flight=false",
                 "run.time_step_fraction=" + num(0.5 * f0)};
  m.seeds = quick ? 2 : 64;
  m.case_a = !quick;
  m.settings.push_back({"default", "sleep + analytic flight, dt fraction " + num(f0), {}, true});
  m.settings.push_back({"full",
                        "sleep off, flight off, dt fraction " + num(f0),
                        {"run.sleep=false", "run.analytic_flight=false"},
                        false});
  m.settings.push_back({"no-sleep", "analytic flight only", {"run.sleep=false"}, false});
  m.settings.push_back({"no-flight", "sleeping only", {"run.analytic_flight=false"}, false});
  m.settings.push_back(
      {"dt*2", "time-step fraction " + num(2 * f0), {"run.time_step_fraction=" + num(2 * f0)}, false});
  m.settings.push_back({"sleep-energy*10",
                        "sleep below " + num(10 * e0) + " x the yield energy",
                        {"run.sleep_energy_fraction=" + num(10 * e0)},
                        false});
  // Reduced stiffness (E/k with the compensating rescaling of the adhesion and resistances), when the scene has
  // the key.
  const bool reducible = has_stiffness_key();
  for (double k : quick ? std::vector<double>{10.0} : std::vector<double>{10.0, 100.0})
    if (reducible)
      m.settings.push_back({"stiffness/" + num(k),
                            "E/" + num(k) + " with the rescaling rule of " + stiffness_key,
                            {stiffness_key + ("=" + num(k))},
                            false});
  if (quick) return m;
  m.settings.push_back({"jkr-closed",
                        "a(delta) in closed form at every evaluation (default: Newton from the previous root)",
                        {"run.jkr_solver=closed"},
                        false});
  m.settings.push_back(
      {"dt*1.5", "time-step fraction " + num(1.5 * f0), {"run.time_step_fraction=" + num(1.5 * f0)}, false});
  m.settings.push_back(
      {"dt*0.5", "time-step fraction " + num(0.5 * f0), {"run.time_step_fraction=" + num(0.5 * f0)}, false});
  // No dt*3 or dt*4: from a fraction of about 0.12 of the shortest contact period on, some packings never come
  // to rest (2 of 4 seeds of this scene at 0.12, none at 0.16, in 120 s each, against 0.1 s at 0.04;
  // docs/physics.md, "Time step").
  m.settings.push_back({"sleep-energy*0.1",
                        "sleep below " + num(0.1 * e0) + " x the yield energy",
                        {"run.sleep_energy_fraction=" + num(0.1 * e0)},
                        false});
  m.settings.push_back(
      {"sleep-time*0.5", "quiet for " + num(0.5 * p0) + " slowest ringing periods (default " + num(p0) + ")",
       {"run.sleep_periods=" + num(0.5 * p0)}, false});
  m.settings.push_back(
      {"sleep-time*2", "quiet for " + num(2 * p0) + " slowest ringing periods (default " + num(p0) + ")",
       {"run.sleep_periods=" + num(2 * p0)}, false});
  m.settings.push_back({"wake*0.25",
                        "wake at a force change of " + num(0.25 * w0) + " F_C",
                        {"run.wake_force_fraction=" + num(0.25 * w0)},
                        false});
  m.settings.push_back({"wake*2.5",
                        "wake at a force change of " + num(2.5 * w0) + " F_C",
                        {"run.wake_force_fraction=" + num(2.5 * w0)},
                        false});
  m.settings.push_back(
      {"skin*0.5", "neighbour skin " + num(0.5 * s0) + " r_p", {"run.skin=" + num(0.5 * s0)}, false});
  m.settings.push_back({"skin*3", "neighbour skin " + num(3 * s0) + " r_p", {"run.skin=" + num(3 * s0)}, false});
  // The adaptive step between impacts (docs/deposition.md "Integration"): dt0 at every impact, up to 8 dt0 between.
  m.settings.push_back({"adaptive-step", "the adaptive time step, up to 8 dt0 (run.max_step_ratio)",
                        {"run.max_step_ratio=8"}, false});
  // The pair list patched by sleep, take-off and wake instead of rebuilt (docs/deposition.md "Neighbours").
  m.settings.push_back({"patch-lists", "sleep, take-off and wake patch the pair list (run.patch_lists)",
                        {"run.patch_lists=true"}, false});
  return m;
}

namespace {

// The rows the rebounding and the dense scene run: the sticking matrix's own (one definition, so that the combined
// front compares like with like) that change the collision itself (the time step, the reduced stiffness), the
// sleep, skin and flight settings that were cheaper than the defaults in the sticking scene, sleep-time*2, the
// adaptive step and the patched pair list.
std::vector<Setting> shared_rows(bool quick) {
  std::vector<std::string> names = {"default", "dt*2", "stiffness/10"};
  if (!quick)
    names = {"default", "dt*1.5", "dt*2", "stiffness/10", "no-flight", "sleep-energy*10", "sleep-time*0.5",
             "sleep-time*2", "skin*0.5", "adaptive-step", "patch-lists"};
  std::vector<Setting> rows;
  const Matrix sticking = settings_matrix(false);
  for (const auto& name : names)
    for (const auto& st : sticking.settings)
      if (st.name == name) rows.push_back(st);
  return rows;
}

}  // namespace

// The rebounding regime: what the sticking scene of `settings` cannot measure. Case e's material and speed
// (r_p = 10 µm, U0 = 1.118 m/s, ω = 30 mJ/m², Ad = 0.96; Table 3), where most impacts rebound and a packing's φ and
// Z depend on the restitution; the same narrow box (N = 50, L = 10 r_p) and low release height. The reference is
// converged in the time step (half the default fraction) with the skips on and quiet for twice the default time:
// a full reference here (sleep off: every settled particle integrated through rebound flights of tenths of a
// second) costs more than 10 minutes per seed, and what the skips cost is the `settings` matrix's measurement.
// The rows: shared_rows. The packings of one seed diverge completely after the first rebounds, so φ and Z are
// ensemble means: at N = 50 one packing scatters by σ_φ ≈ 0.05, σ_Z ≈ 0.2, and 512 seeds bring the standard error
// of a difference to ≈ 0.003 in φ and 0.012 in Z, about half the goals.
Matrix rebound_matrix(bool quick) {
  Matrix m;
  const scene::SceneConfig defaults;
  const double f0 = defaults.run.time_step_fraction;
  const double r = 10.0 * defaults.particle.radius;  // 10 µm
  m.scene = joined({"particle.radius=" + num(r), "deposition.velocity=1.118"}, narrow_box(r, quick ? 24 : 50));
  // The reference's quiet time is twice the default's (what sleep-time*2 measures on the sticking scene against
  // a reference without sleeping), so that the default's own sleep rule is part of its error here too.
  m.reference = {"run.time_step_fraction=" + num(0.5 * f0),
                 "run.sleep_periods=" + num(2.0 * defaults.run.sleep_periods)};
  m.seeds = quick ? 2 : 512;
  m.case_a = false;
  m.settings = shared_rows(quick);
  return m;
}

// The adhesion-controlled regime between the two: case c's particle and speed (r_p = 10 µm, U0 = 0.5 m/s,
// ω = 30 mJ/m², Ad = 4.8; Table 3), where impacts stick but the captured particle rolls and slides into place, so
// that φ (0.35–0.47 over E = 1e7–1e10 Pa, docs/parameters.md) depends on how it comes to rest. A sleep rule that
// is accurate where every impact sticks at first contact can freeze these particles too early: sleeping below
// 10× the default energy packs Ad = 4.8 about 0.005 denser (pooled over four measurements, docs/benchmarks.md),
// which the other two scenes do not see and 64 seeds of this one alone do not resolve. N = 100 in the same narrow
// box and low release height (a packing ~6 d high); the reference is the sticking scene's full run (sleep and
// analytic flight off, half the default step): at N = 100 it integrates ~2.6e8 particle-steps, and a packing
// scatters by σ_φ ≈ 0.027, σ_Z ≈ 0.13, so 64 seeds give a standard error of a difference of ≈ 0.0047 in φ and
// 0.023 in Z (the runs of a seed diverge: hardly a sharper paired error).
Matrix dense_matrix(bool quick) {
  Matrix m;
  const scene::SceneConfig defaults;
  const double r = 10.0 * defaults.particle.radius;  // 10 µm; U0 is the default 0.5 m/s
  m.scene = joined({"particle.radius=" + num(r)}, narrow_box(r, quick ? 24 : 100));
  m.reference = settings_matrix(false).reference;
  m.seeds = quick ? 2 : 64;
  m.case_a = false;
  m.settings = shared_rows(quick);
  return m;
}

// The random-close corner (Ad < 0.1), where the figures release a stream (docs/reproduction.md, "The protocol and
// the reading of the slab"): the quick grid's lowest-Ad point, r_p = 50 µm, U0 = 1 m/s, ω = 5 mJ/m² (Ad = 0.04),
// in stream release, N = 100 in L = 10 r_p (a packing ~4 d high) with the low release height of the other scenes.
// Impacts here are captured but the weak adhesion lets the packing creep and the bed is woken again and again, so
// the sleep rule, the analytic and the rigid flights are measured where they act least alike to the sticking
// scene. The reference is the sticking scene's full run (sleep and flights off, half the default step); at
// N = 50 it costs about 2.2 times a default run (12.8 s against 5.8 s, one seed). The rows: shared_rows (the
// adaptive step among them), with the rigid flights off as a row of its own.
Matrix corner_matrix(bool quick) {
  Matrix m;
  const scene::SceneConfig defaults;
  const double r = 50.0 * defaults.particle.radius;  // 50 µm
  m.scene = joined({"particle.radius=" + num(r), "deposition.velocity=1", "material.work_of_adhesion=0.005",
                    "deposition.mode=stream"},
                   narrow_box(r, quick ? 24 : 100));
  m.reference = settings_matrix(false).reference;
  m.seeds = quick ? 2 : 64;
  m.case_a = false;
  m.phi_reading = "surface";
  m.settings = shared_rows(quick);
  m.settings.push_back({"no-rigid-flight", "single analytic flights only (no rigid flights of bound clusters)",
                        {"run.rigid_flight=false"}, false});
  return m;
}

}  // namespace adem::bench
