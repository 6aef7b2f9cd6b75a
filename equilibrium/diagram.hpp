#pragma once
// The equilibrium diagram (paper Fig. mecheql; docs/equilibrium.md): for each particle radius, the largest contact angle
// θ_max(F) at which p1 holds, as a function of the vertical external force F, for
//   sliding   JKR sliding limit (the DEM's law)
//   rolling   JKR rolling limit of the DEM's law, k_r·ξ_crit
//   pressure  JKR rolling limit of the paper's front/rear-force view (rear force ≥ -F_C)
//   hertz     the Hertz line: front/rear view without tension (tanθ ≤ a_H/l), capped by Hertz sliding (tanθ ≤ μ)
// and the equilibrium region of the DEM laws, θ ≤ min(θ_sliding, θ_rolling). The force axis is F in N, F/F_C or
// F/(m·g) (each radius with its own F_C and weight). A table over θ adds the maximal loads F_max(θ): closed forms
// and the NLopt solver, and their largest relative disagreement.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "equilibrium/balance.hpp"

namespace adem::equilibrium {

enum class Axis { newton, fc, weight };
Axis parse_axis(const std::string& key, const std::string& name);
const char* to_string(Axis a);
const char* axis_label(Axis a);   // column name of the force axis: force_n, force_over_fc, force_over_weight

struct DiagramOptions {
  twobody::PairSetup setup;                      // material; spheres (radius overwritten per radius), plane
  std::vector<double> radii{1e-6, 10e-6, 50e-6};  // [m]
  double radius_2 = 0.0;                         // partner radius [m]; 0 = equal spheres
  Axis axis = Axis::fc;
  Lever lever = Lever::radius;
  double force_min = 0.0, force_max = 0.0;       // axis range in axis units; 0 = automatic
  int points = 361;                              // samples of the force axis
  int angles = 91;                               // samples of θ in [0°, 90°] for the F_max(θ) table
};

// Throws InputError naming the key.
void validate(const DiagramOptions& o);

struct RadiusLines {
  double radius = 0.0;    // r_p of p1 [m]
  double radius_2 = 0.0;  // partner [m] (+inf for the plane)
  double F_C = 0.0;       // [N]
  double weight = 0.0;    // m·g of p1 [N]
  double unit = 1.0;      // N per axis unit
  // On the force grid (degrees).
  std::vector<double> theta_sliding, theta_rolling, theta_pressure, theta_hertz, theta_region, theta_region_pressure;
  // On the angle grid (N; +inf where the limit never binds).
  std::vector<double> force_sliding, force_rolling, force_nlopt, force_pressure, force_hertz_min;
  double max_rel_disagreement = 0.0;  // |F_nlopt / min(F_sliding, F_rolling) - 1| over the finite angles
  int nlopt_fallbacks = 0;
};

struct Diagram {
  Axis axis = Axis::fc;
  Lever lever = Lever::radius;
  std::vector<double> force_axis;  // axis units
  std::vector<double> angles_deg;
  std::vector<RadiusLines> lines;
  double max_rel_disagreement = 0.0;
};

Diagram compute_diagram(const DiagramOptions& o);

// What the diagram's summary reports of one radius: the largest load each limit holds with the contact plane
// vertical (θ = 90°, the last angle of the table) in units of F_C (+inf where the limit never binds), and the
// steepest angle the Hertz (non-adhesive) line reaches on the force grid.
struct LineSummary {
  double sliding_at_90_over_fc = 0.0, rolling_at_90_over_fc = 0.0, pressure_at_90_over_fc = 0.0;
  double hertz_max_angle_deg = 0.0;
};
LineSummary summarize(const RadiusLines& rl);

// Files (atomic): lines on the force grid (wide CSV, one column per line and radius), the F_max(θ) table, and
// both in one HDF5 file with the parameters as attributes (`attributes`: extra string attributes on "/").
void write_lines_csv(const Diagram& d, const std::filesystem::path& path);
void write_forces_csv(const Diagram& d, const std::filesystem::path& path);
void write_h5(const Diagram& d, const DiagramOptions& o, const std::filesystem::path& path,
              const std::vector<std::pair<std::string, std::string>>& attributes = {});

// Short radius tag used in column names: 1e-6 → "1um", 2.5e-6 → "2.5um".
std::string radius_tag(double r);

}  // namespace adem::equilibrium
