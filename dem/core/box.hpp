#pragma once
// The box of a scene: periodic in x and y with side L (positions kept in [0, L)), unbounded in z above the floor;
// or open in every direction (the two-body test bed), where both operations below are the identity.
#include <cmath>

#include "dem/common/vec3.hpp"

namespace adem::core {

struct PeriodicBox {
  double L = 0.0;
  bool periodic = true;

  static PeriodicBox open() { return {0.0, false}; }

  // The nearest image of a difference of two positions in [0, L): within (-L, L), so one conditional shift per
  // axis gives it.
  Vec3 min_image(Vec3 d) const { return periodic ? periodic_image(d) : d; }
  // The same for a box known to be periodic (the deposition's pair loop: no test of the flag per pair).
  Vec3 periodic_image(Vec3 d) const {
    const double h = 0.5 * L;
    if (d.x() > h) d.x() -= L; else if (d.x() < -h) d.x() += L;
    if (d.y() > h) d.y() -= L; else if (d.y() < -h) d.y() += L;
    return d;
  }
  // Any position back into [0, L) in x and y.
  Vec3 wrap(Vec3 x) const {
    if (!periodic) return x;
    x.x() -= L * std::floor(x.x() / L);
    x.y() -= L * std::floor(x.y() / L);
    return x;
  }
  // A position that moved by less than L in one step back into [0, L).
  void wrap_step(Vec3& x) const {
    if (!periodic) return;
    if (x.x() >= L) x.x() -= L; else if (x.x() < 0.0) x.x() += L;
    if (x.y() >= L) x.y() -= L; else if (x.y() < 0.0) x.y() += L;
  }
};

}  // namespace adem::core
