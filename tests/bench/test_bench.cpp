// adem bench --quick: runs the small matrix once (about a minute) and checks bench.json.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(ADEM_BINARY) + " " + args + " >/dev/null 2>&1";
  return std::system(cmd.c_str());
}

bool dominates(const json& a, const json& b, const char* score = "error_score") {
  const double wa = a.at("cpu_time_s").get<double>(), wb = b.at("cpu_time_s").get<double>();
  const double ea = a.at(score).get<double>(), eb = b.at(score).get<double>();
  return wa <= wb && ea <= eb && (wa < wb || ea < eb);
}

bool leftovers(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("adem bench refuses bad input and writes nothing", "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "bad";
  fs::remove_all(dir);
  CHECK(run("bench --quick --matrix nonsense --out " + dir.string()) != 0);
  CHECK(run("bench --quick --seeds 0 --out " + dir.string()) != 0);
  CHECK(run("bench --quick --jobs 0 --out " + dir.string()) != 0);
  CHECK(run("bench --quick --set run.time_step_fraction=0.9 --out " + dir.string()) != 0);
  CHECK(run("bench --quick --rows default,nonsense --out " + dir.string()) != 0);
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("adem bench --quick: table, reference, Pareto front", "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "quick";
  fs::remove_all(dir);
  REQUIRE(run("bench --quick --out " + dir.string()) == 0);
  REQUIRE(fs::exists(dir / "bench.json"));
  REQUIRE(fs::exists(dir / "bench.md"));
  CHECK_FALSE(leftovers(dir));
  std::ifstream in(dir / "bench.json");
  const json b = json::parse(in);

  const int seeds = b.at("seeds").get<int>();
  REQUIRE(seeds >= 1);
  for (int k = 1; k <= seeds; ++k) CHECK(fs::exists(dir / "reference" / ("seed-" + std::to_string(k) + ".json")));

  // The reference defines the error: zero deltas; it integrates everything (skip factor 1).
  const json& ref = b.at("reference");
  CHECK(ref.at("volume_fraction").at("delta").get<double>() == 0.0);
  CHECK(ref.at("coordination_number").at("delta").get<double>() == 0.0);
  CHECK(ref.at("skip_factor").get<double>() == Approx(1.0).epsilon(1e-12));
  CHECK(ref.at("converged").get<bool>());

  const json& rows = b.at("settings");
  REQUIRE(rows.size() >= 4);
  int defaults = 0, front = 0;
  for (const auto& r : rows) {
    INFO(r.at("name").get<std::string>());
    CHECK(r.at("wall_time_s").get<double>() > 0.0);
    CHECK(r.at("cpu_time_s").get<double>() > 0.0);
    CHECK(r.at("steps").get<double>() > 0.0);
    CHECK(r.at("particle_steps_integrated").get<double>() > 0.0);
    CHECK(r.at("runs").size() == static_cast<std::size_t>(seeds));
    // The runs go seed by seed across the settings; each row keeps its own runs, in seed order.
    for (int k = 0; k < seeds; ++k) {
      const json& run_k = r.at("runs").at(static_cast<std::size_t>(k));
      CHECK(run_k.at("seed").get<int>() == k + 1);
      if (r.at("name") == "full") CHECK(run_k.at("skip_factor").get<double>() == Approx(1.0).epsilon(1e-12));
      if (r.at("default").get<bool>()) CHECK(run_k.at("skip_factor").get<double>() > 1.0);
    }
    const double phi = r.at("volume_fraction").at("mean").get<double>();
    CHECK(phi > 0.0);
    CHECK(phi < 0.74);
    CHECK(r.at("coordination_number").at("mean").get<double>() > 0.0);
    const double score = r.at("error_score").get<double>();
    const double expected = std::max(std::abs(r.at("volume_fraction").at("delta").get<double>()) / 0.005,
                                     std::abs(r.at("coordination_number").at("delta").get<double>()) / 0.05);
    CHECK(score == Approx(expected));
    if (r.at("default").get<bool>()) {
      ++defaults;
      CHECK(r.at("skip_factor").get<double>() > 10.0);  // the skips are on by default
    }
    if (r.at("name") == "full") CHECK(r.at("skip_factor").get<double>() == Approx(1.0).epsilon(1e-12));
    // Consistency of the front: a member is dominated by no row; a non-member is dominated by some row.
    bool dominated = false;
    for (const auto& o : rows)
      if (&o != &r && dominates(o, r)) dominated = true;
    CHECK(r.at("pareto").get<bool>() == !dominated);
    if (r.at("pareto").get<bool>()) ++front;
    // The second score adds the collision error in units of the 2 % restitution goal.
    const double with_collision = std::max(
        score, r.at("collision_error").at("max_relative_delta_restitution").get<double>() / 0.02);
    CHECK(r.at("error_score_with_collision").get<double>() == Approx(with_collision));
    bool dominated_with_collision = false;
    for (const auto& o : rows)
      if (&o != &r && dominates(o, r, "error_score_with_collision")) dominated_with_collision = true;
    CHECK(r.at("pareto_with_collision").get<bool>() == !dominated_with_collision);
  }
  CHECK(defaults == 1);
  CHECK(front >= 1);
}

TEST_CASE("adem bench --matrix rebound --quick: the rebounding scene against a converged step", "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "rebound";
  fs::remove_all(dir);
  REQUIRE(run("bench --matrix rebound --quick --out " + dir.string()) == 0);
  std::ifstream in(dir / "bench.json");
  const json b = json::parse(in);
  CHECK(b.at("matrix") == "rebound");
  // Case e's particle and speed (Table 3: r_p = 10 µm, U0 = 1.118 m/s).
  CHECK(b.at("scene").at("particle").at("radius").get<double>() == Approx(1e-5).epsilon(1e-12));
  CHECK(b.at("scene").at("deposition").at("velocity").get<double>() == Approx(1.118).epsilon(1e-12));
  // The reference keeps the skips (a full run of this regime is unaffordable), halves the step and stays quiet
  // for twice the default time before sleeping.
  CHECK(b.at("reference_overrides") == json::array({"run.time_step_fraction=0.02", "run.sleep_periods=2"}));
  const json& ref = b.at("reference");
  CHECK(ref.at("skip_factor").get<double>() > 10.0);
  CHECK(ref.at("converged").get<bool>());
  const json& rows = b.at("settings");
  std::vector<std::string> names;
  for (const auto& r : rows) {
    names.push_back(r.at("name").get<std::string>());
    CHECK(r.at("collision_error").at("max_abs_delta_restitution").get<double>() >= 0.0);
  }
  CHECK(names == std::vector<std::string>{"default", "dt*2", "stiffness/10"});
  CHECK(rows.at(0).at("default").get<bool>());
  // The step's collision error grows with the step: dt*2 restitutes worse than the defaults.
  CHECK(rows.at(1).at("collision_error").at("max_abs_delta_restitution").get<double>() >
        rows.at(0).at("collision_error").at("max_abs_delta_restitution").get<double>());
}

TEST_CASE("adem bench --matrix corner --quick: the random-close corner in stream release against a full run",
          "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "corner";
  fs::remove_all(dir);
  REQUIRE(run("bench --matrix corner --quick --out " + dir.string()) == 0);
  std::ifstream in(dir / "bench.json");
  const json b = json::parse(in);
  CHECK(b.at("matrix") == "corner");
  // The quick grid's lowest-Ad point (r_p = 50 µm, U0 = 1 m/s, ω = 5 mJ/m²) in the figures' protocol there.
  const json& scene = b.at("scene");
  CHECK(scene.at("particle").at("radius").get<double>() == Approx(5e-5).epsilon(1e-12));
  CHECK(scene.at("material").at("work_of_adhesion").get<double>() == Approx(0.005).epsilon(1e-12));
  CHECK(scene.at("deposition").at("mode") == "stream");
  // The reference integrates everything (no particle-step skipped); every default run skips some.
  const json& ref = b.at("reference");
  CHECK(ref.at("particle_steps_skipped").get<double>() == 0.0);
  CHECK(ref.at("skip_factor").get<double>() == Approx(1.0));
  const json& rows = b.at("settings");
  std::vector<std::string> names;
  for (const auto& r : rows) names.push_back(r.at("name").get<std::string>());
  CHECK(names == std::vector<std::string>{"default", "dt*2", "stiffness/10", "no-rigid-flight"});
  CHECK(rows.at(0).at("particle_steps_skipped").get<double>() > 0.0);
  // φ is taken in the figures' reading here, the surface one: the cached reference of seed 1 holds what a deposit
  // of the same scene reports as volume_fraction_surface (not its top reading, which differs in a packing this thin).
  CHECK(b.at("phi_reading") == "surface");
  std::string sets;
  for (const auto& s : b.at("scene_overrides")) sets += " --set " + s.get<std::string>();
  for (const auto& s : b.at("reference_overrides")) sets += " --set " + s.get<std::string>();
  REQUIRE(run("deposit --out " + (dir / "deposit").string() + sets + " --set run.seed=1") == 0);
  std::ifstream cached_in(dir / "reference" / "seed-1.json"), summary_in(dir / "deposit" / "summary.json");
  const json cached = json::parse(cached_in).at("run"), summary = json::parse(summary_in);
  CHECK(cached.at("volume_fraction").get<double>() == summary.at("volume_fraction_surface").get<double>());
  CHECK(cached.at("volume_fraction").get<double>() != summary.at("volume_fraction_top").get<double>());
}

TEST_CASE("adem bench --rows: a subset of a matrix's rows against the cached reference of an older run", "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "rows";
  fs::remove_all(dir);
  REQUIRE(run("bench --matrix corner --quick --rows no-rigid-flight,default --out " + dir.string()) == 0);
  json b;
  {
    std::ifstream in(dir / "bench.json");
    b = json::parse(in);
  }
  std::vector<std::string> names;
  for (const auto& r : b.at("settings")) names.push_back(r.at("name").get<std::string>());
  CHECK(names == std::vector<std::string>{"default", "no-rigid-flight"});  // the matrix's order
  const double phi_ref = b.at("reference").at("volume_fraction").at("mean").get<double>();
  const double phi_default = b.at("settings").at(0).at("volume_fraction").at("mean").get<double>();

  // A cache written before a key existed (here deposition.lid_height, whose absence meant no lid) still serves: it
  // is read back as a checkpoint is. Marked with a φ no run gives, seed 1 must come back from the file.
  const fs::path cache = dir / "reference" / "seed-1.json";
  json c;
  {
    std::ifstream in(cache);
    c = json::parse(in);
  }
  CHECK_FALSE(c.at("config").at("run").contains("threads"));  // how a run goes is not the scene
  REQUIRE(c.at("config").at("deposition").contains("lid_height"));
  c["config"]["deposition"].erase("lid_height");
  const double phi_1 = c.at("run").at("volume_fraction").get<double>();
  c["run"]["volume_fraction"] = phi_1 + 0.125;
  std::ofstream(cache) << c.dump();
  REQUIRE(run("bench --matrix corner --quick --rows default --out " + dir.string()) == 0);
  std::ifstream in(dir / "bench.json");
  const json again = json::parse(in);
  REQUIRE(again.at("settings").size() == 1);
  const int seeds = again.at("seeds").get<int>();
  CHECK(again.at("reference").at("volume_fraction").at("mean").get<double>() ==
        Approx(phi_ref + 0.125 / seeds).epsilon(1e-12));
  // The row reruns to the same bits.
  CHECK(again.at("settings").at(0).at("volume_fraction").at("mean").get<double>() == phi_default);
}

TEST_CASE("adem bench --rows without the full row: no case-a estimate (it needs the full row's cost)", "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "rows-settings";
  fs::remove_all(dir);
  // The full matrix (whose case-a estimate --quick leaves out) on one seed of a 24-particle scene.
  const std::string small = "bench --seeds 1 --set deposition.count=24 --out " + dir.string();
  REQUIRE(run(small + " --rows default") == 0);
  std::ifstream in(dir / "bench.json");
  const json b = json::parse(in);
  CHECK(b.at("settings").size() == 1);
  CHECK_FALSE(b.contains("case_a"));
  REQUIRE(run(small + " --rows default,full") == 0);
  std::ifstream again_in(dir / "bench.json");
  CHECK(json::parse(again_in).contains("case_a"));
}

TEST_CASE("adem bench --matrix all --quick: the dense scene and two fronts over the settings of the three", "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "all";
  fs::remove_all(dir);
  REQUIRE(run("bench --matrix all --quick --out " + dir.string()) == 0);
  CHECK_FALSE(leftovers(dir));
  auto load = [](const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
  };
  const json sticking = load(dir / "settings" / "bench.json"), rebound = load(dir / "rebound" / "bench.json");
  const json dense = load(dir / "dense" / "bench.json");
  const json combined = load(dir / "bench.json");
  CHECK(sticking.at("matrix") == "settings");
  CHECK(rebound.at("matrix") == "rebound");
  CHECK(dense.at("matrix") == "dense");
  CHECK(combined.at("matrices") == json::array({"settings", "dense", "rebound"}));
  // Case c's particle at the default speed (Table 3: r_p = 10 µm, U0 = 0.5 m/s), against the sticking scene's
  // full reference (sleep and flight off, half the step).
  CHECK(dense.at("scene").at("particle").at("radius").get<double>() == Approx(1e-5).epsilon(1e-12));
  CHECK(dense.at("scene").at("deposition").at("velocity").get<double>() == Approx(0.5).epsilon(1e-12));
  CHECK(dense.at("reference_overrides") == sticking.at("reference_overrides"));
  CHECK(dense.at("reference").at("skip_factor").get<double>() == Approx(1.0));
  const json& rows = combined.at("settings");
  std::vector<std::string> names;
  for (const auto& r : rows) names.push_back(r.at("name").get<std::string>());
  CHECK(names == std::vector<std::string>{"default", "dt*2", "stiffness/10"});  // the quick rows of all three
  int defaults = 0;
  for (const auto& r : rows) {
    INFO(r.at("name").get<std::string>());
    auto find = [&](const json& m) {
      for (const auto& s : m.at("settings"))
        if (s.at("name") == r.at("name")) return s;
      FAIL("missing in one matrix");
      return json();
    };
    const json a = find(sticking), b = find(rebound), c = find(dense);
    CHECK(r.at("cpu_time_s").get<double>() == Approx(a.at("cpu_time_s").get<double>() +
                                                     b.at("cpu_time_s").get<double>() +
                                                     c.at("cpu_time_s").get<double>()));
    CHECK(r.at("cpu_time_s_dense").get<double>() == c.at("cpu_time_s").get<double>());
    CHECK(r.at("cpu_time_s_sticking").get<double>() == a.at("cpu_time_s").get<double>());
    CHECK(r.at("error_score_dense").get<double>() == c.at("error_score_with_collision").get<double>());
    CHECK(r.at("error_score").get<double>() == Approx(std::max({a.at("error_score_with_collision").get<double>(),
                                                                b.at("error_score_with_collision").get<double>(),
                                                                c.at("error_score_with_collision").get<double>()})));
    bool dominated = false;
    for (const auto& o : rows)
      if (&o != &r && dominates(o, r)) dominated = true;
    CHECK(r.at("pareto").get<bool>() == !dominated);
    // Per scene: dominated only by a setting no slower and no less accurate in each of the three scenes.
    bool dominated_per_scene = false;
    for (const auto& o : rows) {
      if (&o == &r) continue;
      bool no_worse = true, better = false;
      for (const char* sc : {"sticking", "rebound", "dense"}) {
        const double co = o.at(std::string("cpu_time_s_") + sc).get<double>();
        const double cr = r.at(std::string("cpu_time_s_") + sc).get<double>();
        const double so = o.at(std::string("error_score_") + sc).get<double>();
        const double sr = r.at(std::string("error_score_") + sc).get<double>();
        no_worse = no_worse && co <= cr && so <= sr;
        better = better || co < cr || so < sr;
      }
      if (no_worse && better) dominated_per_scene = true;
    }
    CHECK(r.at("pareto_per_scene").get<bool>() == !dominated_per_scene);
    if (r.at("default").get<bool>()) ++defaults;
  }
  CHECK(defaults == 1);
}

TEST_CASE("adem bench --matrix both --quick: the sticking and the rebounding scene only", "[bench]") {
  const fs::path dir = fs::path(ADEM_BENCH_WORK) / "both";
  fs::remove_all(dir);
  REQUIRE(run("bench --matrix both --quick --out " + dir.string()) == 0);
  std::ifstream in(dir / "bench.json");
  const json combined = json::parse(in);
  CHECK(combined.at("matrices") == json::array({"settings", "rebound"}));
  CHECK_FALSE(fs::exists(dir / "dense"));
  for (const auto& r : combined.at("settings")) {
    CHECK(r.contains("error_score_sticking"));
    CHECK(r.contains("error_score_rebound"));
    CHECK_FALSE(r.contains("error_score_dense"));
  }
}
