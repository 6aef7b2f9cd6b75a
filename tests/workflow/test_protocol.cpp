// The figures' protocol in one place (workflow/sweep.hpp): apply_paper_protocol on both sides of each limit, and the
// figure plans, whose regimes are TOML, expand to the same release mode and step ratio at every case.
#include <catch2/catch.hpp>
#include <string>

#include "workflow/sweep.hpp"

using namespace adem;
using namespace adem::workflow;

namespace {

// A scene of Ad = ad (r_p = 50 µm, ω = 1 mJ/m²: U0 from Ad).
scene::SceneConfig at_ad(double ad) {
  scene::SceneConfig c;
  c.particle.radius = 50e-6;
  c.material.work_of_adhesion = 1e-3;
  c.deposition.velocity = scene::velocity_for_adhesion(ad, c.material.work_of_adhesion, c.particle.density,
                                                       c.particle.radius);
  return c;
}

}  // namespace

TEST_CASE("the paper's protocol: stream below Ad = 0.3, the adaptive step and the list patches below 0.01", "[workflow][protocol]") {
  struct Side {
    double ad;
    const char* mode;
    double ratio;
  };
  for (const Side s : {Side{0.5, "sequential", 1.0}, Side{0.25, "stream", 1.0}, Side{0.012, "stream", 1.0},
                       Side{0.008, "stream", paper_max_step_ratio}, Side{1e-5, "stream", paper_max_step_ratio}}) {
    scene::SceneConfig c = at_ad(s.ad);
    c.deposition.mode = "stream";  // what the protocol replaces either way
    c.run.max_step_ratio = 3.0;
    c.run.patch_lists = s.ad > 0.1;  // (the protocol sets it either way)
    apply_paper_protocol(c);
    INFO("Ad = " << s.ad);
    CHECK_THAT(scene::adhesion_parameter(c), Catch::Matchers::WithinRel(s.ad, 1e-12));
    CHECK(c.deposition.mode == s.mode);
    CHECK(c.run.max_step_ratio == s.ratio);
    CHECK(c.run.patch_lists == (s.ratio > 1.0));  // the list patches with the adaptive step, in the corner
  }
}

TEST_CASE("the figure plans expand to the paper's protocol at every case", "[workflow][protocol]") {
  for (const char* plan : {"phi-u-omega.toml", "table3.toml"})
    for (bool quick : {false, true}) {
      const SweepPlan p = load_plan(std::string(ADEM_PLANS_DIR) + "/" + plan, quick);
      REQUIRE(p.cases.size() > 4);
      int stream = 0, adaptive = 0;
      for (const SweepCase& c : p.cases) {
        scene::SceneConfig expected = c.config;
        apply_paper_protocol(expected);
        INFO(plan << (quick ? " (quick)" : "") << " case " << c.index << ", Ad " << scene::adhesion_parameter(c.config));
        CHECK(c.config.deposition.mode == expected.deposition.mode);
        CHECK(c.config.run.max_step_ratio == expected.run.max_step_ratio);
        CHECK(c.config.run.patch_lists == expected.run.patch_lists);
        stream += c.config.deposition.mode == "stream";
        adaptive += c.config.run.max_step_ratio > 1.0;
      }
      // Both sides of both limits occur in the full plans (the quick ones stop above Ad = 0.01).
      if (!quick) {
        CHECK(stream > 0);
        CHECK(adaptive > 0);
        CHECK(stream < static_cast<int>(p.cases.size()));
      }
    }
}
