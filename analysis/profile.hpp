#pragma once
// Height profiles of a packing and the readings of its volume fraction (docs/analysis.md, "Profiles and the
// readings of the slab"). The paper measures φ in 0.3h ≤ z ≤ 0.8h without saying how h is read; in thin dense
// packings that slab reaches into the unconsolidated top zone, so every reasonable reading is computed side by
// side.
//
// Profiles (bins [z_k, z_k+1) of width Δz from z = 0 up to h_top; the last bin ends at h_top and may be thinner):
// - φ(z_k) = Σ_i V_i(bin) / (Lx·Ly·(z_k+1 - z_k)), V_i the exact sphere–bin intersection (sphere_slab_volume);
//   periodic x, y give every sphere its full cross-section in the cell.
// - Z(z_k): mean geometric coordination number (floor contacts not counted) of the particles whose centres lie
//   in the bin, with their number.
//
// Readings of the slab φ (each also gives the slab-averaged geometric Z, centres in the slab):
// - top:        h = max_i (z_i + r_i), slab [lo·h, hi·h] (lo, hi = 0.3, 0.8): the definition used so far.
// - surface:    h = mean of the height map H(x, y) = max(0, max_i z_i + sqrt(r_i² - ρ_i²)) (ρ_i the horizontal
//               distance to centre i; 0 where no sphere is above: the floor), sampled at the centres of a grid of
//               spacing ≈ surface_grid_d·d (periodic wrap); slab [lo·h, hi·h]. The roughness is the standard
//               deviation of H over the grid.
// - equivalent: h_eq = (V / (Lx·Ly)) / φ_bulk, V = Σ_i V_i(z ≥ 0) the particle volume above the floor: the height
//               of a block of uniform bulk density holding the same volume (the Gibbs dividing surface); slab
//               [lo·h_eq, hi·h_eq]. Needs the bulk plateau.
// - bulk:       φ over the bulk plateau [z_a, z_b] itself (below).
//
// Bulk plateau [z_a, z_b]: the floor zone z < z_a = plateau_start_d·d (default 3 d) is excluded (layering against
// the flat floor). Candidate tops t_k = z_a + w + k·Δz ≤ h_top (w = plateau_window_d·d = 1 d, Δz the bin width);
// z_b is the HIGHEST t_k whose top window [t_k - w, t_k] still holds at least (1 - tol) times the mean φ of the
// windows below it (tol = plateau_tolerance = 5 %), found by scanning down from h_top through the unconsolidated
// top zone, where the windows are looser than the bulk. φ_bulk = φ over [z_a, z_b] (exact). Scanning from the
// top, a loose window inside the bulk (noise) cannot cut the plateau short; the reference is the windows' mean,
// not φ over [z_a, t_k], because in a layered crystal every 1-d window holds the bulk φ and an interval of a
// fractional number of periods does not. A sharp step down in φ ends the plateau exactly at the step; a linear
// decline ends it half a window above the height where the local φ has fallen by tol. The plateau must be at
// least plateau_min_extent_d·d thick (default 2 d), else the packing has no bulk: the bulk and equivalent
// readings are then unavailable, with the reason.
// Standard error of φ_bulk (blocking): [z_a, z_b] split into n = floor((z_b - z_a)/b) equal blocks, SE_b =
// sd(φ_block)/√n, for b = 1 d, 2 d, 4 d, … while n ≥ 8 (b = 1 d always); the largest SE_b is reported (loose
// packings correlate over several d, so 1-d blocks alone underestimate it).
// Top zone: the unconsolidated layer above the plateau, h_top - z_b (and h_surface - z_b below the mean surface).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/packing.hpp"
#include "analysis/structure.hpp"

namespace adem::analysis {

inline constexpr double default_profile_bin_d = 0.25;       // Δz/d: four bins per diameter resolve the layering
inline constexpr double default_surface_grid_d = 0.05;      // height-map spacing / d: 20 samples per diameter
inline constexpr double default_plateau_start_d = 3.0;      // z_a/d: the floor's layering zone
inline constexpr double default_plateau_window_d = 1.0;     // w/d: smoothing window of the plateau test
inline constexpr double default_plateau_tolerance = 0.05;   // relative: the top window holds ≥ (1 - tol) of the rest
inline constexpr double default_plateau_min_extent_d = 2.0; // (z_b - z_a)/d below which there is no bulk

struct ProfileOptions {
  double bin_width_d = default_profile_bin_d;          // in (0, 1]; also the plateau's step
  double surface_grid_d = default_surface_grid_d;      // in (0, 1]
  double plateau_start_d = default_plateau_start_d;    // in [0, 1000]
  double plateau_window_d = default_plateau_window_d;  // in (0, 10]
  double plateau_tolerance = default_plateau_tolerance;  // in (0, 1)
  double plateau_min_extent_d = default_plateau_min_extent_d;  // >= plateau_window_d
};
// InputError naming the option (profile_bin, surface_grid, plateau_start, plateau_window, plateau_tolerance,
// plateau_min_extent) and its allowed range.
void validate(const ProfileOptions& o);

enum class Reading { top, surface, equivalent, bulk };
// The reading the figures and the paper-comparison cases use (docs/reproduction.md, "Which reading of the slab"):
// the paper's slab 0.3h-0.8h with h the mean height of the packing's surface. In the thin dense packings of the
// RCP corner the highest sphere's top sits in an unconsolidated top zone ~4-6 d thick, and the slab below it
// (`top`) reads 0.03-0.06 below the bulk plateau; the surface reading agrees with the plateau there and with
// `top` in loose packings.
inline constexpr Reading figure_reading = Reading::surface;
inline constexpr std::array<Reading, 4> all_readings{Reading::top, Reading::surface, Reading::equivalent,
                                                     Reading::bulk};
const char* to_string(Reading r);
// The names of φ and Z by a reading in a run's summary.json and a sweep's table: "volume_fraction_surface",
// "coordination_number_surface", ...
inline std::string volume_fraction_key(Reading r) { return std::string("volume_fraction_") + to_string(r); }
inline std::string coordination_key(Reading r) { return std::string("coordination_number_") + to_string(r); }
// "top", "surface", "equivalent" or "bulk"; anything else → InputError(key, "... must be one of ...").
Reading parse_reading(const std::string& key, const std::string& text);

struct Profile {
  double diameter = 0.0;   // d [m]
  double height = 0.0;     // h_top [m]: the profile spans [0, h_top]
  double bin_width = 0.0;  // Δz [m]
  std::vector<double> lo, hi;             // bin edges [m]
  std::vector<double> phi;                // exact φ of the bin
  std::vector<double> coordination;       // mean geometric Z of the centres in the bin (0 if none)
  std::vector<std::size_t> particles;     // centres in the bin
};

// Profiles with a per-particle geometric Z already known (coordination().per_particle).
Profile volume_fraction_profile(const Packing& p, const std::vector<int>& per_particle_z, double bin_width_d);

struct SurfaceMap {
  double mean = 0.0;         // mean surface height [m]
  double roughness = 0.0;    // standard deviation of H over the grid [m]
  double covered = 0.0;      // fraction of grid points with a sphere above them (the rest see the floor)
  std::size_t nx = 0, ny = 0;  // grid points
};
SurfaceMap surface_height(const Packing& p, double grid_d = default_surface_grid_d);

struct Plateau {
  bool found = false;
  std::string note;          // why there is no bulk, if !found ("above 4.5 d phi falls ...")
  Slab extent;               // [z_a, z_b]: the accepted windows (also when too thin, for the report)
  double phi = 0.0;          // φ_bulk = φ over [z_a, z_b]
  double phi_error = 0.0;    // standard error from the blocks
  std::size_t blocks = 0;    // n of the block width that gave it
  double block_width = 0.0;  // [m]
};
Plateau bulk_plateau(const Packing& p, const ProfileOptions& o = {});

struct SlabReading {
  Reading reading = Reading::top;
  bool available = false;
  std::string note;          // why not, if !available
  double height = 0.0;       // the h of the reading [m] (bulk: z_b)
  Slab slab;                 // [m]
  double phi = 0.0;
  double phi_error = 0.0;    // bulk only (the block standard error); 0 otherwise
  double coordination = 0.0; // mean geometric Z of the centres in the slab
  std::size_t particles = 0; // centres in the slab
};

struct ProfileAnalysis {
  ProfileOptions options;                // as used
  double slab_lo = default_slab_lo, slab_hi = default_slab_hi;  // the h readings' slab fractions
  Profile profile;
  SurfaceMap surface;
  Plateau plateau;
  double particle_volume = 0.0;      // V above the floor [m³]
  double equivalent_height = 0.0;    // h_eq [m] (0 without a plateau)
  double half_density_height = 0.0;  // lowest window centre above z_b where the 1-d window φ < φ_bulk/2, linearly
                                     // interpolated [m]; for comparison with h_eq (0 without a plateau)
  double top_zone = 0.0;             // h_top - z_b [m] (0 without a plateau)
  double top_zone_below_surface = 0.0;  // h_surface - z_b [m]
  std::array<SlabReading, 4> readings;  // in the order of all_readings
  const SlabReading& reading(Reading r) const { return readings[static_cast<std::size_t>(r)]; }
};

// Everything above. slab.lo_frac/hi_frac are the slab fractions of the h readings, slab.tolerance the contact ε.
// Validates the options (InputError); the packing is assumed validated.
ProfileAnalysis analyse_profile(const Packing& p, const CoordinationOptions& slab = {}, const ProfileOptions& o = {});
// The same with the per-particle geometric Z already known (saves the contact search; analyze() uses it).
ProfileAnalysis analyse_profile(const Packing& p, const std::vector<int>& per_particle_z, double slab_lo,
                                double slab_hi, const ProfileOptions& o = {});

}  // namespace adem::analysis
