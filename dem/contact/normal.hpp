#pragma once
// Normal elastic(-adhesive) stage of the contact composite: contact existence (hysteresis) and F_ne(δ), a(δ).
//
// JKR (Marshall 2009; the paper): a contact is made on approach when δ ≥ 0 — it snaps to x = (2/3)^(2/3),
// F_ne = -(8/9)F_C — and is kept while δ ≥ -δ_C; it breaks at δ = -δ_C with F_ne = -(5/9)F_C. (LAMMPS breaks
// earlier, at the F = -F_C point, δ ≈ -0.48δ_C: docs/physics.md.)
// Hertz (the ω -> 0 limit): in contact while δ > 0.
// Both are small value types selected once per run (model.hpp); no virtual call in the pair loop.
#include "dem/contact/hertz.hpp"
#include "dem/contact/jkr.hpp"
#include "dem/contact/pair.hpp"

namespace adem::contact {

struct NormalResult {
  bool in_contact = false;
  double a = 0.0;          // contact radius [m]
  double a_over_a0 = 0.0;  // x (JKR); 0 for Hertz
  double root = 0.0;       // sqrt(x) (JKR; the next evaluation's starting point, jkr::contact_radius_root); 0 for Hertz
  double F_ne = 0.0;       // elastic + adhesive normal force [N], positive = repulsive
  double F_C = 0.0;        // adhesion scale entering the limits (0 for Hertz)
};

// JKR with a(δ) solved from the contact's previous root (followed = true: jkr::contact_radius_root, what the
// engine runs) or in closed form at every evaluation (followed = false: jkr::contact_radius_ratio and
// F/F_C = 4x³ - 4x^(3/2), the arithmetic of the engine before 2026-12-18, kept for the checkpoints of that
// time and to measure the Newton path against). The two agree within 1e-15 (tests/contact).
template <bool followed>
struct JkrNormalWith {
  static constexpr const char* name = "jkr";

  // The range beyond geometric contact over which a made contact persists (neighbour-search skin).
  static double range(const PairConstants& pc) { return pc.delta_C; }

  // root_guess: sqrt(a/a0) of the contact's previous evaluation (0 = none: the closed form).
  NormalResult operator()(const PairConstants& pc, double delta, bool was_in_contact, double root_guess = 0.0) const {
    NormalResult r;
    r.in_contact = was_in_contact ? delta >= -pc.delta_C : delta >= 0.0;
    if (!r.in_contact) return r;
    if constexpr (followed) {
      r.root = jkr::contact_radius_root(delta / pc.delta_C, root_guess);
      r.a_over_a0 = r.root * r.root;
      r.F_ne = pc.F_C * jkr::force_ratio_of_root(r.root);
    } else {
      r.a_over_a0 = jkr::contact_radius_ratio(delta / pc.delta_C);
      r.F_ne = pc.F_C * jkr::force_ratio(r.a_over_a0);
    }
    r.a = r.a_over_a0 * pc.a0;
    r.F_C = pc.F_C;
    return r;
  }

  // Stored energy relative to the moment of contact [J] (F_ne = dU/dδ).
  static double energy(const PairConstants& pc, double delta) {
    return pc.F_C * pc.delta_C * jkr::energy_ratio(jkr::contact_radius_ratio(delta / pc.delta_C));
  }
};
using JkrNormal = JkrNormalWith<true>;
using JkrClosedFormNormal = JkrNormalWith<false>;

struct HertzNormal {
  static constexpr const char* name = "hertz";

  static double range(const PairConstants&) { return 0.0; }

  NormalResult operator()(const PairConstants& pc, double delta, bool /*was_in_contact*/, double = 0.0) const {
    NormalResult r;
    r.in_contact = delta > 0.0;
    if (!r.in_contact) return r;
    r.a = hertz::contact_radius(pc.R, delta);
    r.F_ne = hertz::force(pc.R, pc.E, delta);
    return r;
  }

  static double energy(const PairConstants& pc, double delta) { return hertz::energy(pc.R, pc.E, delta); }
};

}  // namespace adem::contact
