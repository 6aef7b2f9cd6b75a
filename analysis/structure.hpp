#pragma once
// Structure of a packing (paper §3.1–3.3, docs/analysis.md): height, volume fraction in the middle slab, coordination
// numbers and their distribution, contact-network statistics, radial distribution function.
//
// Definitions (docs/analysis.md has the reasoning):
// - Packing height h = max_i (z_i + r_i): the top of the highest sphere (not its centre), so that a crystal of
//   n layers of spacing c on the floor has h = (n - 1)c + 2r.
// - Slab: lo_frac·h ≤ z ≤ hi_frac·h (paper: 0.3h–0.8h), away from the floor and the rough top.
// - φ in the slab: Σ_i V_i / (Lx·Ly·(z_hi - z_lo)) with V_i the EXACT volume of sphere i between the two planes
//   (a sphere minus its spherical caps); periodic x, y make each sphere's full cross-section lie in the cell.
// - Geometric coordination number (the paper's definition): i and j touch when |x_i - x_j| < (r_i + r_j)(1 + ε),
//   minimum image; ε (default 1e-9) only lets exactly touching spheres (lattices, hard-sphere packings) count —
//   ε = 0 is the strict definition. The floor is not a particle: floor contacts are reported separately and
//   not counted in Z. Z is averaged over the particles whose CENTRES lie in the slab (their neighbours may be
//   outside it); Z over all particles is reported too.
// - Force-bearing coordination: the contact list of the file (every contact the DEM keeps, JKR necks with
//   δ < 0 included), over the same slab particles, particle–particle only.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "analysis/packing.hpp"

namespace adem::analysis {

struct Slab {
  double lo = 0.0;  // [m]
  double hi = 0.0;  // [m]
  double thickness() const { return hi - lo; }
  bool contains(double z) const { return z >= lo && z <= hi; }
};

inline constexpr double default_slab_lo = 0.3;
inline constexpr double default_slab_hi = 0.8;
inline constexpr double default_contact_tolerance = 1e-9;

// h = max(z_i + r_i) [m].
double packing_height(const Packing& p);

// [lo_frac·h, hi_frac·h]; requires 0 <= lo_frac < hi_frac <= 1 (InputError "slab" otherwise).
Slab slab_bounds(const Packing& p, double lo_frac = default_slab_lo, double hi_frac = default_slab_hi);

// Exact volume of the sphere (centre height z, radius r) between the planes lo < hi [m³]:
// V = ∫ π (r² - (t - z)²) dt over [max(lo, z - r), min(hi, z + r)] = π [r²u - u³/3] between u1 and u2,
// u = t - z clamped to [-r, r].
double sphere_slab_volume(double z, double r, double lo, double hi);

// φ in the slab [lo_frac·h, hi_frac·h].
double slab_volume_fraction(const Packing& p, double lo_frac = default_slab_lo, double hi_frac = default_slab_hi);

// φ between two explicit planes s.lo < s.hi [m]: Σ_i V_i / (Lx·Ly·(s.hi - s.lo)), V_i exact (sphere_slab_volume).
double volume_fraction(const Packing& p, const Slab& s);

// Particle–particle pairs (i < j) with |x_i - x_j| < (r_i + r_j)(1 + tolerance), minimum image; O(N).
std::vector<std::pair<std::size_t, std::size_t>> geometric_contacts(const Packing& p,
                                                                    double tolerance = default_contact_tolerance);

// Geometric Z of every particle: its number of geometric contacts (floor not counted).
std::vector<int> geometric_coordination_numbers(const Packing& p, double tolerance = default_contact_tolerance);

// Mean of per_particle over the particles whose centres lie in s (Slab::contains), and their number;
// mean = 0 when there are none.
struct SlabMean {
  double mean = 0.0;
  std::size_t particles = 0;
};
SlabMean slab_mean(const Packing& p, const std::vector<int>& per_particle, const Slab& s);

// Least-squares fit of a normal density to the histogram P(Z = k) (k = 0 .. max Z + 1):
//   P(k) ≈ A·exp(-(k - μ)²/(2σ²)) / (σ√(2π)),
// unweighted, parameters A, μ, σ, errors scaled by the residual variance. This is the curve fit through the
// plotted points that Table 3 of the paper reports ("Fit of Z", "Variance" = σ²); it is NOT the sample mean and
// variance (reported separately), which a maximum-likelihood normal fit would return. Note that a normal density
// binned into unit bins has variance σ² + 1/12 (Sheppard); the density-at-the-integers model used here is the
// paper's reading.
struct NormalFit {
  bool ok = false;          // false: fewer than 3 distinct Z values (nothing to fit) or no convergence
  double mean = 0.0, mean_error = 0.0;
  double variance = 0.0, variance_error = 0.0;
  double amplitude = 0.0, amplitude_error = 0.0;  // A ≈ 1 for a good fit
  std::size_t points = 0;   // histogram points fitted
  std::string note;         // why the fit was not done, if !ok
};
NormalFit fit_normal_to_histogram(const std::vector<double>& probability);

// Contact network of the geometric contacts (particles are nodes, contacts edges; floor contacts excluded).
struct NetworkStats {
  double fraction_z0 = 0.0, fraction_z1 = 0.0, fraction_z2 = 0.0, fraction_z3_plus = 0.0;  // slab particles
  std::size_t edges = 0;              // M
  std::size_t components = 0;         // C, connected clusters including isolated particles
  std::size_t largest_component = 0;  // particles in the largest cluster
  std::size_t independent_loops = 0;  // cycle rank M - N + C (loops through the periodic images included)
  double floor_connected_fraction = 0.0;  // particles connected to the floor through geometric contacts
};

struct CoordinationOptions {
  double lo_frac = default_slab_lo;
  double hi_frac = default_slab_hi;
  double tolerance = default_contact_tolerance;  // ε in (r_i + r_j)(1 + ε); must be in [0, 0.5]
};

struct ForceBearing {
  double mean = 0.0;        // mean number of listed particle–particle contacts per slab particle
  double mean_all = 0.0;    // over all particles
  std::size_t contacts = 0;        // particle–particle contacts in the list
  std::size_t necks = 0;           // of which overlap < 0 (JKR necks)
  std::size_t floor_contacts = 0;  // particle–floor contacts in the list
  std::vector<std::size_t> distribution;  // histogram over slab particles, index = number of contacts
};

struct CoordinationResult {
  double mean = 0.0;         // mean geometric Z over the slab particles (the paper's Z)
  double variance = 0.0;     // sample variance of Z over the slab particles
  double mean_all = 0.0;     // mean geometric Z over all particles
  std::size_t slab_particles = 0;
  std::size_t contacts = 0;        // geometric particle–particle contacts in the whole packing
  std::size_t floor_contacts = 0;  // particles touching the floor (z_i < r_i(1 + ε)); not counted in Z
  Slab slab;
  std::vector<int> per_particle;          // geometric Z of every particle
  std::vector<std::size_t> distribution;  // histogram over the slab particles, index = Z
  NormalFit normal_fit;                   // of distribution / slab_particles
  NetworkStats network;
  bool has_force_contacts = false;        // the packing has a contact list
  ForceBearing force_bearing;
};

CoordinationResult coordination(const Packing& p, const CoordinationOptions& o = {});

// Radial distribution function in the slab (paper §3.3), reference and partner particles both with centres in
// the slab, periodic x, y. Edge correction in z (exact): the shell [r1, r2) around a reference particle at height
// z is cut by the slab planes; the volume of the shell inside the slab follows from Archimedes' hat-box theorem
// (the area of a sphere of radius r between two planes is 2πr × their distance):
//   V_in = ∫_{r1}^{r2} 2πr·[min(r, z - z_lo) + min(r, z_hi - z)] dr,
// and g(r) = (pairs counted in the bin) / (ρ' Σ_refs V_in), ρ' = (N_slab - 1)/(Lx Ly (z_hi - z_lo)) the density
// of the partners a reference particle can see. In a non-periodic
// x or y direction only particles at least r_max from the side walls are references ("minus sampling").
// Bin width dr = 0.05 d if φ < 0.4, else 0.02 d (paper), d the mean diameter; r_max = min(5 d, L/2).
struct RdfOptions {
  double lo_frac = default_slab_lo;
  double hi_frac = default_slab_hi;
  double bin_width_d = 0.0;  // dr/d; 0 = the paper's choice from φ
  double r_max_d = 0.0;      // r_max/d; 0 = min(5, L/(2d)); capped at L/(2d) in periodic directions
};

struct Rdf {
  double diameter = 0.0;    // d [m]
  double bin_width = 0.0;   // dr [m]
  double density = 0.0;     // ρ [1/m³] in the slab
  std::size_t reference_particles = 0;
  std::vector<double> r;               // bin centres [m]
  std::vector<double> g;
  std::vector<double> error;           // ≈ sqrt(2·max(n,1))/E: Poisson error of the unordered pair count
  std::vector<double> pairs;           // ordered pairs counted (each unordered pair twice)
  std::vector<double> expected_pairs;  // E = ρ' Σ_refs V_in: the ideal-gas expectation
};

Rdf radial_distribution(const Packing& p, const RdfOptions& o = {});

}  // namespace adem::analysis
