#pragma once
// A packing as the analysis sees it: spheres (centre, radius) in a box Lx × Ly, optionally periodic in x and y,
// resting on the floor z = 0, plus an optional list of contacts with their forces (our packing.h5 has one; CSV,
// XYZ and LAMMPS dumps do not). SI units throughout (m, N).
//
// Conventions (docs/formats.md, docs/analysis.md):
// - x, y of a periodic direction are wrapped into [0, L) by the readers; the analysis uses the minimum-image
//   convention, so any image of a particle gives the same answer. z is absolute: the floor is the plane z = 0.
// - Contact forces keep the sign of the file: normal_force > 0 is REPULSIVE. The force analysis flips it to the
//   paper's sign (positive = attractive) when it builds the signed distribution.
// - contact j = -1 is the floor.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/common/vec3.hpp"

namespace adem::analysis {

struct Contact {
  std::int64_t i = 0;            // particle index
  std::int64_t j = -1;           // partner particle index (i < j), or -1 for the floor
  double normal_force = 0.0;     // F_n [N], positive = repulsive (the file's sign)
  Vec3 tangential_force{0, 0, 0};  // sliding force on i [N]
  double overlap = 0.0;          // δ [m]; negative for JKR necks
  double contact_radius = 0.0;   // a [m]
};

struct Packing {
  std::vector<Vec3> position;    // centres [m]
  std::vector<double> radius;    // [m]
  double box_x = 0.0;            // Lx [m]
  double box_y = 0.0;            // Ly [m]
  bool periodic_x = true;
  bool periodic_y = true;
  std::optional<std::vector<Contact>> contacts;  // absent when the source has no contact list

  std::size_t size() const { return position.size(); }
};

// Checks a packing once, at the boundary (readers call it): at least one particle, finite positions, radii > 0,
// box lengths > 0, centres not below the floor, x/y inside the box (a tolerance of one radius for periodic
// directions, whose positions are wrapped anyway), periodic boxes at least 4 r_max wide (the minimum-image
// convention needs every contact distance r_i + r_j below L/2), contact indices in range, contact data finite.
// Throws adem::InputError naming `what` (the file) and the first offending item.
void validate(const Packing& p, const std::string& what = "packing");

// Displacement x_j - x_i with the minimum-image convention in the periodic directions.
inline Vec3 separation(const Packing& p, std::size_t i, std::size_t j) {
  Vec3 d = p.position[j] - p.position[i];
  if (p.periodic_x) d.x() -= p.box_x * std::nearbyint(d.x() / p.box_x);
  if (p.periodic_y) d.y() -= p.box_y * std::nearbyint(d.y() / p.box_y);
  return d;
}

// Mean particle diameter d = 2·mean(r) [m], the length unit of g(r) and of the histograms.
double mean_diameter(const Packing& p);

}  // namespace adem::analysis
