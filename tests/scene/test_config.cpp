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
  apply_override(c, "deposition.gravity=0");
  CHECK(error_of([&] { resolve(c); }) == "deposition.gravity: must be > 0 m/s^2, got 0");
  c = SceneConfig{};
  apply_override(c, "material.rolling_friction=-0.1");
  CHECK(error_of([&] { resolve(c); }) == "material.rolling_friction: must be >= 0, got -0.1");
  // Without adhesion a sequential deposition needs rolling friction (a sphere on the floor rolls for ever without
  // it); a stream, or rolling friction, or adhesion, is accepted.
  for (const char* no_adhesion : {"material.work_of_adhesion=0", "contact.model=hertz"}) {
    c = SceneConfig{};
    apply_override(c, no_adhesion);
    CHECK(error_of([&] { resolve(c); }).rfind("material.rolling_friction: must be > 0 in a sequential deposition", 0) == 0);
    SceneConfig stream = c, rolling = c;
    apply_override(stream, "deposition.mode=stream");
    apply_override(rolling, "material.rolling_friction=0.05");
    CHECK_NOTHROW(resolve(stream));
    CHECK_NOTHROW(resolve(rolling));
  }
  c = SceneConfig{};
  CHECK(error_of([&] { apply_override(c, "novalue"); }).rfind("set: expects key=value", 0) == 0);
  const auto bad = write("adem_scene_bad.toml", "[deposition]\ncount = 10\nspeed = 3\n");
  c = SceneConfig{};
  CHECK(error_of([&] { load_toml(c, bad); }).rfind("deposition.speed: unknown key", 0) == 0);
  const auto broken = write("adem_scene_broken.toml", "[deposition\ncount = 10\n");
  CHECK(error_of([&] { load_toml(c, broken); }).find("adem_scene_broken.toml:1") != std::string::npos);
}

TEST_CASE("a mistyped key is answered with the closest key, and a wrong TOML type is an error, not a cast", "[config]") {
  SceneConfig c;
  // One letter off, two letters swapped: the intended key is named.
  CHECK(error_of([&] { apply_override(c, "material.restitutio=0.5"); }) ==
        "material.restitutio: unknown key (did you mean 'material.restitution'?) (see `adem deposit --list-keys`)");
  CHECK(error_of([&] { apply_override(c, "run.selep=true"); }).find("did you mean 'run.sleep'?") != std::string::npos);
  const auto typo = write("adem_scene_typo.toml", "[deposition]\nvelocty = 3\n");
  CHECK(error_of([&] { load_toml(c, typo); }).find("did you mean 'deposition.velocity'?") != std::string::npos);
  // Nothing close: no guess.
  CHECK(error_of([&] { apply_override(c, "particle.colour=3"); }).find("did you mean") == std::string::npos);
  // sleep = 1 is an integer, not a boolean (toml++ alone would read it as true).
  const auto integer = write("adem_scene_int_bool.toml", "[run]\nsleep = 1\n");
  CHECK(error_of([&] { load_toml(c, integer); }) == "run.sleep: must be true or false");
  const auto boolean = write("adem_scene_bool.toml", "[run]\nsleep = false\n");
  c = SceneConfig{};
  load_toml(c, boolean);
  CHECK_FALSE(c.run.sleep);
  // A string where a number belongs, a number where a string belongs.
  const auto text = write("adem_scene_text.toml", "[particle]\nradius = \"1e-6\"\n");
  CHECK(error_of([&] { load_toml(c, text); }).rfind("particle.radius:", 0) == 0);
  const auto number = write("adem_scene_number.toml", "[deposition]\nmode = 3\n");
  CHECK(error_of([&] { load_toml(c, number); }) == "deposition.mode: must be a string");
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

TEST_CASE("the paper's gravity check: the velocity increment of the fall and the release height that keeps it", "[config]") {
  // ΔU = sqrt(1 + 2gH/U0²) - 1 (paper Sec. 2.2). Case a: H = 4 L = 80 µm at 0.5 m/s, ΔU = 3.13e-3; r_p = 50 µm at
  // 0.5 m/s: H = 4 mm, ΔU = sqrt(1 + 0.31392) - 1 = 0.14626 (above the paper's 4 %).
  SceneConfig a;
  resolve(a);
  CHECK(gravity_velocity_increment(a.deposition) == Approx(std::sqrt(1.0 + 2.0 * 9.81 * 80e-6 / 0.25) - 1.0).epsilon(1e-12));
  CHECK(gravity_velocity_increment(a.deposition) < paper_velocity_increment_max);
  SceneConfig big;
  apply_override(big, "particle.radius=5e-5");
  resolve(big);
  CHECK(big.deposition.release_height == Approx(4e-3));
  CHECK(gravity_velocity_increment(big.deposition) == Approx(0.14626).epsilon(1e-4));
  // The inverse: H(ΔU = 4 %) = U0² (1.04² - 1) / (2g) = 0.25 · 0.0816 / 19.62 = 1.0398e-3 m, and back.
  const double h = release_height_for_increment(0.5, 9.81, 0.04);
  CHECK(h == Approx(0.25 * 0.0816 / 19.62).epsilon(1e-12));
  big.deposition.release_height = h;
  CHECK(gravity_velocity_increment(big.deposition) == Approx(0.04).epsilon(1e-12));
  // Under the scene's own gravity: a tenth of g, a tenth of the 2gH/U0² term.
  big.deposition.gravity = 0.981;
  CHECK(gravity_velocity_increment(big.deposition) == Approx(std::sqrt(1.0 + 0.1 * (1.04 * 1.04 - 1.0)) - 1.0).epsilon(1e-12));
}

TEST_CASE("the scene's other groups: omega/(E R) and the weight number", "[config]") {
  // Table 3 e at 50 um and its 10 um counterpart (docs/deposition.md): omega/(E R) = 0.03 / (1e8 * 25e-6) = 1.2e-5
  // and 0.03 / (1e8 * 5e-6) = 6e-5; B = (8/9) rho g r_p^2 / (omega theta_crit) = (8/9) 2500 9.81 (50e-6)^2 / (0.03 0.01)
  // = 0.18167 and 25 times less at 10 um.
  SceneConfig big, small;
  apply_override(big, "particle.radius=5e-5");
  apply_override(small, "particle.radius=1e-5");
  resolve(big);
  resolve(small);
  CHECK(elastic_group(big) == Approx(1.2e-5).epsilon(1e-12));
  CHECK(elastic_group(small) == Approx(6e-5).epsilon(1e-12));
  const double b = 8.0 / 9.0 * 2500.0 * 9.81 * 50e-6 * 50e-6 / (0.03 * 0.01);
  CHECK(weight_number(big) == Approx(b).epsilon(1e-12));
  CHECK(weight_number(small) == Approx(b / 25.0).epsilon(1e-12));
  // The similar 50 um scene of the similarity test (E / 5, g / 25) has the 10 um groups.
  apply_override(big, "material.youngs_modulus=2e7");
  apply_override(big, "deposition.gravity=0.3924");
  resolve(big);
  CHECK(elastic_group(big) == Approx(elastic_group(small)).epsilon(1e-12));
  CHECK(weight_number(big) == Approx(weight_number(small)).epsilon(1e-12));
  // A fixed rolling length replaces theta_crit R; no adhesion, no rolling yield: B is infinite.
  apply_override(small, "material.critical_rolling_length=1e-7");
  resolve(small);
  CHECK(weight_number(small) == Approx(b / 25.0 * (0.01 * 5e-6) / 1e-7).epsilon(1e-12));
  SceneConfig hertz;
  apply_override(hertz, "material.work_of_adhesion=0");
  apply_override(hertz, "material.rolling_friction=0.05");  // (rolling friction has no zero-load yield either)
  resolve(hertz);
  CHECK(std::isinf(weight_number(hertz)));
}
