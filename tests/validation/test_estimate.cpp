// The estimate of `adem validate` from recorded deposition costs and the record it leaves (validation/estimate.hpp):
// two depositions at a time, each pair as long as its longer run; unrecorded runs named, not guessed.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "dem/common/error.hpp"
#include "validation/estimate.hpp"
#include "validation/runner.hpp"
#include "workflow/costs.hpp"

using namespace adem;
using Catch::Matchers::Contains;

namespace {
const validation::Case& named(const std::string& name) {
  const auto chosen = validation::select(false, name);
  REQUIRE(chosen.size() == 1);
  return *chosen.front();
}
}  // namespace

TEST_CASE("the estimate adds each pair of depositions at the longer of the two", "[validation][estimate]") {
  const validation::Case& regimes = named("regimes");
  const auto scenes = regimes.scenes(false);
  REQUIRE(scenes.size() == 4);
  workflow::CostRecord record;
  const double cost[] = {5.0, 1.0, 1.0, 70.0};
  for (std::size_t k = 0; k < scenes.size(); ++k) record.cases[workflow::case_key(scenes[k])] = {cost[k], "test", "", ""};
  const auto e = validation::estimate({&regimes}, false, record);
  CHECK(e.depositions == 4);
  CHECK(e.recorded == 4);
  CHECK(e.wall_s == 5.0 + 70.0);  // (5, 1) and (1, 70)
  CHECK(validation::worth_saying(e));  // above a minute
  CHECK_THAT(validation::describe(e), Contains("4 of 4 depositions recorded; the longest regimes (75 s)"));

  // The quick mode's scenes are other scenes (N = 300): none recorded, and said so.
  const auto quick = validation::estimate({&regimes}, true, record);
  CHECK(quick.recorded == 0);
  CHECK(validation::worth_saying(quick));
  CHECK_THAT(validation::describe(quick), Contains("no recorded costs for its 4 depositions (no estimate)"));
}

TEST_CASE("a scene a case lists twice is deposited and estimated once", "[validation][estimate]") {
  // Table 3 a, b, c are Table 1's L = 20 r_p rows (r_p 1, 5, 10 um at U0 = 0.5 m/s, 30 mJ/m2).
  const auto scenes = named("paper-tables").scenes(true);
  REQUIRE(scenes.size() == 13);
  const auto unique = validation::distinct_scenes(scenes);
  REQUIRE(unique.size() == 10);
  for (std::size_t row : {0u, 2u, 4u}) {
    CAPTURE(row);
    CHECK(workflow::case_key(scenes[row]) == workflow::case_key(scenes[6 + row / 2]));
  }
  CHECK(workflow::case_key(unique[6]) == workflow::case_key(scenes[9]));  // case d follows the L 40 rows
}

TEST_CASE("cases without depositions are not in the estimate", "[validation][estimate]") {
  const auto quick = validation::select(true, "");
  const auto e = validation::estimate(quick, true, {});
  CHECK(e.cases.empty());
  CHECK(e.depositions == 0);
  CHECK_FALSE(validation::worth_saying(e));
  CHECK_THROWS_AS(validation::select(false, "regime"), InputError);
}

TEST_CASE("a case's recorded depositions are found by the next estimate", "[validation][estimate]") {
  const validation::Case& regimes = named("regimes");
  const auto scenes = regimes.scenes(false);
  REQUIRE(scenes.size() == 4);
  const auto file = std::filesystem::temp_directory_path() /
                    ("adem-test-validation-costs-" + std::to_string(::getpid()) + ".json");
  std::filesystem::remove(file);
  for (std::size_t k = 0; k < scenes.size(); ++k)
    validation::record_deposition("regimes", scenes[k], 100.0 * static_cast<double>(k + 1), file);
  const workflow::CostRecord back = workflow::read_costs(file);
  std::filesystem::remove(file);
  const auto e = validation::estimate({&regimes}, false, back);
  CHECK(e.recorded == 4);
  CHECK(e.wall_s == 200.0 + 400.0);
  CHECK(back.cases.at(workflow::case_key(scenes[2])).plan == "validate");
  CHECK(back.cases.at(workflow::case_key(scenes[2])).case_folder == "regimes");
  CHECK_THAT(validation::describe(e), Contains("the longest regimes (10 min)"));
}
