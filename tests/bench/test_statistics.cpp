// The bench's statistics (bench/statistics.hpp) against values worked by hand: the error of a setting as a
// difference of seed means with its standard errors, the score in units of the goals, and the fronts — each rule
// on both sides of its boundary (an entry just dominated and one just not).
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bench/statistics.hpp"

using namespace adem::bench;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("mean and sample standard deviation", "[bench][unit]") {
  const MeanSd s = mean_sd({1.0, 2.0, 3.0, 6.0});  // mean 3, squares 4 + 1 + 0 + 9 = 14 over n - 1 = 3
  CHECK_THAT(s.mean, WithinRel(3.0, 1e-12));
  CHECK_THAT(s.sd, WithinRel(std::sqrt(14.0 / 3.0), 1e-12));
  CHECK(mean_sd({5.0}).sd == 0.0);
  CHECK(mean_sd({}).mean == 0.0);
}

TEST_CASE("the error of a setting: difference of seed means, unpaired and paired standard errors", "[bench][unit]") {
  // Setting 0.61, 0.63, 0.62 (mean 0.62, sd 0.01); reference 0.60, 0.60, 0.63 (mean 0.61, sd sqrt(3)·0.01).
  const std::vector<double> s = {0.61, 0.63, 0.62}, ref = {0.60, 0.60, 0.63};
  const QuantityError e = quantity_error(s, ref);
  CHECK_THAT(e.mean, WithinRel(0.62, 1e-12));
  CHECK_THAT(e.reference_mean, WithinRel(0.61, 1e-12));
  CHECK_THAT(e.delta, WithinRel(0.01, 1e-12));
  CHECK_THAT(e.delta_standard_error, WithinRel(std::sqrt((1e-4 + 3e-4) / 3.0), 1e-12));
  // Paired differences +0.01, +0.03, -0.01: mean |d| = 0.05/3, sd(d) = 0.02, se = 0.02/sqrt(3).
  CHECK_THAT(e.mean_paired_abs_delta, WithinRel(0.05 / 3.0, 1e-12));
  CHECK_THAT(e.paired_standard_error, WithinRel(0.02 / std::sqrt(3.0), 1e-12));
  // A setting identical to its reference has no error at all.
  const QuantityError z = quantity_error(ref, ref);
  CHECK(z.delta == 0.0);
  CHECK(z.mean_paired_abs_delta == 0.0);
  CHECK(z.paired_standard_error == 0.0);
  // Unequal seed counts: the unpaired error uses each side's n, the paired one the seeds both have.
  const QuantityError u = quantity_error({1.0, 3.0}, {2.0});
  CHECK_THAT(u.delta, WithinAbs(0.0, 1e-15));
  CHECK_THAT(u.delta_standard_error, WithinRel(std::sqrt(2.0 / 2.0), 1e-12));
  CHECK_THAT(u.mean_paired_abs_delta, WithinRel(1.0, 1e-12));
  CHECK_THROWS_AS(quantity_error({}, ref), std::invalid_argument);
}

TEST_CASE("the error score is the larger error in units of its goal", "[bench][unit]") {
  CHECK_THAT(error_score(0.5 * phi_goal, 0.0), WithinRel(0.5, 1e-12));
  CHECK_THAT(error_score(-phi_goal, 0.5 * z_goal), WithinRel(1.0, 1e-12));  // the sign does not matter
  CHECK_THAT(error_score(0.1 * phi_goal, -2.0 * z_goal), WithinRel(2.0, 1e-12));
  CHECK_THAT(error_score_with_collision(0.8, 0.5 * restitution_goal), WithinRel(0.8, 1e-12));
  CHECK_THAT(error_score_with_collision(0.8, -1.5 * restitution_goal), WithinRel(1.5, 1e-12));
}

TEST_CASE("dominance in (cost, score): no worse in both and strictly better in one", "[bench][unit]") {
  CHECK(dominates(1.0, 1.0, 2.0, 1.0));        // cheaper, as accurate
  CHECK(dominates(1.0, 0.5, 1.0, 1.0));        // as cheap, more accurate
  CHECK_FALSE(dominates(1.0, 1.0, 1.0, 1.0));  // equal: neither dominates
  CHECK_FALSE(dominates(1.0, 1.1, 2.0, 1.0));  // cheaper but less accurate: a trade-off
  CHECK_FALSE(dominates(2.0, 1.0, 1.0, 1.0));
}

TEST_CASE("dominance per scene: every scene's cost and score separately", "[bench][unit]") {
  // a is cheaper and more accurate in both scenes.
  CHECK(dominates_per_scene({1.0, 1.0}, {0.5, 0.5}, {2.0, 2.0}, {1.0, 1.0}));
  // Equal in one scene, better in the other: still dominates.
  CHECK(dominates_per_scene({1.0, 2.0}, {1.0, 0.5}, {1.0, 2.0}, {1.0, 1.0}));
  // Much cheaper overall but less accurate in one scene: not dominated per scene, although the worst-case front
  // (summed cost 2 < 4, worst score 1.0 = 1.0) would call it better.
  CHECK_FALSE(dominates_per_scene({1.0, 1.0}, {0.2, 1.0}, {2.0, 2.0}, {0.5, 0.9}));
  CHECK(dominates(1.0 + 1.0, 1.0, 2.0 + 2.0, 1.0));
  CHECK_FALSE(dominates_per_scene({1.0}, {1.0}, {1.0}, {1.0}));
  CHECK_THROWS_AS(dominates_per_scene({1.0, 1.0}, {1.0}, {1.0, 1.0}, {1.0, 1.0}), std::invalid_argument);
}

TEST_CASE("the Pareto fronts", "[bench][unit]") {
  // Costs and scores of five settings: 0 cheap and poor, 1 dear and exact, 2 dominated by 3, 3 between 0 and 1,
  // 4 equal to 3 (two equal settings stay on the front together).
  const std::vector<double> cost = {1.0, 5.0, 3.0, 2.5, 2.5}, score = {2.0, 0.1, 1.0, 0.9, 0.9};
  const std::vector<bool> front = pareto_front(cost, score);
  CHECK(front == std::vector<bool>{true, true, false, true, true});
  // Per scene: entry 1 is the cheapest in scene 1 but the worst in scene 2, so nothing dominates it; entry 2 is
  // worse than entry 0 everywhere.
  const std::vector<std::vector<double>> costs = {{1.0, 1.0}, {0.5, 1.0}, {1.5, 1.5}};
  const std::vector<std::vector<double>> scores = {{0.5, 0.5}, {0.5, 3.0}, {0.6, 0.5}};
  CHECK(pareto_front_per_scene(costs, scores) == std::vector<bool>{true, true, false});
  CHECK_THROWS_AS(pareto_front({1.0}, {}), std::invalid_argument);
}
