// The energy budget of the deposition engine closes (docs/deposition.md, "Energy budget"): small scenes with
// every dissipation mechanism at work, to tight tolerances; the accounting does not change the dynamics and
// survives a checkpoint.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/scene/config.hpp"
#include "dem/scene/deposition.hpp"
#include "tests/support/scenes.hpp"

using namespace adem;
using namespace adem::scene;
using adem::test::make_scene;

namespace {

EnergyBudget run_budget(const std::vector<std::string>& sets) {
  Deposition dep(make_scene(sets));
  REQUIRE(dep.run());
  return dep.energy();
}

}  // namespace

TEST_CASE("energy budget: one particle on the adhesive floor, sticking and rebounding", "[energy]") {
  // 1 µm sphere on the JKR floor: at 0.5 m/s it sticks (dashpot + JKR hysteresis + the springs as it settles);
  // at 5 m/s it rebounds, breaks the neck (W = U(-δ_C) booked at snap-off), flies and lands again.
  for (const char* u0 : {"0.5", "5"}) {
    const EnergyBudget b =
        run_budget({"deposition.count=1", std::string("deposition.velocity=") + u0, "run.time_step_fraction=0.02"});
    INFO("U0 = " << u0 << " m/s, residual " << b.relative_residual());
    CHECK(b.counters.normal_damping > 0.0);
    CHECK(b.counters.dissipated() > 0.5 * b.counters.injected);  // it ends at rest: nearly all is gone
    // Measured -2.9e-4 (sticking) and -2.7e-4 (rebound) of the injected energy at dt = 0.02 of the shortest
    // period, second order in dt (-1.1e-3 and -7.6e-4 at 0.04, docs/deposition.md): integration error.
    CHECK(std::abs(b.relative_residual()) < 1e-3);
  }
  // The rebound breaks the floor contact: the snap-off loss is the JKR hysteresis W = 0.9355 F_C δ_C of the
  // sphere-plane pair, up to the O(dt) midpoint correction.
  const EnergyBudget rebound =
      run_budget({"deposition.count=1", "deposition.velocity=5", "run.time_step_fraction=0.02"});
  CHECK(rebound.counters.jkr_hysteresis > 0.0);
}

TEST_CASE("energy budget: a 20-particle deposition closes and converges with the time step", "[energy]") {
  const std::vector<std::string> base = {"deposition.count=20", "run.seed=3"};
  auto with = [&](const char* extra) {
    auto s = base;
    s.emplace_back(extra);
    return run_budget(s);
  };
  const EnergyBudget coarse = with("run.time_step_fraction=0.02");
  const EnergyBudget fine = with("run.time_step_fraction=0.01");
  INFO("residual " << coarse.relative_residual() << " at dt, " << fine.relative_residual() << " at dt/2");
  // Every mechanism takes part: dashpots, plastic rolling, the springs' stiffening.
  CHECK(coarse.counters.normal_damping > 0.0);
  CHECK(coarse.counters.sliding_damping > 0.0);
  CHECK(coarse.counters.rolling_damping > 0.0);
  CHECK(coarse.counters.rolling_plastic > 0.0);
  CHECK(coarse.counters.twisting_damping > 0.0);
  CHECK(coarse.now.stored_normal < 0.0);  // settled JKR contacts sit in the adhesive well
  // Measured -2.3e-4 and -5.0e-5 (ratio 0.22): second order in dt, as without sleeping. Before the mirrored
  // sliding spring of a pair seen from its larger index (deposition.cpp) was fixed, a neighbour falling asleep or
  // waking reversed the tangential force and left a part first order in dt: -1.86e-3 and -8.7e-4.
  CHECK(std::abs(coarse.relative_residual()) < 4e-4);
  CHECK(std::abs(fine.relative_residual()) < 0.35 * std::abs(coarse.relative_residual()));
}

TEST_CASE("energy budget: without sleeping the 20-particle budget closes at second order in dt", "[energy]") {
  const EnergyBudget coarse =
      run_budget({"deposition.count=20", "run.seed=3", "run.sleep=false", "run.time_step_fraction=0.02"});
  const EnergyBudget fine =
      run_budget({"deposition.count=20", "run.seed=3", "run.sleep=false", "run.time_step_fraction=0.01"});
  INFO("residual " << coarse.relative_residual() << " at dt, " << fine.relative_residual() << " at dt/2");
  CHECK(coarse.counters.sliding_slip != 0.0);  // the limits act
  CHECK(coarse.counters.rolling_plastic > 0.0);
  // Measured -2.0e-4 and -4.5e-5 (ratio 0.23; Verlet's O(dt²) gives 0.25).
  CHECK(std::abs(coarse.relative_residual()) < 4e-4);
  CHECK(std::abs(fine.relative_residual()) < 0.35 * std::abs(coarse.relative_residual()));
}

TEST_CASE("energy budget: the accounting does not change the dynamics and survives a checkpoint", "[energy]") {
  SceneConfig on = make_scene({"deposition.count=20", "run.seed=5"});
  SceneConfig off = on;
  off.run.energy_budget = false;
  Deposition a(on), b(off);
  REQUIRE(a.run());
  REQUIRE(b.run());
  for (std::size_t i = 0; i < a.particles().size(); ++i) REQUIRE(a.particles().x[i] == b.particles().x[i]);
  CHECK(b.energy().counters.injected == 0.0);

  const auto file = std::filesystem::temp_directory_path() / "adem-test-energy-checkpoint.bin";
  a.save(file);
  Deposition c(on);
  c.load(file);
  std::filesystem::remove(file);
  const EnergyBudget ea = a.energy(), ec = c.energy();
  CHECK(ec.counters.injected == ea.counters.injected);
  CHECK(ec.counters.normal_damping == ea.counters.normal_damping);
  CHECK(ec.counters.rolling_plastic == ea.counters.rolling_plastic);
  CHECK(ec.counters.sleep == ea.counters.sleep);
  CHECK(ec.residual() == ea.residual());
}

TEST_CASE("energy budget: rigid flights of bound clusters (the Ad = 0.004 corner) keep it closed", "[energy][rigid]") {
  // 1 um spheres at 10 m/s on w = 1 mJ/m^2: impacts knock particles off the floor as dimers and trimers, which
  // fly for milliseconds as rigid bodies. Their motion is exact; the relative motion dropped at take-off is
  // booked with the sleepers' (counters.sleep).
  // 20 particles: 6, 9 and 12 rigid flights for seeds 1-3 (8 particles gave none or a few, depending on the
  // last bits of the trajectory).
  const std::vector<std::string> corner = {"deposition.count=20", "particle.radius=1e-6", "deposition.velocity=10",
                                           "material.work_of_adhesion=0.001"};
  Deposition dep(make_scene(corner));
  REQUIRE(dep.run());
  CHECK(dep.stats().rigid_flights > 0);
  const EnergyBudget b = dep.energy();
  // Measured -5.9e-4 of the injected energy (default step; -5.6e-4 for seed 2, -4.5e-4 for seed 3): the
  // integration error of a 20-particle scene.
  INFO("rigid flights " << dep.stats().rigid_flights << ", residual " << b.relative_residual());
  CHECK(std::abs(b.relative_residual()) < 1e-3);
  CHECK(b.counters.sleep > 0.0);
}

TEST_CASE("energy budget: another gravity (deposition.gravity) is used by the flights, the forces and the budget", "[energy]") {
  // One rebounding release (5 m/s) and a 20-particle sticking deposition at g = 2 m/s²: the release and rebound
  // flights are analytic parabolas under g, the integrated steps feel m·g, the budget books m·g·z. Had any of them
  // kept 9.81 m/s², the hand-over from flight to integration would change the energy by m·Δg·z and the budget
  // would not close (m·(9.81 - 2)·z is 0.5 % of ½mU0² at z = 80 µm for the 0.5 m/s releases).
  const EnergyBudget one = run_budget(
      {"deposition.count=1", "deposition.velocity=5", "deposition.gravity=2", "run.time_step_fraction=0.02"});
  INFO("one rebounding particle: residual " << one.relative_residual());
  CHECK(one.counters.jkr_hysteresis > 0.0);  // it rebounded and landed again
  CHECK(std::abs(one.relative_residual()) < 1e-3);
  const EnergyBudget many =
      run_budget({"deposition.count=20", "run.seed=3", "deposition.gravity=2", "run.time_step_fraction=0.02"});
  const EnergyBudget earth = run_budget({"deposition.count=20", "run.seed=3", "run.time_step_fraction=0.02"});
  INFO("20 particles: residual " << many.relative_residual() << " at g = 2, " << earth.relative_residual() << " at 9.81");
  CHECK(std::abs(many.relative_residual()) < 4e-4);
  // The injected energy is ½mU0² + m·g·z per release: less potential energy at the lower g.
  CHECK(many.counters.injected < earth.counters.injected);
}
