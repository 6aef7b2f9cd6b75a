// The study behind adem analyze (analysis/study.hpp): packings and summaries read and analysed together, the
// ensemble made only where there are two runs with an Ad (or a summary alone), the output names of inputs that
// share a stem, and the option parsers' one-line errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "analysis/study.hpp"
#include "dem/common/error.hpp"
#include "fixtures.hpp"

using namespace adem::analysis;
using Catch::Matchers::WithinRel;

namespace {

// A simple cubic packing (r = 1 µm, 4 × 4 columns, `layers` layers) in dir/NAME/packing.h5, deposited at U0.
std::string cubic_run(const std::filesystem::path& dir, const std::string& name, double velocity, int layers = 6) {
  std::filesystem::create_directories(dir / name);
  const nlohmann::json config = {{"particle", {{"radius", 1e-6}, {"density", 2500.0}}},
                                 {"material", {{"work_of_adhesion", 0.03}}},
                                 {"deposition", {{"velocity", velocity}, {"count", 96}}}};
  const auto path = dir / name / "packing.h5";
  fixtures::write_packing_h5(path, fixtures::simple_cubic(4, 4, layers, 1e-6), config);
  return path.string();
}

}  // namespace

TEST_CASE("analysis study: two runs with Ad and a summary make an ensemble and one packing alone does not",
          "[analysis][study]") {
  const auto dir = fixtures::temp_dir("study");
  const std::string a = cubic_run(dir, "run1", 0.5), b = cubic_run(dir, "run2", 1.0);
  const auto summary = dir / "s.json";
  std::ofstream(summary) << R"({"volume_fraction": 0.2, "coordination_number": 2.5, "adhesion_parameter": 30})";

  const Study s = run_study({a, b, summary.string()}, {});
  REQUIRE(s.packings.size() == 2);
  CHECK(s.packings[0].dir_name == "run1_packing");  // the shared stem "packing" takes its folder's name
  CHECK(s.packings[1].dir_name == "run2_packing");
  REQUIRE(s.runs.size() == 3);
  // Ad = ω/(2ρU0²R), R = r_p/2: 48 at 0.5 m/s, a quarter of it at 1 m/s; the summary's as given.
  CHECK_THAT(s.runs[0].adhesion, WithinRel(48.0, 1e-12));
  CHECK_THAT(s.runs[1].adhesion, WithinRel(12.0, 1e-12));
  CHECK(s.runs[2].adhesion == 30.0);
  // The runs of the packings carry their own analysis: simple cubic, φ = π/6 in the slab, Z = 4 + the floor's
  // and the top's missing neighbours are outside the 0.3h–0.8h slab.
  CHECK(s.runs[0].volume_fraction == s.packings[0].analysis.volume_fraction);
  CHECK_THAT(s.runs[0].volume_fraction, WithinRel(std::acos(-1.0) / 6.0, 0.02));
  CHECK(s.runs[0].coordination == s.packings[0].analysis.coordination_number);
  CHECK(s.ensemble);
  CHECK(ensemble_json(s).at("runs").size() == 3);
  CHECK(study_report(s).find("run2_packing") != std::string::npos);

  const Study one = run_study({a}, {});
  REQUIRE(one.packings.size() == 1);
  CHECK(one.packings[0].dir_name.empty());  // a single packing writes into the output folder itself
  CHECK(one.runs.size() == 1);
  CHECK_FALSE(one.ensemble);
  CHECK(ensemble_json(one).is_null());

  const Study alone = run_study({summary.string()}, {});
  CHECK(alone.packings.empty());
  CHECK(alone.ensemble);
  std::filesystem::remove_all(dir);
}

TEST_CASE("analysis study: the tables of a packing, with and without a contact list", "[analysis][study]") {
  auto names = [](const PackingAnalysis& a) {
    std::vector<std::string> n;
    for (const auto& [name, text] : packing_tables(a)) n.push_back(name);
    return n;
  };
  Packing p = fixtures::simple_cubic(4, 4, 6, 1e-6);
  const PackingAnalysis bare = analyze(p);
  CHECK(names(bare) == std::vector<std::string>{"pz.csv", "gr.csv", "profile.csv"});
  for (const auto& [name, text] : packing_tables(bare)) CHECK_FALSE(text.empty());
  // Every lattice contact with a normal and a tangential force spread over a decade: the force histograms join.
  std::vector<Contact> cs;
  for (const auto& [i, j] : geometric_contacts(p)) {
    Contact c;
    c.i = static_cast<std::int64_t>(i);
    c.j = static_cast<std::int64_t>(j);
    const double f = 1e-9 * (1.0 + static_cast<double>(cs.size() % 10));
    c.normal_force = cs.size() % 5 == 0 ? -0.3 * f : f;
    c.tangential_force = adem::Vec3(0.2 * f, 0.1 * f, 0.0);
    cs.push_back(c);
  }
  p.contacts = cs;
  const PackingAnalysis loaded = analyze(p);
  REQUIRE(loaded.forces.available);
  CHECK(names(loaded) == std::vector<std::string>{"pz.csv", "gr.csv", "profile.csv", "pf_signed_lin.csv",
                                                  "pf_normal_lin.csv", "pf_normal_log.csv", "pf_tangential_lin.csv",
                                                  "pf_tangential_log.csv"});
}

TEST_CASE("analysis study: a bad input anywhere stops the study with one error naming it", "[analysis][study]") {
  const auto dir = fixtures::temp_dir("study_bad");
  const std::string a = cubic_run(dir, "run1", 0.5), thin = cubic_run(dir, "thin", 0.5, 2);
  CHECK_THROWS_AS(run_study({a, (dir / "missing.h5").string()}, {}), adem::InputError);
  // The options are valid but the thin packing cannot give the bulk reading (2 layers: no plateau above the floor
  // zone) where the 6-layer one can: the error names the file.
  StudyOptions bulk;
  bulk.analysis.reading = Reading::bulk;
  CHECK(run_study({a}, bulk).packings.size() == 1);
  try {
    run_study({a, thin}, bulk);
    FAIL("the bulk reading of a 2-layer packing was accepted");
  } catch (const adem::InputError& e) {
    CHECK(e.key() == "phi_reading");
    CHECK(e.detail().find(thin) != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("analysis study: the option parsers", "[analysis][study][errors]") {
  CHECK(parse_range("slab", "0.3,0.8") == std::pair(0.3, 0.8));
  CHECK(std::isinf(parse_range("z_fit_range", "1,inf").second));
  for (const char* bad : {"0.3", "0.8,0.3", "a,b", "inf,1", "0.3,"})
    CHECK_THROWS_WITH(parse_range("slab", bad), Catch::Contains("slab"));

  ForceOptions f;
  parse_fit_range("fit_range", "small=0,0.5", f);
  REQUIRE(f.small.has_value());
  CHECK(f.small->hi == 0.5);
  CHECK_FALSE(f.large.has_value());
  parse_fit_range("fit_range", "large=2,inf", f);
  CHECK(std::isinf(f.large->hi));
  CHECK_THROWS_WITH(parse_fit_range("fit_range", "middle=0,1", f), Catch::Contains("small=LO,HI or large=LO,HI"));
  CHECK_THROWS_WITH(parse_fit_range("fit_range", "small=-1,1", f), Catch::Contains("LO must be >= 0"));

  CHECK_FALSE(parse_phi_rcp("phi_rcp", "free").has_value());
  CHECK(parse_phi_rcp("phi_rcp", "0.64") == 0.64);
  for (const char* bad : {"0", "1", "1.5", "x", "0.6x", ""}) CHECK_THROWS_AS(parse_phi_rcp("phi_rcp", bad), adem::InputError);
}
