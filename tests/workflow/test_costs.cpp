// workflow/costs: the key of a case, the cost record's file, the estimate of a run (docs/sweeps.md, "Estimates").
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dem/common/error.hpp"
#include "workflow/costs.hpp"

using namespace adem;
using namespace adem::workflow;
namespace fs = std::filesystem;

namespace {

workflow::SweepCase make_case(int index, std::int64_t seed, double velocity = 0.5) {
  workflow::SweepCase c;
  c.index = index;
  c.label = std::string("c").append(std::to_string(index));
  c.seed = seed;
  c.config.run.seed = seed;
  c.config.deposition.velocity = velocity;
  c.config.deposition.count = 60;
  scene::resolve(c.config);
  return c;
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(ADEM_WORKFLOW_WORK) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("a case's key is its scene: the seed and the physics change it, how it is run does not", "[costs]") {
  const auto a = make_case(0, 1);
  auto threads = a;
  threads.config.run.threads = 2;
  threads.config.run.checkpoint_interval = 7.0;
  CHECK(case_key(a.config) == case_key(threads.config));
  CHECK(case_key(a.config).size() == 16);
  CHECK(case_key(a.config) != case_key(make_case(0, 2).config));
  CHECK(case_key(a.config) != case_key(make_case(0, 1, 0.6).config));
}

TEST_CASE("the estimate schedules the recorded cases in order on the first free process", "[costs]") {
  // Costs 300, 200, 100, 50 s and one case without a record, on 2 processes: 300 | 200, then 100 on the second
  // (free at 200, ends at 300), then 50 on the first of the two free at 300: the run ends at 350 s.
  std::vector<SweepCase> cases;
  for (int i = 0; i < 5; ++i) cases.push_back(make_case(i, i + 1));
  CostRecord r;
  const double cost[] = {300.0, 200.0, 100.0, 50.0};
  for (int i = 0; i < 4; ++i) r.cases[case_key(cases[static_cast<std::size_t>(i)].config)] = {cost[i], "p", "", ""};
  std::vector<const SweepCase*> todo;
  for (const auto& c : cases) todo.push_back(&c);
  const Estimate e = estimate(todo, r, 2);
  CHECK(e.cases == 5);
  CHECK(e.recorded == 4);
  CHECK(e.summed_s == 650.0);
  CHECK(e.wall_s == 350.0);
  REQUIRE(e.longest.size() == 3);
  CHECK(e.longest[0].first == &cases[0]);
  CHECK(e.longest[2].second == 100.0);
  const std::string line = describe(e, 2);
  CHECK_THAT(line, Catch::Contains("6 min on 2 jobs") && Catch::Contains("11 min summed over 4 of 5 cases") &&
                       Catch::Contains("0000 c0 (5 min)") && Catch::Contains("1 of 5 cases without a recorded cost"));
  // One process runs them one after the other; nothing recorded gives no estimate, and says so.
  CHECK(estimate(todo, r, 1).wall_s == 650.0);
  const Estimate none = estimate(todo, CostRecord{}, 2);
  CHECK(none.wall_s == 0.0);
  CHECK_THAT(describe(none, 2), Catch::Equals("5 of 5 cases without a recorded cost (no estimate)"));

  // Worth a line: above a minute, or a case without a record; not a recorded half minute, not nothing to run.
  CHECK(worth_saying(e));
  CHECK(worth_saying(none));
  const std::vector<const SweepCase*> short_one = {&cases[3]};  // 50 s
  CHECK_FALSE(worth_saying(estimate(short_one, r, 2)));
  CHECK_FALSE(worth_saying(estimate({}, r, 2)));

  // Two plans one after another: 350 s then 50 s end at 400 s; the longest three of both, the counts added.
  const Estimate both = one_after_another({e, estimate(short_one, r, 2)});
  CHECK(both.wall_s == 400.0);
  CHECK(both.summed_s == 700.0);
  CHECK(both.cases == 6);
  CHECK(both.recorded == 5);
  REQUIRE(both.longest.size() == 3);
  CHECK(both.longest[0].second == 300.0);
  CHECK(both.longest[2].second == 100.0);
}

TEST_CASE("a cost record: the finished cases of a sweep folder, written and read back, and a bad file refused",
          "[costs]") {
  const fs::path out = fresh("folder");
  SweepPlan plan;
  plan.name = std::string("p");
  plan.cases = {make_case(0, 1), make_case(1, 2)};
  // Case 0 finished (its scene and its summary), case 1 not.
  fs::create_directories(case_dir(out, 0));
  std::ofstream(case_dir(out, 0) / "case.toml") << scene::to_toml(plan.cases[0].config);
  std::ofstream(case_dir(out, 0) / "summary.json") << R"({"wall_time_s": 12.5})";
  CostRecord r;
  add_finished(r, plan, out);
  REQUIRE(r.cases.size() == 1);
  REQUIRE(r.find(plan.cases[0]) != nullptr);
  CHECK(r.find(plan.cases[0])->wall_time_s == 12.5);
  CHECK(r.find(plan.cases[1]) == nullptr);

  const fs::path file = out / "costs.json";
  write_costs(r, file);
  const CostRecord back = read_costs(file);
  // record_finished: the same through the file (created when missing).
  record_finished(plan, out, out / "new.json");
  REQUIRE(read_costs(out / "new.json").find(plan.cases[0]) != nullptr);
  CHECK(read_costs(out / "new.json").cases.size() == 1);
  REQUIRE(back.find(plan.cases[0]) != nullptr);
  CHECK(back.find(plan.cases[0])->wall_time_s == 12.5);
  CHECK(back.find(plan.cases[0])->case_folder == "0000");
  CHECK(read_costs(out / "none.json").cases.empty());  // no record yet

  for (const std::string& text : {std::string("not json"), std::string(R"({"format": "other", "cases": {}})"),
                                  std::string(R"({"format": "adem case costs 1", "cases": {"k": {"wall_time_s": -1}}})")}) {
    std::ofstream(out / "bad.json") << text;
    CHECK_THROWS_AS(read_costs(out / "bad.json"), InputError);
    CHECK_THROWS_WITH(read_costs(out / "bad.json"), Catch::Contains("bad.json is not a cost record"));
  }
}
