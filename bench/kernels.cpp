// Kernel figures of the deposition engine (Google Benchmark):
//   - the JKR inversion a(δ) alone: the closed-form quartic root (jkr::contact_radius_ratio) and Newton from the
//     previous step's root (jkr::contact_radius_root, what the engine runs for a contact it follows);
//   - one full contact evaluation (kinematics + the composite of model.hpp: normal, dashpot, sliding, rolling,
//     twisting, assembly), JKR and Hertz, for pairs in contact over a spread of overlaps and velocities;
//   - one particle update: the per-particle work of the velocity-Verlet step of the engine (half kick, drift
//     with the periodic wrap, the skin check of the neighbour list, second half kick) on structure-of-arrays
//     storage laid out as core::ParticleStore;
//   - the whole engine per integrated particle-step: a small deposition scene run end to end, CPU time divided by
//     the particle-steps it integrated (contacts, lists, sleep bookkeeping included);
//   - memory per particle (the SoA rows of core::ParticleStore) and per contact (a core::ContactTable record,
//     measured as the heap growth of the table per inserted pair, hash node and buckets included);
//   - the pair loop serial against two OpenMP threads, over 4 to 4096 pairs a step (where two cores would pay).
// Run: build-dir/bench/adem_kernels [--benchmark_filter=...]; the figures are in docs/benchmarks.md.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "dem/contact/jkr.hpp"
#include "dem/contact/model.hpp"
#include "dem/contact/pair.hpp"
#include "dem/core/box.hpp"
#include "dem/core/cell_grid.hpp"
#include "dem/core/contact_table.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/force_pass.hpp"
#include "dem/core/integrator.hpp"
#include "dem/core/particles.hpp"
#include "dem/scene/config.hpp"
#include "dem/scene/deposition.hpp"

namespace {

using namespace adem;

constexpr std::size_t samples = 4096;  // a power of two: the sample index wraps with a mask

// The time step of the paper's case a, as the engine derives it from the contact time scales.
double case_a_dt() {
  scene::SceneConfig cfg;
  scene::resolve(cfg);
  return scene::Deposition(cfg).time_step();
}

contact::PairConstants case_a_pair() {
  const scene::SceneConfig cfg;
  return contact::make_pair(cfg.material, cfg.particle, cfg.particle);
}

// a(δ) alone, for d = δ/δ_C uniform on the stable branch [-1, 10] (necks, the zero-load state near d = 1.2 and
// compressed contacts).
void BM_JkrInversion(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 10.0);
  std::vector<double> d(samples);
  for (double& x : d) x = u(rng);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(contact::jkr::contact_radius_ratio(d[k]));
    k = (k + 1) & (samples - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_JkrInversion);

// The same, latency-bound: each input depends on the previous result (as in the engine, where a(δ) feeds the
// rest of the contact composite), so the out-of-order core cannot overlap successive inversions.
void BM_JkrInversionLatency(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 10.0);
  std::vector<double> d(samples);
  for (double& x : d) x = u(rng);
  std::size_t k = 0;
  double x = 0.0;
  for (auto _ : state) {
    x = contact::jkr::contact_radius_ratio(d[k] + 1e-300 * x);  // adds nothing, but waits for x
    k = (k + 1) & (samples - 1);
  }
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_JkrInversionLatency);

// a(δ) as the engine solves it for a contact followed step by step (jkr::contact_radius_root): Newton from the
// root of the previous evaluation, along d = 4.5 + 5.5·sin(2πk/4096) (steps of up to 0.2 % in a, a contact
// moving fast; a settled one changes by ~1e-9 a step and needs one Newton step). Each input waits for the
// previous result, as the closed-form latency figure above.
void BM_JkrInversionFollowed(benchmark::State& state) {
  std::vector<double> d(samples);
  for (std::size_t k = 0; k < samples; ++k) d[k] = 4.5 + 5.5 * std::sin(2.0 * contact::pi * static_cast<double>(k) / samples);
  std::size_t k = 0;
  double y = 0.0;
  for (auto _ : state) {
    y = contact::jkr::contact_radius_root(d[k], y);
    k = (k + 1) & (samples - 1);
  }
  benchmark::DoNotOptimize(y);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_JkrInversionFollowed);

// Pairs in contact: overlaps uniform in [-δ_C, 3δ_C] (JKR) or [0, 3δ_C] (Hertz), speeds up to U0 = 0.5 m/s and
// spins up to U0/r_p in random directions, as in a settling packing.
struct PairSample {
  Vec3 d, v_i, v_j, w_i, w_j;
  double dist;
};

std::vector<PairSample> pair_samples(const contact::PairConstants& pc, double delta_lo) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto dir = [&] {
    Vec3 x(u(rng), u(rng), u(rng));
    while (x.squaredNorm() < 1e-6) x = Vec3(u(rng), u(rng), u(rng));
    return Vec3(x.normalized());
  };
  const double U0 = scene::SceneConfig{}.deposition.velocity;
  std::vector<PairSample> s(samples);
  for (auto& p : s) {
    const double delta = pc.delta_C * (delta_lo + (3.0 - delta_lo) * 0.5 * (u(rng) + 1.0));
    p.dist = pc.r_i + pc.r_j - delta;
    p.d = p.dist * dir();
    p.v_i = U0 * 0.5 * (u(rng) + 1.0) * dir();
    p.v_j = U0 * 0.5 * (u(rng) + 1.0) * dir();
    p.w_i = U0 / pc.r_i * 0.5 * (u(rng) + 1.0) * dir();
    p.w_j = U0 / pc.r_j * 0.5 * (u(rng) + 1.0) * dir();
  }
  return s;
}

// followed: each contact carries the a(δ) root of a previous step 1e-6 δ_C away (the engine's case); otherwise
// none (a contact's first evaluation: the closed form).
template <class Law, bool followed>
void BM_ContactEvaluation(benchmark::State& state) {
  const contact::PairConstants pc = case_a_pair();
  const Law law{};
  const bool jkr = std::is_same_v<Law, contact::JkrContact>;
  const auto s = pair_samples(pc, jkr ? -1.0 : 0.0);
  std::vector<contact::ContactHistory> h(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    h[k].in_contact = true;
    const double d = (pc.r_i + pc.r_j - s[k].dist) / pc.delta_C;
    if (followed) h[k].radius_root = std::sqrt(contact::jkr::contact_radius_ratio(d - 1e-6));
  }
  const double dt = case_a_dt();
  std::size_t k = 0;
  for (auto _ : state) {
    const PairSample& p = s[k];
    const contact::Kinematics kin = contact::sphere_sphere(p.d, p.dist, p.v_i, p.v_j, p.w_i, p.w_j, pc.r_i, pc.r_j);
    contact::ContactHistory hk = h[k];
    const contact::ContactForces f = law.evaluate(pc, kin, hk, dt);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(hk);
    k = (k + 1) & (samples - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ContactEvaluation<contact::JkrContact, true>)->Name("BM_ContactEvaluation/jkr");
BENCHMARK(BM_ContactEvaluation<contact::JkrContact, false>)->Name("BM_ContactEvaluation/jkr-first");
BENCHMARK(BM_ContactEvaluation<contact::HertzContact, false>)->Name("BM_ContactEvaluation/hertz");

// The pair loop on two cores: one iteration = one step's contact evaluations over P pairs, each written to its
// own slot (the buffered results a parallel loop needs: the engine's serial loop scatters the forces to both
// particles and inserts or erases contact records as it goes), either serially (threads = 1) or split between
// OpenMP threads (static schedule, one fork and join per step, as a parallel force loop would have). Wall time,
// since the threads' CPU times add up. The P from which two threads pay is compared in docs/benchmarks.md
// ("Threads") with the pairs the engine evaluates per step.
void BM_PairLoop(benchmark::State& state) {
  const auto n = static_cast<std::ptrdiff_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
#ifndef _OPENMP
  if (threads > 1) {
    state.SkipWithError("built without OpenMP");
    return;
  }
#endif
  const contact::PairConstants pc = case_a_pair();
  const contact::JkrContact law{};
  const auto s = pair_samples(pc, -1.0);
  std::vector<contact::ContactHistory> h(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < h.size(); ++k) {
    const PairSample& p = s[k & (samples - 1)];
    h[k].in_contact = true;
    h[k].radius_root = std::sqrt(contact::jkr::contact_radius_ratio((pc.r_i + pc.r_j - p.dist) / pc.delta_C - 1e-6));
  }
  std::vector<contact::ContactForces> out(static_cast<std::size_t>(n));
  const double dt = case_a_dt();
  auto pair = [&](std::size_t k) {
    const PairSample& p = s[k & (samples - 1)];
    const contact::Kinematics kin = contact::sphere_sphere(p.d, p.dist, p.v_i, p.v_j, p.w_i, p.w_j, pc.r_i, pc.r_j);
    contact::ContactHistory hk = h[k];  // every step starts from the same state
    out[k] = law.evaluate(pc, kin, hk, dt);
  };
  for (auto _ : state) {
    if (threads == 1) {  // the plain loop: no OpenMP runtime call at all
      for (std::ptrdiff_t k = 0; k < n; ++k) pair(static_cast<std::size_t>(k));
    } else {
#pragma omp parallel for num_threads(threads) schedule(static)
      for (std::ptrdiff_t k = 0; k < n; ++k) pair(static_cast<std::size_t>(k));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
}
BENCHMARK(BM_PairLoop)->ArgsProduct({{4, 16, 64, 256, 1024, 4096}, {1, 2}})->UseRealTime();

// The engine's per-particle step work on N active particles (one iteration = one step over all of them): the
// production integrator's kicks and drift (dem/core/integrator.hpp) and the pair list's staleness check.
void BM_ParticleUpdate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const scene::SceneConfig cfg;
  const double L = 20.0 * cfg.particle.radius, dt = case_a_dt(), skin = cfg.run.skin * cfg.particle.radius;
  const contact::PairConstants pc = contact::make_pair(cfg.material, cfg.particle, cfg.particle);
  core::ParticleStore p;
  p.resize(n);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::uint32_t> active(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    active[i] = i;
    p.x[i] = Vec3(L * u(rng), L * u(rng), L * u(rng));
    p.v[i] = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    p.f[i] = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 1e-9;
    p.t[i] = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 1e-15;
    p.inv_mass[i] = 1.0 / cfg.particle.mass();
    p.inv_inertia[i] = 1.0 / cfg.particle.moment_of_inertia();
    p.state[i] = core::State::active;
  }
  core::ForcePass pass(contact::JkrContact{}, pc, std::nullopt, skin, 1.0, n);
  core::CellGrid grid;
  grid.reset(L, L, L, 4.0 * cfg.particle.radius, n);
  for (std::uint32_t i = 0; i < n; ++i) grid.insert(i, p.x[i]);
  const core::PeriodicBox box{L, true};
  pass.build(p, active, grid, box);  // (records the reference positions)
  core::EnergyLedger ledger;         // off, as in a run without the energy budget
  const double h = 0.5 * dt;
  for (auto _ : state) {
    for (std::uint32_t i : active) {
      core::half_kick(p, i, h, ledger);
      core::drift(p, i, dt, box);
    }
    benchmark::DoNotOptimize(pass.stale(p, active, box));
    for (std::uint32_t i : active) core::half_kick(p, i, h, ledger);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_ParticleUpdate)->Arg(100)->Arg(1000);

// CPU time of this process [s] (robust against other jobs on a shared machine, unlike the wall time).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The whole engine on a small scene (N particles, L = 10 r_p, low release), per integrated particle-step.
void BM_DepositionPerParticleStep(benchmark::State& state) {
  scene::SceneConfig cfg;
  cfg.deposition.count = state.range(0);
  cfg.deposition.box_length = 10.0 * cfg.particle.radius;
  cfg.deposition.release_height = 4.0 * cfg.particle.radius;
  scene::resolve(cfg);
  double cpu = 0.0, steps = 0.0, evaluations = 0.0;
  for (auto _ : state) {
    scene::Deposition dep(cfg);
    const double t0 = cpu_seconds();
    benchmark::DoNotOptimize(dep.run());
    cpu += cpu_seconds() - t0;
    steps += static_cast<double>(dep.stats().particle_steps);
    evaluations += static_cast<double>(dep.stats().contact_evaluations);
  }
  state.counters["cpu_ns_per_particle_step"] = 1e9 * cpu / steps;
  state.counters["contact_evaluations_per_particle_step"] = evaluations / steps;
}
BENCHMARK(BM_DepositionPerParticleStep)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);

// Memory: bytes per particle of the SoA store (capacity of every row), and heap growth per contact record of the
// contact table (mallinfo2: bytes in use before and after inserting the records).
void BM_Memory(benchmark::State& state) {
  constexpr std::size_t n = 100000;
  double per_particle = 0.0, per_contact = 0.0;
  for (auto _ : state) {
    core::ParticleStore p;
    p.resize(n);
    const auto rows = [](const auto&... v) { return ((v.capacity() * sizeof(v[0])) + ...); };
    // (the rooms' own per-particle rows — the flights' start states and schedules, the pair list's reference
    // positions, the sleep policy's wake positions — come on top)
    per_particle = static_cast<double>(rows(p.x, p.v, p.w, p.f, p.t, p.radius, p.mass, p.inv_mass, p.inv_inertia,
                                            p.state, p.quiet_time, p.sleep_epoch)) /
                   static_cast<double>(n);
    const auto before = mallinfo2().uordblks;
    {
      core::ContactTable t;
      std::mt19937_64 rng(4);
      for (std::uint32_t k = 0; k < n; ++k) t.pairs[core::pair_key(k, k + 1 + static_cast<std::uint32_t>(rng() % 8))];
      const auto after = mallinfo2().uordblks;
      per_contact = static_cast<double>(after - before) / static_cast<double>(t.pairs.size());
      benchmark::DoNotOptimize(t);
    }
  }
  state.counters["bytes_per_particle"] = per_particle;
  state.counters["bytes_per_contact"] = per_contact;
  state.counters["sizeof_ContactRecord"] = static_cast<double>(sizeof(core::ContactRecord));
  state.counters["bytes_per_floor_record"] = static_cast<double>(sizeof(core::ContactRecord));
}
BENCHMARK(BM_Memory)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
