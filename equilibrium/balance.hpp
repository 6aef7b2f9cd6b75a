#pragma once
// Two-particle mechanical equilibrium (paper §3.4, Figs. fschematic and mecheql; docs/equilibrium.md): the static balance of
// a particle p1 resting on a fixed particle p2 (or on the fixed plane), with the contact laws of the DEM.
//
// Geometry, in the plane that contains the contact normal and the external force:
//   θ    angle between the contact normal and the vertical = angle of the contact plane to the horizontal [rad]
//   β    direction of F_ext measured from the downward vertical, positive towards the down-slope side [rad];
//        β = 0 is the paper's vertical force (gravity, a vertical electric field, ...)
//   ψ = θ + β   angle between F_ext and the inward normal n (from p1 towards p2)
// Balance of p1 (the contact force on p1 is -F_ext; torques about p1's centre, where F_ext acts):
//   F_ne = F·cosψ     elastic normal force, positive = compressive (repulsive), as in the contact laws
//   F_s  = F·sinψ     tangential contact force, pointing up-slope (it opposes the down-slope pull)
//   M_r  = F_s·l      rolling torque that balances the moment of F_s (applied at the contact point) about p1's
//                     centre; lever l = r_1 (the paper's sketch, default) or l = r_1 - δ/2 (the contact point of
//                     the DEM, dem/contact/kinematics.hpp)
// These three equations determine F_ne, F_s and M_r (the paper's "isostatic condition"); the configuration is in
// equilibrium when every limit holds:
//   sliding   |F_s| ≤ μ_f·|F_ne + 2F_C|                    (sliding::critical_force, Thornton & Yin 1991)
//   rolling   |M_r| ≤ k_r(a)·ξ_crit, k_r = 4F_C(a/a0)^(3/2) (rolling::stiffness, Dominik & Tielens 1995)
//             with a from the JKR load relation (jkr::contact_radius_ratio_from_load)
//   pull-off  F_ne ≥ -F_C (JKR under load control); Hertz: F_ne ≥ 0
// The rolling limit of the DEM's law has an alternative here, the paper's pressure-distribution view
// (Fig. fschematic): the contact pressure is replaced by two resultant normal forces f_front, f_rear at ±a from
// the contact centre, f_front + f_rear = F_ne and (f_front - f_rear)·a = M_r. Hertz has no tension, f_rear ≥ 0;
// JKR's rim is adhesive and the rear stays attached down to f_rear ≥ -F_C (the pull-off force, the paper's "until
// the critical pull-off force F_C is reached"). The limit is therefore |M_r| ≤ a·(F_ne + 2·f_t) with f_t = F_C
// (JKR) or 0 (Hertz): for Hertz tanψ ≤ a_H/l, the paper's Hertz line.
//
// Rigid or compliant geometry. The lines above are for the configuration at θ as given (rigid, the paper's and
// the closed forms' view). In the DEM the contact springs stretch under the load and p1's centre moves
// tangentially by ξ_s + (l/R)·ξ_r (sliding spring ξ_s = F_s/k_T, k_T = 8Ga; rolling spring ξ_r = M_r/k_r, p1
// rolling on p2 about the contact point), which turns the line of centres (length d = r_1 + r_2 - δ) by
//   Δ = (ξ_s + (l/R)·ξ_r)/d          (0 on a plane; no ξ_r term when the rolling limit is off: rotation locked)
// always towards larger θ. At the rolling limit ξ_r = ξ_crit = θ_crit·R, so Δ ≈ θ_crit·l/d ≈ θ_crit/2 for equal
// spheres: a sizable part of small angles. With `compliant` the balance is taken at ψ' = θ + β + Δ(ψ'), solved
// self-consistently; it reproduces the DEM's onset of plastic rolling at small θ (docs/equilibrium.md).
//
// Units: SI (N, m, N·m, rad). Hertz is the ω → 0 limit: a problem built for Hertz has F_C = a0 = δ_C = 0.
#include <limits>
#include <string>

#include "dem/contact/pair.hpp"
#include "dem/twobody/experiments.hpp"

namespace adem::equilibrium {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

enum class Lever { radius, contact_point };           // l = r_1, or l = r_1 - δ/2 as in the DEM
enum class RollingModel { dem, pressure };           // k_r·ξ_crit (the DEM's law), or front/rear forces (paper)
enum class Limit { none, sliding, rolling, pull_off };

Lever parse_lever(const std::string& key, const std::string& name);
RollingModel parse_rolling_model(const std::string& key, const std::string& name);
// "rigid" (balance at θ) → false, "compliant" (at θ turned by the springs' elastic displacement) → true.
bool parse_compliant_geometry(const std::string& key, const std::string& name);
const char* geometry_name(bool compliant);
const char* to_string(Lever l);
const char* to_string(RollingModel m);
const char* to_string(Limit l);

// One two-particle configuration without the angle and the load.
struct Problem {
  contact::PairConstants pc;  // p1 = i (the supported particle), p2 = j (fixed) or the plane; F_C = 0 for Hertz
  bool adhesive = true;       // JKR (ω > 0) or Hertz
  double r1 = 0.0;            // radius of p1 [m]
  double direction = 0.0;     // β [rad]
  Lever lever = Lever::radius;
  RollingModel rolling_model = RollingModel::dem;
  bool sliding = true;        // limits taken into account (pull-off always is)
  bool rolling = true;
  bool compliant = false;     // balance in the configuration turned by the springs' elastic displacement
};

// From a validated pair set-up (twobody::validate): model, material, spheres, plane.
Problem make_problem(const twobody::PairSetup& s, double direction = 0.0, Lever lever = Lever::radius,
                     RollingModel rolling_model = RollingModel::dem);

// Contact state under a normal load N (= F_ne) [N]; N must be ≥ the pull-off load (-F_C, Hertz 0).
double contact_radius(const Problem& p, double N);  // a [m]
double overlap(const Problem& p, double N);         // δ [m]
double lever_arm(const Problem& p, double N);       // l [m]

// Hertz load inversion F = (4/3)·E·sqrt(R)·δ^(3/2) → δ = (3F/(4E·sqrt R))^(2/3) (hertz.hpp for the forward law).
double hertz_overlap_from_load(double R, double E, double N);

// Capacities of the limits at normal load N: the tangential force [N], the rolling torque [N·m] and the
// tension [N] the contact can carry.
double sliding_capacity(const Problem& p, double N);
double rolling_capacity(const Problem& p, double N);
double tension_capacity(const Problem& p);

// Elastic rotation Δ of the line of centres [rad] for the contact state (N, T, M) (see above; 0 for a plane).
double compliance_rotation(const Problem& p, double N, double T, double M);

// Loads on the contact for contact angle θ [rad] and external force F [N] (≥ 0).
struct Loads {
  double psi = 0.0;  // θ + β (+ Δ when compliant) [rad]
  double F = 0.0;
  double N = 0.0;    // F_ne [N], + compressive
  double T = 0.0;    // F_s [N]
  double M = 0.0;    // M_r [N·m]
  double a = 0.0;    // contact radius [m] (0 beyond pull-off)
  double l = 0.0;    // lever [m]
  double f_front = 0.0, f_rear = 0.0;  // resultant normal forces at ±a (pressure view) [N]
};
Loads loads(const Problem& p, double theta, double F);

// margin = 1 - demand/capacity: ≥ 0 holds, < 0 fails (-inf when a zero capacity is loaded).
struct Margins {
  double sliding = infinity, rolling = infinity, pull_off = infinity;
  double sliding_demand = 0.0, sliding_capacity = 0.0;
  double rolling_demand = 0.0, rolling_capacity = 0.0;
  double pull_off_demand = 0.0, pull_off_capacity = 0.0;  // tension carried / tension allowed
  bool holds = false;
  Limit closest = Limit::none;  // the active limit with the smallest margin
  double closest_margin = infinity;
};
Margins margins(const Problem& p, double theta, double F);

// Scaled violation of the limits that are switched on, max over them of (demand - capacity)/scale (< 0 holds).
double violation(const Problem& p, const Loads& l, Limit* which = nullptr);

// ---- Closed forms (JKR, lever = r_1; ψ = θ + β in [0, π]) -------------------------------------------------------
// Sliding line: F·sinψ = μ(F·cosψ + 2F_C)  →  F = 2μF_C/(sinψ - μ·cosψ) for sinψ > μ·cosψ, else +inf.
double sliding_line_force(double friction, double F_C, double psi);
// Rolling line of the DEM's law: F·sinψ·r_1 = k_r·ξ_crit = 2F_C·ξ_crit·(1 + sqrt(1 + F·cosψ/F_C)). With
// c = ξ_crit/r_1 and φ = F/F_C, squaring gives φ(φ·sin²ψ - 4c·sinψ - 4c²·cosψ) = 0, so
//   F = 4c·F_C·(sinψ + c·cosψ)/sin²ψ       (the root with φ·sinψ ≥ 2c; +inf at ψ = 0).
double rolling_line_force(double F_C, double xi_crit_over_lever, double psi);
// Pull-off line: F·cosψ = -F_C for ψ > π/2, else +inf.
double pull_off_line_force(double F_C, double psi);
// Hertz line of the pressure view (f_rear ≥ 0): tanψ = a_H/r_1 with a_H = (3F·cosψ·R/(4E))^(1/3), i.e. the
// MINIMUM load F = 4E·r_1³·tan³ψ/(3R·cosψ) for which the contact is large enough (ψ < π/2).
double hertz_line_force(double E, double R, double r1, double psi);

// ---- Lines as the largest angle at a given load (the diagram) ---------------------------------------------------
// θ_max(F) in [0, π/2] for a vertical force (β = 0) and the one limit `which` of p (sliding or rolling with
// p.rolling_model): the demand rises and the capacity falls with θ, so the hold set is [0, θ_max]; found by
// bisection to 1e-15 rad. Returns π/2 when the whole range holds.
double max_angle(const Problem& p, Limit which, double F);

}  // namespace adem::equilibrium
