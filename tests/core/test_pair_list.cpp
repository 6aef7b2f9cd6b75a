// The pair list patched by sleep and wake (ForcePass::left_active, woke; run.patch_lists) against the rule a build
// follows (dem/core/force_pass.hpp): each pair of an active particle with a landed one listed once, from an active
// side, never a pair of two sleepers or with a flight, and — the Verlet bound — every pair that comes within reach while each
// active particle stays within skin/2 of where it was binned (or woke) is listed before it does.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include <catch2/catch.hpp>

#include "dem/contact/model.hpp"
#include "dem/contact/pair.hpp"
#include "dem/core/cell_grid.hpp"
#include "dem/core/force_pass.hpp"

using namespace adem;
using core::State;

namespace {

// A loose bed of equal spheres in a periodic box, half of them asleep, with its list built as the deposition does.
struct Bed {
  static constexpr std::uint32_t n = 400;
  contact::Material m;
  contact::Sphere s{1e-5, 2500.0};
  contact::PairConstants pp;
  core::PeriodicBox box{10 * 1e-5, true};
  core::ParticleStore p;
  core::CellGrid grid;
  std::vector<std::uint32_t> active;
  std::vector<Vec3> ref;  // where each active particle was binned (a build) or joined (a wake)
  std::mt19937_64 rng{7};
  double skin = 0.05 * 1e-5;
  core::ForcePass pass;

  Bed()
      : pp(contact::make_pair(m, s, s)),
        pass(contact::make_contact_law(contact::NormalModel::jkr, m), pp, std::nullopt, skin, 0.5 * s.radius, n) {
    p.resize(n);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double height = 12 * s.radius;
    for (std::uint32_t i = 0; i < n; ++i) {
      p.x[i] = Vec3(u(rng) * box.L, u(rng) * box.L, s.radius + u(rng) * height);
      p.radius[i] = s.radius;
      p.state[i] = u(rng) < 0.5 ? State::active : State::sleeping;
    }
    ref.assign(n, Vec3::Zero());
    grid.reset(box.L, box.L, height + 4 * s.radius, 2 * s.radius + pass.range() + skin, n);
    for (std::uint32_t i = 0; i < n; ++i) grid.insert(i, p.x[i]);
    build();
  }
  double reach() const { return 2 * s.radius + pass.range(); }
  void build() {
    active.clear();
    for (std::uint32_t i = 0; i < n; ++i)
      if (p.state[i] == State::active) active.push_back(i);
    pass.build(p, active, grid, box);
    for (std::uint32_t i : active) ref[i] = p.x[i];
  }
  // Every active particle moves by up to `step` but stays within skin/2 of its reference (the deposition rebuilds
  // the list before any leaves it).
  void move(double step) {
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::uint32_t i : active) {
      const Vec3 d = step * Vec3(g(rng), g(rng), g(rng)).normalized();
      Vec3 x = p.x[i] + d;
      const Vec3 off = box.min_image(x - ref[i]);
      if (off.norm() > 0.49 * skin) x = ref[i] + 0.49 * skin * off.normalized();
      p.x[i] = x;
    }
  }
  // Some active particles fall asleep (re-binned where they lie, as the deposition does with patching on), a few
  // take off (out of the grid).
  void sleep_some(double fraction) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::uint32_t> keep;
    for (std::uint32_t i : active) {
      const double draw = u(rng);
      if (draw < fraction) {
        p.state[i] = State::sleeping;
        grid.move(i, p.x[i]);
      } else if (draw < 1.2 * fraction) {
        p.state[i] = State::flying;
        grid.remove(i);
      } else {
        keep.push_back(i);
      }
    }
    active = keep;
    pass.left_active(p);
  }
  // Some sleepers wake.
  void wake_some(double fraction) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::uint32_t> woken;
    for (std::uint32_t i = 0; i < n; ++i)
      if (p.state[i] == State::sleeping && u(rng) < fraction) {
        p.state[i] = State::active;
        woken.push_back(i);
        active.push_back(i);
        ref[i] = p.x[i];
      }
    pass.woke(p, woken, grid, box);
  }
};

// What is wrong with the list, or "" when it follows the rule.
std::string list_fault(const Bed& b) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (const core::PairEntry& e : b.pass.pairs()) {
    if (e.i == e.j) return "a particle paired with itself";
    if (b.p.state[e.i] != State::active) return "an entry listed from a sleeper";
    if (b.p.state[e.j] != State::active && b.p.state[e.j] != State::sleeping) return "a partner that has not landed";
    if (!listed.insert(std::minmax(e.i, e.j)).second) return "a pair listed twice";
  }
  for (std::uint32_t a = 0; a < Bed::n; ++a)
    for (std::uint32_t c = a + 1; c < Bed::n; ++c) {
      auto landed = [&](std::uint32_t k) { return b.p.state[k] == State::active || b.p.state[k] == State::sleeping; };
      if (!landed(a) || !landed(c) || (b.p.state[a] != State::active && b.p.state[c] != State::active)) continue;
      if (b.box.min_image(b.p.x[c] - b.p.x[a]).norm() < b.reach() && !listed.count({a, c}))
        return "pair " + std::to_string(a) + "-" + std::to_string(c) + " within reach and not listed";
    }
  return "";
}

}  // namespace

TEST_CASE("a pair list patched by sleep and wake keeps every pair within reach, once, from an active side",
          "[pairlist]") {
  Bed b;
  REQUIRE(list_fault(b).empty());
  std::size_t patched_pairs = 0;
  for (int round = 0; round < 40; ++round) {
    b.move(0.45 * b.skin);
    REQUIRE(list_fault(b) == "");
    b.sleep_some(0.15);
    REQUIRE(list_fault(b) == "");
    b.move(0.45 * b.skin);
    b.wake_some(0.15);
    REQUIRE(list_fault(b) == "");
    patched_pairs += b.pass.pairs().size();
  }
  // Not vacuous: the bed keeps hundreds of listed pairs between builds, and the particles reached the edge of
  // their skin (the moves are clipped there), where a list that forgot a woken particle's partners fails.
  CHECK(patched_pairs / 40 > 300);
}

TEST_CASE("a wake without the patch leaves pairs within reach unlisted (the check above can fail)", "[pairlist]") {
  // The same moves, sleeps and wakes, the woken made active without woke(): their pairs with the sleepers around
  // them are missing, and list_fault finds one.
  Bed b;
  bool missed = false;
  for (int round = 0; round < 10 && !missed; ++round) {
    b.move(0.2 * b.skin);
    b.sleep_some(0.15);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::uint32_t i = 0; i < Bed::n; ++i)
      if (b.p.state[i] == State::sleeping && u(b.rng) < 0.15) {
        b.p.state[i] = State::active;
        b.active.push_back(i);
        b.ref[i] = b.p.x[i];
      }
    missed = list_fault(b).find("within reach and not listed") != std::string::npos;
  }
  CHECK(missed);
}
