// Stress tests of the deposition engine (docs/validation.md, "Stress tests"): the extremes of the paper's
// parameter space and beyond, at reduced N where the full scene would be slow, and a perturbed packing settled
// again. Each scene must end with finite states, every particle at rest (converged), a volume fraction in
// (0, 0.74) and a bounded energy budget: an unstable integration (dt too large for a contact mode) injects energy
// without bound and shows as a residual of order 1 or more; these scenes stay within a few per mille.
// ADEM_STRESS_LONG adds the slow ones (label stress-long).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/packing.hpp"
#include "analysis/structure.hpp"
#include "dem/scene/config.hpp"
#include "dem/scene/deposition.hpp"
#include "tests/support/scenes.hpp"

using namespace adem;
using namespace adem::scene;
using adem::test::make_scene;

namespace {

double volume_fraction(const Deposition& dep) {
  analysis::Packing p;
  p.box_x = p.box_y = dep.config().deposition.box_length;
  const auto& ps = dep.particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.state[i] == core::State::active || ps.state[i] == core::State::sleeping) {
      p.position.push_back(ps.x[i]);
      p.radius.push_back(ps.radius[i]);
    }
  return analysis::slab_volume_fraction(p);
}

bool finite_state(const Deposition& dep) {
  const auto& p = dep.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.w[i].allFinite()) return false;
  return true;
}

// Runs to the end and checks the common criteria; returns the relative budget residual.
void check_scene(Deposition& dep, double residual_bound) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool converged = dep.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const EnergyBudget b = dep.energy();
  const double phi = volume_fraction(dep);
  INFO("converged " << converged << ", phi " << phi << ", residual " << b.relative_residual() << " of injected, "
                    << b.relative_to_turnover() << " of the turnover, wall " << wall
                    << " s, simulated " << dep.time() << " s");
  CHECK(finite_state(dep));
  CHECK(converged);
  CHECK(dep.released() == dep.config().deposition.count);
  CHECK(phi > 0.0);
  CHECK(phi < 0.74);
  CHECK(std::isfinite(b.relative_residual()));
  // Relative to the energy turnover max(E_injected, D) (energy.hpp): strong adhesion releases far more energy
  // than the releases inject.
  CHECK(std::abs(b.relative_to_turnover()) < residual_bound);
  CHECK(b.now.kinetic_translational + b.now.kinetic_rotational <= 1e-6 * b.counters.injected);  // at rest
}

void check_scene(const std::vector<std::string>& sets, double residual_bound) {
  Deposition dep(make_scene(sets));
  check_scene(dep, residual_bound);
}

}  // namespace

#ifndef ADEM_STRESS_LONG

TEST_CASE("stress: case a energy budget closes within 1 %", "[stress]") {
  // The acceptance: case a (the defaults: N = 1000, r_p = 1 µm, U0 = 0.5 m/s, ω = 30 mJ/m²), relative
  // to the injected energy. Measured -0.015 % at the default fraction 0.04 and +0.002 % at 0.02
  // (docs/deposition.md); -0.82 % at 0.02 before the sliding spring of a pair seen from its larger index was
  // mirrored (deposition.cpp), which the tighter bound guards.
  Deposition dep(make_scene({}));
  check_scene(dep, 1e-2);
  CHECK(std::abs(dep.energy().relative_residual()) < 1e-2);
  CHECK(std::abs(dep.energy().relative_residual()) < 1e-3);
}

TEST_CASE("stress: strongest adhesion, w = 250 mJ/m^2 at U0 = 0.2 m/s", "[stress]") {
  check_scene({"material.work_of_adhesion=0.25", "deposition.velocity=0.2", "deposition.count=200"}, 1e-2);
}


TEST_CASE("stress: smallest particles, r_p = 0.5 um", "[stress]") {
  check_scene({"particle.radius=0.5e-6", "deposition.count=200"}, 1e-2);
}

TEST_CASE("stress: largest particles, r_p = 50 um", "[stress]") {
  check_scene({"particle.radius=50e-6", "deposition.count=30"}, 1e-2);
}

TEST_CASE("stress: a packing perturbed at random settles again", "[stress]") {
  // Every particle moved by up to 2 % of r_p in each direction: new overlaps of up to ~5 δ_C (well inside the
  // 0.5 r_p guard) and broken necks; the packing must settle again without NaN and with the budget closed
  // (the move's energy counts as injected).
  Deposition dep(make_scene({"deposition.count=200", "run.seed=7"}));
  REQUIRE(dep.run());
  dep.perturb(0.02 * dep.config().particle.radius, 99);
  check_scene(dep, 1e-2);
  // Measured 1.1e-4 of the turnover, the same at every dt; 0.7-1.2 % while the necks torn by the move were
  // broken at the next evaluation instead, with the break-point force extrapolated over the jump.
  CHECK(std::abs(dep.energy().relative_to_turnover()) < 1e-3);
}

#else

TEST_CASE("stress-long: N = 4000", "[stress-long]") { check_scene({"deposition.count=4000"}, 1e-2); }

TEST_CASE("stress-long: fastest release, U0 = 10 m/s", "[stress-long]") {
  check_scene({"deposition.velocity=10", "deposition.count=100"}, 1e-2);
}

TEST_CASE("stress-long: nearly non-adhesive, w = 0.1 mJ/m^2", "[stress-long]") {
  check_scene({"material.work_of_adhesion=1e-4", "deposition.count=100"}, 1e-2);
}

TEST_CASE("stress-long: r_p = 50 um at U0 = 10 m/s", "[stress-long]") {
  check_scene({"particle.radius=50e-6", "deposition.velocity=10", "deposition.count=100"}, 1e-2);
}

#endif
