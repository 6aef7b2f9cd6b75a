// Height profiles and the readings of the slab φ (docs/analysis.md, "Profiles and the readings of the slab")
// against packings with known answers: a simple cubic slab of n layers under a loose top layer (one sphere on
// every other column in x and y) has an exact φ(z) in every bin, a bulk plateau that ends exactly at the top of the
// lattice, and heights that follow from the sphere volumes.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "analysis/profile.hpp"
#include "analysis/report.hpp"
#include "dem/common/error.hpp"
#include "fixtures.hpp"

using namespace adem::analysis;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double r = 0.5e-6, d = 2.0 * r;
constexpr int columns = 4;                        // 4 × 4 columns: box 4 d × 4 d
constexpr double loose_occupancy = 0.25;          // one loose sphere per 2 × 2 columns
constexpr double sphere = 4.0 / 3.0 * pi * r * r * r;
constexpr double area = columns * columns * d * d;

// Volume of a sphere of radius r below the height t above its lowest point: the cap π t²(3r - t)/3, t in [0, 2r].
double cap(double t) {
  t = std::clamp(t, 0.0, 2.0 * r);
  return pi * t * t * (3.0 * r - t) / 3.0;
}

// Volume per column between heights a < b: the lattice (layer j has its lowest point at j d) and the loose layer
// (lowest point at n d) weighted by its occupancy.
double column_volume(double a, double b, int layers, bool loose) {
  double v = 0.0;
  for (int j = 0; j < layers; ++j) v += cap(b - j * d) - cap(a - j * d);
  if (loose) v += loose_occupancy * (cap(b - layers * d) - cap(a - layers * d));
  return v;
}

double column_phi(double a, double b, int layers, bool loose = true) {
  return column_volume(a, b, layers, loose) / (d * d * (b - a));
}

std::string error_key(const std::function<void()>& f) {
  try {
    f();
  } catch (const adem::InputError& e) {
    return e.key();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("analysis: profile of a simple cubic slab under a loose layer: exact phi per bin", "[analysis][profile]") {
  const int n = 6;
  const Packing p = fixtures::simple_cubic_under_loose_layer(columns, columns, n, r);
  validate(p);
  const Profile f = volume_fraction_profile(p, geometric_coordination_numbers(p), default_profile_bin_d);
  CHECK_THAT(f.height, WithinRel((n + 1) * d, 1e-14));
  CHECK_THAT(f.bin_width, WithinRel(d / 4.0, 1e-14));
  REQUIRE(f.phi.size() == 4u * (n + 1));  // d/4 bins up to h = 7 d
  CHECK(f.hi.back() == f.height);
  // Each layer period holds the caps of height d/4 = r/2 (π (r/2)²(3r - r/2)/3 = 5πr³/24, φ = 5π/48 in a bin
  // d² × d/4) and the half spheres minus them (11πr³/24, φ = 11π/48), bottom to top 5, 11, 11, 5; the loose layer
  // the same times its occupancy 1/4.
  const double pattern[4] = {5.0, 11.0, 11.0, 5.0};
  for (std::size_t k = 0; k < f.phi.size(); ++k) {
    const double expected = pattern[k % 4] * pi / 48.0 * (k < 4u * n ? 1.0 : loose_occupancy);
    INFO("bin " << k << " [" << f.lo[k] / d << ", " << f.hi[k] / d << "] d");
    CHECK_THAT(f.phi[k], WithinAbs(expected, 1e-12));
    CHECK_THAT(f.phi[k], WithinAbs(column_phi(f.lo[k], f.hi[k], n), 1e-12));
  }
  // Averaged over a period: π/6.
  CHECK_THAT((f.phi[8] + f.phi[9] + f.phi[10] + f.phi[11]) / 4.0, WithinAbs(pi / 6.0, 1e-12));
}

TEST_CASE("analysis: profile bins that do not divide h: the last bin ends at h, the volume is conserved",
          "[analysis][profile]") {
  const int n = 6;
  const Packing p = fixtures::simple_cubic_under_loose_layer(columns, columns, n, r);
  const Profile f = volume_fraction_profile(p, geometric_coordination_numbers(p), 0.3);
  REQUIRE(f.phi.size() == 24u);  // ceil(7 / 0.3)
  CHECK_THAT(f.lo.back(), WithinRel(6.9 * d, 1e-12));
  CHECK(f.hi.back() == f.height);
  CHECK_THAT(f.phi.back(), WithinAbs(column_phi(6.9 * d, 7.0 * d, n), 1e-12));
  double volume = 0.0;
  std::size_t centres = 0;
  for (std::size_t k = 0; k < f.phi.size(); ++k) {
    volume += f.phi[k] * area * (f.hi[k] - f.lo[k]);
    centres += f.particles[k];
  }
  CHECK_THAT(volume, WithinRel(static_cast<double>(p.size()) * sphere, 1e-12));  // all above the floor
  CHECK(centres == p.size());
}

TEST_CASE("analysis: Z(z) of a simple cubic lattice: 5 on the floor layer, 6 inside, 5 on top", "[analysis][profile]") {
  const int n = 6;
  // Bins of d/5: the layer centres (j + 1/2) d lie in the middle of bin 5j + 2, not on an edge.
  for (const bool loose : {false, true}) {
    const Packing p = loose ? fixtures::simple_cubic_under_loose_layer(columns, columns, n, r)
                            : fixtures::simple_cubic(columns, columns, n, r);
    const Profile f = volume_fraction_profile(p, geometric_coordination_numbers(p), 0.2);
    const int layers = loose ? n + 1 : n;
    REQUIRE(f.phi.size() == 5u * static_cast<std::size_t>(layers));
    for (std::size_t k = 0; k < f.phi.size(); ++k) {
      INFO((loose ? "with" : "without") << " the loose layer, bin " << k);
      if (k % 5 != 2) {
        CHECK(f.particles[k] == 0u);
        CHECK(f.coordination[k] == 0.0);
        continue;
      }
      const std::size_t j = k / 5;
      double z = 6.0;                                 // 4 in the layer, 1 above, 1 below
      if (j == 0) z = 5.0;                            // the floor is not a particle
      if (j == static_cast<std::size_t>(n - 1)) z = loose ? 5.0 + loose_occupancy : 5.0;  // a quarter have one above
      if (j == static_cast<std::size_t>(n)) z = 1.0;  // loose spheres: only the one below
      CHECK(f.particles[k] == (j == static_cast<std::size_t>(n) ? 4u : 16u));
      CHECK_THAT(f.coordination[k], WithinAbs(z, 1e-12));
    }
  }
}

TEST_CASE("analysis: bulk plateau and the four readings of a simple cubic slab under a loose layer",
          "[analysis][profile]") {
  const int n = 6;
  const Packing p = fixtures::simple_cubic_under_loose_layer(columns, columns, n, r);
  const ProfileAnalysis a = analyse_profile(p);
  const Plateau& pl = a.plateau;
  // The plateau runs from the floor zone z_a = 3 d to the top of the lattice, 6 d: whole periods, φ = π/6, and its
  // three 1-d blocks are identical (standard error 0).
  REQUIRE(pl.found);
  CHECK_THAT(pl.extent.lo, WithinRel(3.0 * d, 1e-14));
  CHECK_THAT(pl.extent.hi, WithinRel(n * d, 1e-14));
  CHECK_THAT(pl.phi, WithinAbs(pi / 6.0, 1e-12));
  CHECK(pl.blocks == 3u);  // 1-d blocks only: 2-d blocks would be fewer than 8
  CHECK(pl.phi_error < 1e-12);
  CHECK_THAT(a.top_zone, WithinRel(d, 1e-12));

  // top: h = (n + 1) d, slab [2.1 d, 5.6 d] in the lattice; centres of layers 2..5 (Z 6, 6, 6 and 5.25).
  const SlabReading& top = a.reading(Reading::top);
  REQUIRE(top.available);
  CHECK_THAT(top.height, WithinRel((n + 1) * d, 1e-14));
  CHECK_THAT(top.slab.lo, WithinRel(2.1 * d, 1e-12));
  CHECK_THAT(top.slab.hi, WithinRel(5.6 * d, 1e-12));
  CHECK_THAT(top.phi, WithinAbs(column_phi(2.1 * d, 5.6 * d, n), 1e-12));
  CHECK(top.particles == 64u);
  CHECK_THAT(top.coordination, WithinAbs((3.0 * 6.0 + 5.0 + loose_occupancy) / 4.0, 1e-12));

  // equivalent: V/(Lx Ly φ_bulk) with V = (16 n + 4) spheres and φ_bulk = π/6 over 16 columns: (n + 1/4) d.
  const SlabReading& eq = a.reading(Reading::equivalent);
  REQUIRE(eq.available);
  CHECK_THAT(a.particle_volume, WithinRel((columns * columns * n + 4) * sphere, 1e-12));
  CHECK_THAT(eq.height, WithinRel((n + loose_occupancy) * d, 1e-12));
  CHECK_THAT(eq.phi, WithinAbs(column_phi(0.3 * eq.height, 0.8 * eq.height, n), 1e-12));
  CHECK(eq.particles == 48u);  // layers 2, 3, 4: [1.875 d, 5 d]
  CHECK_THAT(eq.coordination, WithinAbs(6.0, 1e-12));

  // bulk: the plateau itself; centres of layers 3, 4, 5.
  const SlabReading& bulk = a.reading(Reading::bulk);
  REQUIRE(bulk.available);
  CHECK(bulk.phi == pl.phi);
  CHECK(bulk.phi_error == pl.phi_error);
  CHECK(bulk.particles == 48u);
  CHECK_THAT(bulk.coordination, WithinAbs((2.0 * 6.0 + 5.0 + loose_occupancy) / 3.0, 1e-12));

  // surface: the slab [0.3, 0.8] of the mean height map. The columns' tops are z_t = (n - 1/2) d, or (n + 1/2) d
  // under a loose sphere; over a column's cell d² the map is z_t + sqrt(r² - ρ²) on the disk (area π r²,
  // ∫ sqrt(r² - ρ²) dA = 2π r³/3) and the floor 0 in the corners (a simple cubic lattice has straight holes down
  // to it), so its mean is (π/4) z̄_t + (π/12) d with z̄_t = (n - 1/2 + 1/4) d. The grid samples the disks' area,
  // so its error is that of the covered fraction (π/4 exactly) times the highest point of the map.
  const SlabReading& surf = a.reading(Reading::surface);
  REQUIRE(surf.available);
  const double continuous = pi / 4.0 * (n - 0.5 + loose_occupancy) * d + pi / 12.0 * d;
  CHECK(std::abs(a.surface.mean - continuous) <= std::abs(a.surface.covered - pi / 4.0) * (n + 1) * d);
  CHECK(std::abs(a.surface.covered - pi / 4.0) < 0.01);
  CHECK(surf.height == a.surface.mean);
  CHECK_THAT(surf.phi, WithinAbs(column_phi(0.3 * surf.height, 0.8 * surf.height, n), 1e-12));
  CHECK_THAT(a.top_zone_below_surface, WithinRel(a.surface.mean - n * d, 1e-12));

  // Half-density height: the 1-d windows centred at 6 d and 6.25 d straddle φ_bulk/2; linear interpolation.
  const double w6 = column_phi(5.5 * d, 6.5 * d, n), w625 = column_phi(5.75 * d, 6.75 * d, n), half = pi / 12.0;
  REQUIRE(w6 > half);
  REQUIRE(w625 < half);
  CHECK_THAT(a.half_density_height, WithinRel(6.0 * d + (w6 - half) / (w6 - w625) * 0.25 * d, 1e-12));
}

TEST_CASE("analysis: the plateau ends at the step for a tolerance below the step's drop, one step above it beyond",
          "[analysis][profile]") {
  const int n = 6;
  const Packing p = fixtures::simple_cubic_under_loose_layer(columns, columns, n, r);
  // The window [5.25 d, 6.25 d] reaching d/4 above the lattice holds (1 - tol*) of the windows below it, which all
  // hold π/6: it lost the caps of height d/4 of three quarters of the top layer's spheres.
  const double window = column_phi(5.25 * d, 6.25 * d, n);
  CHECK_THAT(window, WithinAbs(pi / 6.0 - (1.0 - loose_occupancy) * cap(d / 4.0) / (d * d * d), 1e-12));
  const double tol_star = 1.0 - window / (pi / 6.0);
  REQUIRE(tol_star > default_plateau_tolerance);  // the default resolves this step
  for (const double f : {1.0 - 1e-3, 1.0 + 1e-3}) {
    ProfileOptions o;
    o.plateau_tolerance = tol_star * f;
    const Plateau pl = bulk_plateau(p, o);
    INFO("tolerance " << o.plateau_tolerance << " (tol* = " << tol_star << ")");
    REQUIRE(pl.found);
    CHECK_THAT(pl.extent.hi, WithinRel((f < 1.0 ? 6.0 : 6.25) * d, 1e-14));
  }
}

TEST_CASE("analysis: standard error of phi_bulk: the largest over block widths 1, 2, 4 d ... with at least 8 blocks",
          "[analysis][profile]") {
  // 19 simple cubic layers; above the floor zone (layer 3 on) groups of 4 layers alternate between full and one
  // sphere missing (15/16 of π/6). The plateau is [3 d, 19 d]: 16 blocks of 1 d, 8 of 2 d (4 of 4 d are too few),
  // each set half of each value, so the sample variance is (n/(n-1))·(π/6/32)² and SE_b = (π/6/32)/√(n-1):
  // the 2-d blocks, correlated over 4 d like a loose packing, give the larger error.
  const int n = 19;
  Packing p = fixtures::simple_cubic(columns, columns, n, r);
  for (int k = n - 1; k >= 3; --k)
    if (((k - 3) / 4) % 2 == 1) {
      const auto at = static_cast<std::ptrdiff_t>(k * columns * columns);  // the sphere of column (0, 0)
      p.position.erase(p.position.begin() + at);
      p.radius.erase(p.radius.begin() + at);
    }
  const Plateau pl = bulk_plateau(p);
  REQUIRE(pl.found);
  CHECK_THAT(pl.extent.hi, WithinRel(n * d, 1e-14));
  CHECK_THAT(pl.phi, WithinAbs(pi / 6.0 * 31.0 / 32.0, 1e-12));
  CHECK(pl.blocks == 8u);
  CHECK_THAT(pl.block_width, WithinRel(2.0 * d, 1e-12));
  CHECK_THAT(pl.phi_error, WithinRel(pi / 6.0 / 32.0 / std::sqrt(7.0), 1e-9));
  CHECK(pl.phi_error > pi / 6.0 / 32.0 / std::sqrt(15.0));  // what 1-d blocks alone would say
}

TEST_CASE("analysis: too thin for a bulk: one layer thinner than a 2 d plateau above the floor zone",
          "[analysis][profile]") {
  // n layers: the plateau is [3 d, n d]; n = 5 gives exactly the minimum 2 d, n = 4 only 1 d.
  for (const int n : {5, 4}) {
    const Packing p = fixtures::simple_cubic_under_loose_layer(columns, columns, n, r);
    const ProfileAnalysis a = analyse_profile(p);
    INFO(n << " layers: " << a.plateau.note);
    CHECK_THAT(a.plateau.extent.hi, WithinRel(n * d, 1e-14));
    CHECK(a.plateau.found == (n == 5));
    CHECK(a.reading(Reading::top).available);
    CHECK(a.reading(Reading::surface).available);
    CHECK(a.reading(Reading::bulk).available == (n == 5));
    CHECK(a.reading(Reading::equivalent).available == (n == 5));
    AnalysisOptions o;
    o.reading = Reading::bulk;
    if (n == 5) {
      const PackingAnalysis pa = analyze(p, o);
      CHECK_THAT(pa.volume_fraction, WithinAbs(pi / 6.0, 1e-12));
    } else {
      CHECK(a.reading(Reading::bulk).note.find("no bulk plateau") == 0);
      CHECK(error_key([&] { analyze(p, o); }) == "phi_reading");
      o.reading = Reading::equivalent;
      CHECK(error_key([&] { analyze(p, o); }) == "phi_reading");
      CHECK_NOTHROW(analyze(p));  // the default reading does not need a bulk
    }
  }
  // Thinner than the floor zone plus one window: still an answer, no bulk.
  const ProfileAnalysis a = analyse_profile(fixtures::simple_cubic(columns, columns, 2, r));
  CHECK_FALSE(a.plateau.found);
  CHECK(a.plateau.note.find("thinner than the floor zone") != std::string::npos);
}

TEST_CASE("analysis: the chosen reading is the packing's phi and Z, top is the default and unchanged",
          "[analysis][profile]") {
  const Packing p = fixtures::simple_cubic_under_loose_layer(columns, columns, 8, r);
  const PackingAnalysis top = analyze(p);
  CHECK(top.reading == Reading::top);
  CHECK(top.volume_fraction == slab_volume_fraction(p));
  CHECK(top.coordination_number == top.coordination.mean);
  for (const Reading reading : all_readings) {
    AnalysisOptions o;
    o.reading = reading;
    const PackingAnalysis a = analyze(p, o);
    const nlohmann::json j = to_json(a);
    INFO(to_string(reading));
    CHECK(a.volume_fraction == a.profile.reading(reading).phi);
    CHECK(a.coordination_number == a.profile.reading(reading).coordination);
    CHECK(j["phi_reading"] == to_string(reading));
    CHECK(j["volume_fraction"] == a.volume_fraction);
    CHECK(j["coordination_number"] == a.coordination_number);
    CHECK(j["readings"][to_string(reading)]["volume_fraction"] == a.volume_fraction);
    CHECK(j["profile"]["plateau"]["found"] == true);
    CHECK(a.slab.lo == top.slab.lo);  // P(Z), the network and g(r) stay on the top slab
  }
}

TEST_CASE("analysis: surface height map: exact samples, periodic wrap, walls, the highest top wins",
          "[analysis][profile]") {
  // One sphere centred on the corner of a 4 d × 4 d box, grid d/4 (16 × 16 points at (i + 1/2) d/4). Within r =
  // d/2 of the corner lie, per quadrant, the point (1/8, 1/8) d (ρ² = d²/32) and (1/8, 3/8), (3/8, 1/8) d
  // (ρ² = 5d²/32): 12 points through the periodic images, 3 without them.
  Packing p;
  p.box_x = p.box_y = 4.0 * d;
  p.position = {adem::Vec3(0.0, 0.0, r)};
  p.radius = {r};
  const double h1 = r + std::sqrt(r * r - d * d / 32.0), h5 = r + std::sqrt(r * r - 5.0 * d * d / 32.0);
  for (const bool periodic : {true, false}) {
    p.periodic_x = p.periodic_y = periodic;
    const SurfaceMap m = surface_height(p, 0.25);
    const double quadrants = periodic ? 4.0 : 1.0, points = 256.0;
    const double mean = quadrants * (h1 + 2.0 * h5) / points;
    const double mean2 = quadrants * (h1 * h1 + 2.0 * h5 * h5) / points;
    INFO((periodic ? "periodic" : "walls"));
    CHECK(m.nx == 16u);
    CHECK(m.ny == 16u);
    CHECK_THAT(m.covered, WithinAbs(3.0 * quadrants / points, 1e-15));
    CHECK_THAT(m.mean, WithinRel(mean, 1e-12));
    CHECK_THAT(m.roughness, WithinRel(std::sqrt(mean2 - mean * mean), 1e-9));
  }
  // A second sphere right above the first: its tops replace the first one's, nothing else changes.
  p.periodic_x = p.periodic_y = true;
  p.position.emplace_back(0.0, 0.0, 3.0 * r);
  p.radius.push_back(r);
  const SurfaceMap m = surface_height(p, 0.25);
  CHECK_THAT(m.mean, WithinRel(4.0 * (h1 + 2.0 * h5 + 3.0 * 2.0 * r) / 256.0, 1e-12));
}

TEST_CASE("analysis: profile options and reading names: bad values are InputErrors naming the option",
          "[analysis][profile]") {
  for (const double bad : {0.0, -0.25, 1.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    ProfileOptions o;
    o.bin_width_d = bad;
    INFO("bin width " << bad);
    CHECK(error_key([&] { validate(o); }) == "profile_bin");
  }
  ProfileOptions o;
  o.bin_width_d = 1.0;
  CHECK_NOTHROW(validate(o));
  o.plateau_tolerance = 1.0;
  CHECK(error_key([&] { validate(o); }) == "plateau_tolerance");
  o = {};
  o.surface_grid_d = 0.0;
  CHECK(error_key([&] { validate(o); }) == "surface_grid");
  o = {};
  o.plateau_start_d = -1.0;
  CHECK(error_key([&] { validate(o); }) == "plateau_start");
  o = {};
  o.plateau_min_extent_d = 0.5;  // below the 1-d window
  CHECK(error_key([&] { validate(o); }) == "plateau_min_extent");

  for (const Reading reading : all_readings) CHECK(parse_reading("phi_reading", to_string(reading)) == reading);
  try {
    parse_reading("phi_reading", "nope");
    FAIL("no error");
  } catch (const adem::InputError& e) {
    CHECK(e.key() == "phi_reading");
    CHECK(std::string(e.detail()).find("top, surface, equivalent, bulk") != std::string::npos);
  }
}
