#pragma once
// When can two free flights first come within reach of each other (the flight-against-flight part of a flight's
// schedule, Flights::reach_of_flights in flights.hpp)? Gravity cancels between two flights, so their separation
// d(t) = d0 + Δv·t is a straight line; they could touch once |d(t)| = D (radii plus skin) while approaching, the
// smaller root of |Δv|²t² + 2(d0·Δv)t + |d0|² - D² = 0. d0 is the nearest periodic image; the other images are at
// d0 + (mL, nL, 0), each at least L - |d0_xy| away in the plane, so none can come within reach before the horizon
// (L - |d0_xy| - D)/|Δv_xy|, after which the schedule is redone.
// Two spheres already within reach but separating only move apart (no reach). A rigid body's bounding sphere does
// not: its members turn about the centre of mass, so a member can close on the other flight while the centres
// separate. With a rigid body on either side (rotating), being within reach is reaching, whatever the centres do
// (found on an Ad = 0.004 run: a dimer turned onto a single flight beside it, 0.52 r_p of overlap at landing).
#include <algorithm>
#include <cmath>
#include <limits>

#include "dem/common/vec3.hpp"

namespace adem::core {

struct FlightReach {
  double tau = std::numeric_limits<double>::infinity();      // time to reach [s] (0: now; inf: never)
  double horizon = std::numeric_limits<double>::infinity();  // the periodic-image horizon [s]
};

inline FlightReach reach_between(const Vec3& d0, const Vec3& dv, double D, double L, bool rotating) {
  FlightReach out;
  const double dv_xy = std::sqrt(dv.x() * dv.x() + dv.y() * dv.y());
  if (dv_xy > 0.0) out.horizon = std::max(0.0, (L - std::sqrt(d0.x() * d0.x() + d0.y() * d0.y()) - D) / dv_xy);
  const double a = dv.squaredNorm(), b = 2.0 * d0.dot(dv), c = d0.squaredNorm() - D * D;
  if (rotating && c <= 0.0) {
    out.tau = 0.0;
    return out;
  }
  if (b >= 0.0 || a == 0.0) return out;  // separating from the nearest image, or relatively at rest
  if (c <= 0.0) {
    out.tau = 0.0;
    return out;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return out;  // passes by
  out.tau = (-b - std::sqrt(disc)) / (2.0 * a);
  return out;
}

}  // namespace adem::core
