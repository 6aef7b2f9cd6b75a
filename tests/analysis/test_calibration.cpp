// (E, e) calibration: the quadratic surrogate and the NLopt inversion on synthetic sweeps with a known answer.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "analysis/calibration.hpp"
#include "dem/common/error.hpp"

using namespace adem::analysis::calibration;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// A known smooth truth over u = log10 E ∈ [7, 10], e ∈ [0.3, 0.9] (quadratic, so the surrogate can be exact).
const Quadratic true_phi{0.05, 0.02, 0.10, 0.001, -0.01, 0.05};
const Quadratic true_Z{1.2, 0.15, 0.50, 0.002, -0.03, 0.20};

std::vector<Sample> grid(double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Sample> s;
  for (double u : {7.0, 8.0, 9.0, 10.0})
    for (double e : {0.3, 0.5, 0.7, 0.9})
      for (int rep = 0; rep < 2; ++rep) {
        Sample x;
        x.youngs_modulus = std::pow(10.0, u);
        x.restitution = e;
        x.volume_fraction = evaluate(true_phi, u, e) + noise * n01(rng);
        x.coordination = evaluate(true_Z, u, e) + 10.0 * noise * n01(rng);
        s.push_back(x);
      }
  return s;
}

}  // namespace

TEST_CASE("surrogate: exact quadratic data are fitted exactly", "[calibration]") {
  const Surrogate s = fit(grid(0.0, 1));
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK_THAT(s.phi[k], WithinAbs(true_phi[k], 1e-10));
    CHECK_THAT(s.Z[k], WithinAbs(true_Z[k], 1e-10));
  }
  CHECK(s.phi_rms < 1e-12);
  CHECK(s.samples == 32);
  CHECK(s.distinct_points == 16);
  CHECK(s.u_min == 7.0);
  CHECK(s.u_max == 10.0);
  CHECK(s.e_min == 0.3);
  CHECK(s.e_max == 0.9);
}

TEST_CASE("surrogate: the residual reports the noise", "[calibration]") {
  const Surrogate s = fit(grid(0.005, 7));
  // 32 runs, 6 parameters: the RMS residual estimates σ·sqrt((n - p)/n) ≈ 0.9σ.
  CHECK(s.phi_rms > 0.0035);
  CHECK(s.phi_rms < 0.0060);
  CHECK(s.Z_rms > 0.035);
  CHECK(s.Z_rms < 0.060);
}

TEST_CASE("calibrate: recovers a known (E, e) inside the box", "[calibration]") {
  const Surrogate s = fit(grid(0.0, 1));
  for (const auto& [u, e] : {std::pair{8.3, 0.42}, std::pair{9.6, 0.81}, std::pair{7.2, 0.65}}) {
    Target t;
    t.volume_fraction = evaluate(true_phi, u, e);
    t.coordination = evaluate(true_Z, u, e);
    const Result r = calibrate(s, t);
    INFO("u = " << u << " e = " << e << " -> " << std::log10(r.youngs_modulus) << ", " << r.restitution);
    CHECK_THAT(std::log10(r.youngs_modulus), WithinAbs(u, 1e-4));
    CHECK_THAT(r.restitution, WithinAbs(e, 1e-4));
    CHECK(r.misfit < 1e-8);
    CHECK_FALSE(r.on_boundary);
    CHECK_THAT(r.volume_fraction, WithinAbs(t.volume_fraction, 1e-6));
  }
}

TEST_CASE("calibrate: an unreachable target ends on the box, at the closest point", "[calibration]") {
  const Surrogate s = fit(grid(0.0, 1));
  Target t;
  t.volume_fraction = 0.0;  // below every value of the truth over the box
  t.coordination = 0.0;
  const Result r = calibrate(s, t);
  CHECK(r.on_boundary);
  CHECK(r.misfit > 1.0);
  // brute force over a fine grid: no point of the box does better
  double best = 1e300;
  for (int i = 0; i <= 300; ++i)
    for (int j = 0; j <= 300; ++j) {
      const double u = 7.0 + 3.0 * i / 300.0, e = 0.3 + 0.6 * j / 300.0;
      const double dp = (evaluate(s.phi, u, e) - t.volume_fraction) / t.phi_scale;
      const double dz = (evaluate(s.Z, u, e) - t.coordination) / t.Z_scale;
      best = std::min(best, dp * dp + dz * dz);
    }
  CHECK(r.misfit <= best * (1.0 + 1e-9));
}

TEST_CASE("calibrate: degenerate designs and bad targets are refused", "[calibration][validation]") {
  std::vector<Sample> line;
  for (double u : {7.0, 8.0, 9.0, 10.0, 11.0, 12.0}) line.push_back({std::pow(10.0, u), 0.5, 0.2, 2.0, "", 0, ""});
  CHECK_THROWS_AS(fit(line), adem::InputError);
  Target t;
  t.phi_scale = 0.0;
  CHECK_THROWS_AS(calibrate(fit(grid(0.0, 1)), t), adem::InputError);
}

TEST_CASE("read_sweep: summary.json and summary.csv, label filter, fixed values for absent columns", "[calibration]") {
  const auto dir = std::filesystem::temp_directory_path() / "adem_test_calibration";
  std::filesystem::create_directories(dir);
  {
    std::ofstream j(dir / "summary.json");
    j << R"([{"index":0,"label":"a","seed":1,"material.youngs_modulus":1e8,"material.restitution":0.5,)"
      << R"("volume_fraction":0.2,"coordination_number":2.4},)"
      << R"({"index":1,"label":"b","seed":2,"material.youngs_modulus":"1e+09","material.restitution":"0.7",)"
      << R"("volume_fraction":0.3,"coordination_number":2.9}])";
  }
  const auto all = read_sweep(dir);
  REQUIRE(all.size() == 2);
  CHECK(all[1].youngs_modulus == 1e9);
  CHECK(all[1].restitution == 0.7);
  CHECK(all[1].seed == 2);
  CHECK(read_sweep(dir, "b").size() == 1);
  CHECK_THROWS_AS(read_sweep(dir, "zz"), adem::InputError);
  {
    std::ofstream c(dir / "s.csv");
    c << "index,label,seed,material.youngs_modulus,volume_fraction,coordination_number\n"
      << "0,\"a\",1,1e7,0.25,2.6\n1,a,2,1e10,0.15,2.1\n";
  }
  CHECK_THROWS_AS(read_sweep(dir / "s.csv"), adem::InputError);  // no restitution column and no fixed value
  const auto csv = read_sweep(dir / "s.csv", "a", 0.0, 0.5);
  REQUIRE(csv.size() == 2);
  CHECK(csv[0].label == "a");
  CHECK(csv[0].youngs_modulus == 1e7);
  CHECK(csv[1].restitution == 0.5);
  CHECK(csv[1].coordination == 2.1);
  // Where the table has the figures' reading of the slab (the surface columns of a sweep's summary), φ and Z are
  // that reading's, not the top reading's; a null surface value (an older run) falls back to the top reading.
  {
    std::ofstream c(dir / "r.csv");
    c << "label,seed,reading,material.youngs_modulus,material.restitution,volume_fraction,coordination_number,"
         "volume_fraction_surface,coordination_number_surface\n"
      << "a,1,rolling-length-50nm,1e8,0.5,0.16,2.11,0.17,2.13\n"
      << "a,2,rolling-length-50nm,1e8,0.5,0.15,2.10,,\n";
    std::ofstream j(dir / "r.json");
    j << R"([{"label":"a","seed":1,"material.youngs_modulus":1e8,"material.restitution":0.5,"volume_fraction":0.16,)"
      << R"("coordination_number":2.11,"volume_fraction_surface":0.17,"coordination_number_surface":null}])";
  }
  const auto surface = read_sweep(dir / "r.csv");
  REQUIRE(surface.size() == 2);
  CHECK(surface[0].volume_fraction == 0.17);
  CHECK(surface[0].coordination == 2.13);
  CHECK(surface[0].reading == "rolling-length-50nm");
  CHECK(surface[1].volume_fraction == 0.15);  // an empty surface field: the top reading
  CHECK(surface[1].coordination == 2.10);
  const auto mixed = read_sweep(dir / "r.json");
  CHECK(mixed[0].volume_fraction == 0.17);
  CHECK(mixed[0].coordination == 2.11);
  std::filesystem::remove_all(dir);
}

TEST_CASE("aggregate: seed means and sample standard deviations per (label, E, e)", "[calibration]") {
  const std::vector<Sample> s{{1e8, 0.5, 0.20, 2.4, "a", 1, ""}, {1e8, 0.5, 0.22, 2.6, "a", 2, ""}, {1e9, 0.5, 0.30, 3.0, "a", 1, ""},
                              {1e8, 0.5, 0.40, 3.5, "c", 1, ""}};
  const auto p = aggregate(s);
  REQUIRE(p.size() == 3);
  CHECK(p[0].runs == 2);
  CHECK_THAT(p[0].phi_mean, WithinAbs(0.21, 1e-15));
  CHECK_THAT(p[0].phi_sd, WithinAbs(std::sqrt(2.0) * 0.01, 1e-15));
  CHECK_THAT(p[0].Z_sd, WithinAbs(std::sqrt(2.0) * 0.1, 1e-14));
  CHECK(p[1].runs == 1);
  CHECK(p[1].phi_sd == 0.0);
  CHECK(p[2].label == "c");
}

TEST_CASE("the calibration record gives the sweep's range in pascals and flags a calibration on its boundary",
          "[calibration]") {
  const Surrogate s = fit(grid(0.0, 1));
  Target inside;
  inside.volume_fraction = evaluate(true_phi, 8.3, 0.42);
  inside.coordination = evaluate(true_Z, 8.3, 0.42);
  Target outside;  // below every value of the truth over the box
  outside.volume_fraction = 0.0;
  outside.coordination = 0.0;
  const Result in = calibrate(s, inside), out = calibrate(s, outside);
  const auto j = calibration_json("sweep.csv", "a", inside, s, in);
  CHECK_THAT(j["surrogate"]["youngs_modulus_range"][0].get<double>(), WithinRel(1e7, 1e-12));  // u = log10(E/Pa)
  CHECK_THAT(j["surrogate"]["youngs_modulus_range"][1].get<double>(), WithinRel(1e10, 1e-12));
  CHECK(j["surrogate"]["runs"] == 32);
  CHECK(j["target"]["volume_fraction_scale"] == inside.phi_scale);
  CHECK_THAT(j["calibrated"]["restitution"].get<double>(), WithinAbs(0.42, 1e-4));
  CHECK(j["calibrated"]["on_boundary"] == false);
  CHECK(calibration_json("sweep.csv", "a", outside, s, out)["calibrated"]["on_boundary"] == true);
  using Catch::Matchers::Contains;
  CHECK_THAT(calibration_text("sweep.csv", outside, s, out), Contains("on the sweep's boundary"));
  CHECK_THAT(calibration_text("sweep.csv", inside, s, in), !Contains("on the sweep's boundary"));
  CHECK_THAT(calibration_text("sweep.csv", inside, s, in), Contains("32 runs, 16 distinct (E, e)"));
}

namespace {

// The grid above relabelled: its runs as case `label` under `reading`, the truth shifted by (dphi, dZ), u in
// [u_lo, 10].
std::vector<Sample> relabelled(const std::string& label, const std::string& reading, double dphi, double dZ,
                               double u_lo = 7.0) {
  std::vector<Sample> out;
  for (Sample x : grid(0.0, 1)) {
    if (std::log10(x.youngs_modulus) < u_lo - 1e-9) continue;
    x.label = label;
    x.reading = reading;
    x.volume_fraction += dphi;
    x.coordination += dZ;
    out.push_back(x);
  }
  return out;
}

std::string error_key(const std::function<void()>& f) {
  try {
    f();
  } catch (const adem::InputError& e) {
    return e.key();
  }
  return "";
}

}  // namespace

TEST_CASE("joint calibration: one (E, e) for two cases, in the range both sweeps cover", "[calibration]") {
  // Case c packs 0.1 denser and 0.5 contacts higher than a; the targets are both cases at (u, e) = (8.6, 0.55).
  std::vector<Sample> s = relabelled("a", "", 0.0, 0.0);
  const std::vector<Sample> c = relabelled("c", "", 0.1, 0.5, 8.0);
  s.insert(s.end(), c.begin(), c.end());
  Target ta, tc;
  ta.volume_fraction = evaluate(true_phi, 8.6, 0.55);
  ta.coordination = evaluate(true_Z, 8.6, 0.55);
  tc.volume_fraction = ta.volume_fraction + 0.1;
  tc.coordination = ta.coordination + 0.5;
  const auto choices = calibrate_choices(s, {{"a", ta}, {"c", tc}});
  REQUIRE(choices.size() == 1);
  const Choice& j = choices.front();
  CHECK_THAT(std::log10(j.result.youngs_modulus), WithinAbs(8.6, 1e-4));
  CHECK_THAT(j.result.restitution, WithinAbs(0.55, 1e-4));
  CHECK(j.result.misfit < 1e-8);
  REQUIRE(j.labels.size() == 2);
  CHECK_THAT(j.labels[1].volume_fraction, WithinAbs(tc.volume_fraction, 1e-6));
  CHECK(j.labels[1].surrogate.u_min == 8.0);
  // A target below c's range (u = 7.5) ends on the common range's edge u = 8, not inside a's wider range.
  ta.volume_fraction = evaluate(true_phi, 7.5, 0.55);
  ta.coordination = evaluate(true_Z, 7.5, 0.55);
  tc.volume_fraction = ta.volume_fraction + 0.1;
  tc.coordination = ta.coordination + 0.5;
  const Choice edge = calibrate_choices(s, {{"a", ta}, {"c", tc}}).front();
  CHECK_THAT(std::log10(edge.result.youngs_modulus), WithinAbs(8.0, 1e-6));
  CHECK(edge.result.on_boundary);
  // Each case alone reaches its own target (the sum is not a shortcut for one of them).
  CHECK(calibrate_choices(s, {{"a", ta}}).front().result.misfit < 1e-8);
  // A case the sweep does not have, or two sweeps without a common range, are refused.
  CHECK(error_key([&] { calibrate_choices(s, {{"a", ta}, {"d", tc}}); }) == "labels");
  std::vector<Sample> apart = relabelled("a", "", 0.0, 0.0);
  for (Sample& x : apart) x.restitution *= 0.5;  // e in [0.15, 0.45]
  const std::vector<Sample> high = relabelled("c", "", 0.0, 0.0);
  for (Sample x : high) {
    x.restitution = x.restitution * 0.5 + 0.5;  // e in [0.65, 0.95]
    apart.push_back(x);
  }
  CHECK(error_key([&] { calibrate_choices(apart, {{"a", ta}, {"c", tc}}); }) == "labels");
}

TEST_CASE("discrete choices: one calibration per reading, the reachable reading first", "[calibration]") {
  // Under "near" the target lies inside the surrogate's range; under "far" (0.2 denser everywhere) it does not.
  std::vector<Sample> s = relabelled("a", "far", 0.2, 0.0);
  const std::vector<Sample> near = relabelled("a", "near", 0.0, 0.0);
  s.insert(s.end(), near.begin(), near.end());
  Target t;
  t.volume_fraction = evaluate(true_phi, 9.1, 0.6);
  t.coordination = evaluate(true_Z, 9.1, 0.6);
  const auto both = calibrate_choices(s, t);
  REQUIRE(both.size() == 2);
  CHECK(both[0].reading == "near");
  CHECK(both[0].result.misfit < 1e-8);
  CHECK(both[1].reading == "far");
  CHECK(both[1].result.misfit > 1.0);
  const auto far = calibrate_choices(s, t, {"far"});
  REQUIRE(far.size() == 1);
  CHECK(far[0].reading == "far");
  CHECK(error_key([&] { calibrate_choices(s, t, {"middle"}); }) == "readings");
  CHECK(error_key([&] { calibrate_choices(grid(0.0, 1), t, {"near"}); }) == "readings");
}

TEST_CASE("paper targets: Table 3's rows by label at the given scales, an unknown label refused", "[calibration]") {
  Target scales;
  scales.phi_scale = 0.02;
  const auto ac = paper_targets({"a", "c"}, scales);
  REQUIRE(ac.size() == 2);
  CHECK(ac[1].label == "c");
  CHECK(ac[1].target.volume_fraction == adem::analysis::paper::table3[2].volume_fraction);
  CHECK(ac[1].target.coordination == adem::analysis::paper::table3[2].coordination);
  CHECK(ac[1].target.phi_scale == 0.02);
  const auto single = paper_targets({}, scales);
  REQUIRE(single.size() == 1);
  CHECK(single[0].label.empty());
  CHECK(single[0].target.volume_fraction == scales.volume_fraction);
  CHECK(error_key([] { paper_targets({"a", "h"}, Target{}); }) == "labels");
}
