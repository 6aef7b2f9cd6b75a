// Scene configuration: defaults, TOML + --set, derived values, and one clear error per bad key.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "dem/common/error.hpp"
#include "dem/scene/config.hpp"

using namespace adem;
using namespace adem::scene;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("defaults resolve to the paper's case a", "[config]") {
  SceneConfig c;
  resolve(c);
  CHECK(c.deposition.count == 1000);
  CHECK(c.deposition.box_length == Approx(20e-6));
  CHECK(c.deposition.release_height == Approx(80e-6));
  CHECK(c.deposition.velocity == 0.5);
  CHECK(c.material.work_of_adhesion == 0.03);
  CHECK(c.run.max_time > 0.0);
  CHECK(c.release_mode() == ReleaseMode::sequential);
}

TEST_CASE("TOML file and --set overrides", "[config]") {
  const auto f = write("adem_scene_test.toml", R"(
[particle]
radius = 5e-6
[deposition]
count = 200
mode = "stream"
[run]
sleep = false
)");
  SceneConfig c;
  load_toml(c, f);
  apply_override(c, "deposition.velocity=2");
  apply_override(c, "run.seed = 7");
  apply_override(c, "deposition.mode=sequential");
  resolve(c);
  CHECK(c.particle.radius == 5e-6);
  CHECK(c.deposition.count == 200);
  CHECK(c.deposition.velocity == 2.0);
  CHECK(c.run.seed == 7);
  CHECK_FALSE(c.run.sleep);
  CHECK(c.deposition.box_length == Approx(100e-6));  // 20 r_p
  CHECK(c.release_mode() == ReleaseMode::sequential);
  // the resolved configuration round-trips through JSON
  const auto j = to_json(c);
  CHECK(j["particle"]["radius"].get<double>() == 5e-6);
  CHECK(j["deposition"]["box_length"].get<double>() == Approx(100e-6));
}

TEST_CASE("bad keys and values give one error naming the key and the range", "[config]") {
  SceneConfig c;
  CHECK(error_of([&] { apply_override(c, "particle.colour=3"); }).rfind("particle.colour: unknown key", 0) == 0);
  CHECK(error_of([&] { apply_override(c, "deposition.count=abc"); }).rfind("deposition.count:", 0) == 0);
  c = SceneConfig{};
  apply_override(c, "particle.radius=-1e-6");
  CHECK(error_of([&] { resolve(c); }) == "particle.radius: must be > 0 m, got -1e-06");
  c = SceneConfig{};
  apply_override(c, "material.restitution=1.2");
  CHECK(error_of([&] { resolve(c); }) == "material.restitution: must be in [0, 1], got 1.2");
  c = SceneConfig{};
  apply_override(c, "material.youngs_modulus=nan");
  CHECK(error_of([&] { resolve(c); }) == "material.youngs_modulus: must be a finite number, got nan");
  c = SceneConfig{};
  apply_override(c, "deposition.mode=fast");
  CHECK(error_of([&] { resolve(c); }).rfind("deposition.mode: must be one of sequential, stream", 0) == 0);
  c = SceneConfig{};
  apply_override(c, "run.jkr_solver=fast");
  CHECK(error_of([&] { resolve(c); }) == "run.jkr_solver: must be one of newton, closed, got 'fast'");
  c = SceneConfig{};
  apply_override(c, "run.sleep_periods=0");
  CHECK(error_of([&] { resolve(c); }) == "run.sleep_periods: must be in (0, 100], got 0");
  c = SceneConfig{};
  CHECK(error_of([&] { apply_override(c, "novalue"); }).rfind("set: expects key=value", 0) == 0);
  const auto bad = write("adem_scene_bad.toml", "[deposition]\ncount = 10\nspeed = 3\n");
  c = SceneConfig{};
  CHECK(error_of([&] { load_toml(c, bad); }).rfind("deposition.speed: unknown key", 0) == 0);
  const auto broken = write("adem_scene_broken.toml", "[deposition\ncount = 10\n");
  CHECK(error_of([&] { load_toml(c, broken); }).find("adem_scene_broken.toml:1") != std::string::npos);
}

TEST_CASE("the resolved scene printed as TOML reads back to the same scene", "[config]") {
  SceneConfig c;
  apply_override(c, "particle.radius=5e-6");
  apply_override(c, "deposition.mode=stream");
  resolve(c);
  const auto f = write("adem_scene_roundtrip.toml", to_toml(c));
  SceneConfig back;
  load_toml(back, f);
  CHECK(to_json(back) == to_json(c));
}

TEST_CASE("a stored scene identity reads back with later keys at the values it ran with", "[config]") {
  // A checkpoint stores scene_identity(); one written before a key existed must still match the scene it ran.
  SceneConfig c;
  resolve(c);
  auto j = nlohmann::json::parse(scene_identity(c));
  CHECK(scene_identity_read_back(j.dump()) == scene_identity(c));
  // Before run.sleep_periods existed the quiet time was two periods: a checkpoint without the key is that scene,
  // not today's default of one period.
  REQUIRE(c.run.sleep_periods == 1.0);
  j["run"].erase("sleep_periods");  // as an older version wrote it
  CHECK(scene_identity_read_back(j.dump()) != scene_identity(c));
  SceneConfig two = c;
  two.run.sleep_periods = 2.0;
  CHECK(scene_identity_read_back(j.dump()) == scene_identity(two));
  CHECK(legacy_defaults().run.sleep_periods == 2.0);
  SceneConfig defaults;
  CHECK(to_json(legacy_defaults()).dump() != to_json(defaults).dump());
  defaults.run.sleep_periods = 2.0;
  CHECK(to_json(legacy_defaults()).dump() == to_json(defaults).dump());  // the only key whose default changed
  auto unknown = j;
  unknown["run"]["colour"] = 3;
  CHECK(scene_identity_read_back(unknown.dump()).empty());
  auto mistyped = j;
  mistyped["run"]["sleep"] = "yes";
  CHECK(scene_identity_read_back(mistyped.dump()).empty());
  CHECK(scene_identity_read_back("not json").empty());
}
