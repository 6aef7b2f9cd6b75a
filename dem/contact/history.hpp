#pragma once
// Per-contact history (typed, one per pair in the contact table), and the frame rotation of the springs.
#include <cmath>

#include "dem/common/vec3.hpp"

namespace adem::contact {

struct ContactHistory {
  bool in_contact = false;                // JKR hysteresis state: made at δ ≥ 0, kept while δ ≥ -δ_C
  Vec3 sliding_spring = Vec3::Zero();     // ξ_s = ∫ v_slip dt, in the tangent plane [m]
  Vec3 rolling_spring = Vec3::Zero();     // ξ_r = ∫ v_L dt, in the tangent plane [m]
  double twisting_angle = 0.0;            // ∫ Ω_T dt [rad]
  double radius_root = 0.0;               // sqrt(a/a0) at the last evaluation (JKR): where the next a(δ) solve starts
};

// The same contact seen from the other particle (i and j swapped). n → -n and v_slip → -v_slip, so the sliding
// spring changes sign (its force -k_T·ξ_s acts on the other body); v_L = -R·Ω_rel × n and Ω_T = Ω_rel·n are
// unchanged (both factors change sign), so the rolling spring and the twisting angle stay as they are.
inline ContactHistory seen_from_other_side(ContactHistory h) {
  h.sliding_spring = -h.sliding_spring;
  return h;
}

// Keep a spring in the current tangent plane as the contact frame turns: drop its normal component and
// restore its length (the stored displacement rotates with the contact rather than shrinking).
inline Vec3 rotate_into_tangent_plane(const Vec3& spring, const Vec3& n) {
  const double len2 = spring.squaredNorm();
  if (len2 == 0.0) return spring;
  const Vec3 t = spring - spring.dot(n) * n;
  const double t2 = t.squaredNorm();
  if (t2 == 0.0) return Vec3::Zero();
  return t * std::sqrt(len2 / t2);
}

}  // namespace adem::contact
