#pragma once
// General equilibrium solver: the largest external force F_ext that p1 can carry at contact angle θ, posed as a
// constrained optimisation and solved with NLopt (SLSQP, gradient-based sequential quadratic programming).
//
// Unknowns (scaled by F_C and F_C·r_1): φ = F/F_C, n = F_ne/F_C, t = F_s/F_C, m = M_r/(F_C·r_1), and for the
// pressure view the two resultant normal forces f_front/F_C, f_rear/F_C.
//   maximise φ subject to
//     n - φ·cosψ = 0,  t - φ·sinψ = 0                       force balance (normal, tangential)
//     m - t·l(n)/r_1 = 0                                    torque balance about p1's centre
//     pressure view only: f_front + f_rear = n, (f_front - f_rear)·a(n)/r_1 = m
//     ±t ≤ μ_f·(n + 2)                                      sliding  (|F_s| ≤ μ|F_ne + 2F_C|; n + 2 ≥ 1 > 0)
//     ±m ≤ k_r(a(n))·ξ_crit/(F_C·r_1)                       rolling, the DEM's law
//     or f_front, f_rear ≥ -1                               rolling, pressure view (rear attached down to -F_C)
//     n ≥ -1                                                pull-off (a bound)
//     0 ≤ φ ≤ φ_cap                                         (φ at the cap: no limit binds up to cap·F_C)
// All constraint values come from the same contact functions as the DEM (equilibrium/balance.hpp); their
// derivatives are the analytic derivatives of those formulas.
//
// With the compliant geometry (balance.hpp) the angle ψ' is one more unknown, with the equality
// ψ' - ψ - Δ(n, t, m) = 0 (Δ's derivative in n by central differences, the others exact).
//
// Robustness: SLSQP is started on the balance at F = F_C, 0.1·F_C, 10·F_C and at the cap, in turn; an answer is
// accepted only if NLopt reports success (or "roundoff limited", SLSQP's usual end at an optimum it cannot
// improve in floating point), the balance holds to 1e-9, it lies on the boundary of the limits
// (|violation| ≤ 1e-8, balance.hpp: violation) or at the cap inside them, and 64 loads below it (down to 1e-6 of
// it) all hold, so that it is the first limit a growing load meets. If no start passes, the solver falls back
// to a bracketing search along the balance (the one-parameter family F ↦ loads(θ, F)): a geometric march from
// F = 1e-9·F_C to the first violated limit (ratio 1.1), then bisection to 1e-15 relative. The fallback is also
// available alone (max_force_bracket) as an independent reference. Only JKR (ω > 0) has a maximal load: without adhesion the
// sliding limit is independent of F, the DEM's rolling resistance vanishes, and the Hertz pressure line is a
// minimal load (balance.hpp: hertz_line_force).
#include <limits>
#include <string>

#include "equilibrium/balance.hpp"

namespace adem::equilibrium {

struct SolverOptions {
  double xtol_rel = 1e-12;   // NLopt relative tolerance on the unknowns
  int max_evaluations = 500;
  double force_cap = 1e8;    // φ_cap: loads above cap·F_C count as unlimited
  bool fallback = true;      // bracket when the NLopt answer fails the checks
};

struct Solution {
  double force = 0.0;         // F_max [N]; +inf when unlimited (up to the cap)
  bool unlimited = false;
  Limit binding = Limit::none;
  Loads at_limit;             // loads at F_max (when limited)
  // Diagnostics of the NLopt run.
  double nlopt_force = 0.0;   // NLopt's raw answer [N]
  int nlopt_status = 0;       // nlopt::result (negative: failure; -100: exception)
  int evaluations = 0;
  double residual = 0.0;      // largest scaled balance residual of the NLopt answer
  double boundary_violation = 0.0;  // scaled limit violation at the NLopt answer (0 = exactly on the line)
  bool fallback_used = false;
  std::string method;         // "nlopt-slsqp" or "bracket"
};

// p.adhesive must be true. θ in [0, π/2] [rad].
Solution max_force(const Problem& p, double theta, const SolverOptions& o = {});
// The independent one-dimensional reference (bracketing along the balance).
Solution max_force_bracket(const Problem& p, double theta, double force_cap = 1e8);

// One configuration (adem equilibrium point): the loads and margins at (θ, F), and — with adhesion, where a largest
// load exists — the largest load at θ overall, which limit binds there, and the largest load each limit alone
// allows (the other one switched off). Without adhesion the largest loads are NaN and binding is Limit::none.
struct PointAssessment {
  Loads loads;
  Margins margins;
  double max_force = std::numeric_limits<double>::quiet_NaN();  // [N]; +inf: unlimited
  Limit binding = Limit::none;
  double max_force_sliding = std::numeric_limits<double>::quiet_NaN();
  double max_force_rolling = std::numeric_limits<double>::quiet_NaN();
};
PointAssessment assess_point(const Problem& p, double theta, double force);

}  // namespace adem::equilibrium
