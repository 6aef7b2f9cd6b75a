// The readings of the paper and the profile that names them (workflow/profile.hpp): each reading's ξ_crit against
// its definition, the literal reading equal to the built-in defaults, a profile's keys under a plan's own and over
// nothing else, and each kind of bad profile refused with the key it names.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "dem/common/error.hpp"
#include "workflow/profile.hpp"
#include "workflow/sweep.hpp"

using namespace adem;
using namespace adem::workflow;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(ADEM_WORKFLOW_WORK) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// The yield length of a resolved scene: ξ_crit = θ_crit·R with R = r_p/2 (docs/physics.md), or the fixed length.
double xi_crit(const scene::SceneConfig& c) {
  return c.material.critical_rolling_length > 0.0 ? c.material.critical_rolling_length
                                                  : c.material.critical_rolling_angle * 0.5 * c.particle.radius;
}

scene::SceneConfig under(const Reading& r, double radius) {
  scene::SceneConfig c;
  c.particle.radius = radius;
  for (const auto& [k, v] : r.keys) scene::apply_override(c, k + "=" + v);
  scene::resolve(c);
  return c;
}

// The InputError's key, or "" when the call does not throw one.
template <class F>
std::string error_key(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

}  // namespace

TEST_CASE("each rolling reading gives the yield length it names, and the literal one is the defaults",
          "[workflow][profile]") {
  for (double r_p : {1e-6, 10e-6, 50e-6}) {
    INFO("r_p = " << r_p);
    CHECK_THAT(xi_crit(under(reading("rolling-reduced-radius", "t"), r_p)), Catch::Matchers::WithinRel(0.01 * r_p / 2, 1e-12));
    CHECK_THAT(xi_crit(under(reading("rolling-particle-radius", "t"), r_p)), Catch::Matchers::WithinRel(0.01 * r_p, 1e-12));
    CHECK_THAT(xi_crit(under(reading("rolling-length-5nm", "t"), r_p)), Catch::Matchers::WithinRel(5e-9, 1e-12));
    CHECK_THAT(xi_crit(under(reading("rolling-length-50nm", "t"), r_p)), Catch::Matchers::WithinRel(5e-8, 1e-12));
  }
  // R1 is DESIGN's literal reading: the same scene as the built-in defaults; R2 is not.
  scene::SceneConfig defaults;
  scene::resolve(defaults);
  CHECK(scene::scene_identity(under(reading("rolling-reduced-radius", "t"), defaults.particle.radius)) ==
        scene::scene_identity(defaults));
  CHECK(scene::scene_identity(under(reading("rolling-particle-radius", "t"), defaults.particle.radius)) !=
        scene::scene_identity(defaults));
  // Names are unique; an unknown one names the allowed ones.
  for (std::size_t i = 0; i < readings().size(); ++i)
    for (std::size_t j = i + 1; j < readings().size(); ++j) CHECK(readings()[i].name != readings()[j].name);
  try {
    reading("rolling-diameter", "profile.readings");
    FAIL("an unknown reading was accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == "profile.readings");
    CHECK(std::string(e.what()).find("rolling-particle-radius") != std::string::npos);
  }
}

TEST_CASE("a profile: its readings' keys then its scene keys, and each bad profile refused by key",
          "[workflow][profile]") {
  const fs::path d = fresh("profile");
  const Profile p = load_profile(write(d / "p.toml", "[profile]\nname = \"paper\"\nreadings = [\"rolling-length-50nm\"]\n"
                                                     "[scene]\n\"material.youngs_modulus\" = 3e8\n"));
  CHECK(p.name == "paper");
  REQUIRE(p.keys.size() == 2);
  CHECK(p.keys[0] == KeyValues::value_type{"material.critical_rolling_length", "5e-08"});
  CHECK(p.keys[1] == KeyValues::value_type{"material.youngs_modulus", "3e+08"});
  CHECK(describe(p).find("rolling-length-50nm") != std::string::npos);

  CHECK(error_key([&] { load_profile(write(d / "a.toml", "[profile]\nreadings = [\"rolling-diameter\"]\n")); }) ==
        "profile.readings");
  CHECK(error_key([&] {
          load_profile(write(d / "b.toml", "[profile]\nreadings = [\"rolling-particle-radius\", \"rolling-reduced-radius\"]\n"));
        }) == "profile.readings");
  CHECK(error_key([&] { load_profile(write(d / "c.toml", "[scene]\n\"material.rolling_stiffnes\" = 1\n")); }) ==
        "material.rolling_stiffnes");
  CHECK(error_key([&] { load_profile(write(d / "e.toml", "[scene]\n\"material.restitution\" = 1.5\n")); }) ==
        "material.restitution");
  CHECK(error_key([&] { load_profile(write(d / "f.toml", "[profile]\nreading = [\"rolling-length-50nm\"]\n")); }) ==
        "profile.reading");
  CHECK(error_key([&] { load_profile(write(d / "g.toml", "[base]\n\"material.restitution\" = 0.5\n")); }) == "base");
  CHECK(error_key([&] { load_profile(d / "missing.toml"); }) == "profile");
  // "none" is the built-in defaults whatever the plan names.
  CHECK(choose_profile("none", d / "p.toml").none());
  CHECK(choose_profile("", d / "p.toml").name == "paper");
  CHECK(choose_profile("", {}).none());
}

TEST_CASE("a plan's profile lies under its keys: base, grid and --set over it, regimes too", "[workflow][profile]") {
  const fs::path d = fresh("plan-profile");
  write(d / "paper-profile.toml", "[profile]\nreadings = [\"rolling-particle-radius\"]\n"
                                  "[scene]\n\"material.restitution\" = 0.7\n\"run.max_step_ratio\" = 2\n");
  write(d / "other.toml", "[profile]\nreadings = [\"rolling-length-5nm\"]\n");
  const fs::path plan = write(d / "plan.toml",
                              "[plan]\nprofile = \"paper-profile.toml\"\n[[regime]]\nbelow_ad = 1\n\"run.max_step_ratio\" = 8\n"
                              "[base]\n\"deposition.count\" = 10\n\"material.restitution\" = 0.4\n"
                              "[grid]\n\"deposition.velocity\" = [0.5, 20.0]\n");
  const SweepPlan p = load_plan(plan);
  REQUIRE(p.cases.size() == 2);
  CHECK(p.profile.name == "paper-profile");
  for (const SweepCase& c : p.cases) {
    CHECK(c.config.material.critical_rolling_angle == 0.02);  // the profile's reading
    CHECK(c.config.material.restitution == 0.4);              // the plan's base over the profile
  }
  // At U0 = 20 m/s (Ad < 1) the regime's step ratio replaces the profile's; at 0.5 m/s (Ad = 48) the profile's stays.
  CHECK(p.cases[0].config.run.max_step_ratio == 2.0);
  CHECK(p.cases[1].config.run.max_step_ratio == 8.0);

  const SweepPlan none = load_plan(plan, false, {"none", {}});
  CHECK(none.profile.none());
  CHECK(none.cases[0].config.material.critical_rolling_angle == scene::SceneConfig{}.material.critical_rolling_angle);
  CHECK(none.cases[0].config.material.restitution == 0.4);

  const SweepPlan other = load_plan(plan, false, {(d / "other.toml").string(), {"material.restitution=0.9"}});
  CHECK(other.cases[0].config.material.critical_rolling_length == 5e-9);
  CHECK(other.cases[0].config.material.restitution == 0.9);  // --set over the plan's base

  CHECK(error_key([&] { load_plan(plan, false, {"", {"material.restitution"}}); }) == "set");
  CHECK(error_key([&] { load_plan(plan, false, {"", {"material.restitutio=0.5"}}); }) == "material.restitutio");
  CHECK(error_key([&] { load_plan(plan, false, {(d / "nope.toml").string(), {}}); }) == "profile");
  const fs::path bad = write(d / "bad.toml", "[plan]\nprofile = \"absent.toml\"\n[base]\n\"deposition.count\" = 10\n");
  CHECK(error_key([&] { load_plan(bad); }) == "profile");
}

TEST_CASE("every figure plan runs under the project's paper profile", "[workflow][profile]") {
  const fs::path plans = ADEM_PLANS_DIR;
  const Profile paper = load_profile(plans / "paper-profile.toml");
  CHECK_FALSE(paper.readings.empty());
  for (const char* plan : {"structure.toml", "phi-u-omega.toml", "high-ad.toml", "table3.toml", "table1.toml"}) {
    INFO(plan);
    const SweepPlan p = load_plan(plans / plan, true);
    CHECK(p.profile.file == plans / "paper-profile.toml");
    CHECK(p.profile.keys == paper.keys);
  }
}
