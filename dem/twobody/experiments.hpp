#pragma once
// Controlled two-body experiments on the contact laws (used by `adem contact`, the tests and validation/):
//   collide    head-on impact at a given relative speed: restitution, sticking, duration, peak overlap
//   pulloff    displacement-controlled approach and separation: peak tension, overlap at break
//   curve      the force–overlap relation traced along approach and retraction (hysteresis included)
//   threshold  a slowly ramped sliding force / rolling torque / twisting moment held at a fraction of its limit
#include <string>
#include <vector>

#include "dem/contact/material.hpp"
#include "dem/contact/model.hpp"
#include "dem/contact/pair.hpp"
#include "dem/contact/timescales.hpp"

namespace adem::twobody {

struct PairSetup {
  contact::NormalModel model = contact::NormalModel::jkr;
  contact::Material material{};
  contact::Sphere sphere_i{};
  contact::Sphere sphere_j{};
  bool plane = false;                // sphere_i against the plane z = 0 (same material)
  double time_step_fraction = 0.04;  // dt = fraction · shortest contact period (as the deposition)
};

// Validates material, spheres and the time-step fraction (InputError naming the key).
void validate(const PairSetup& s);
contact::PairConstants pair_constants(const PairSetup& s);
contact::AnyContactLaw contact_law(const PairSetup& s);
// dt for an impact speed; throws InputError ("run.time_step_fraction") if it exceeds the stability limit.
double time_step(const PairSetup& s, double impact_speed);

struct CollisionResult {
  std::string outcome;           // "rebound", "bound" (energy below the break energy), "time_limit"
  bool stuck = false;            // outcome != "rebound"
  double impact_speed = 0.0;     // relative normal approach speed [m/s]
  double rebound_speed = 0.0;    // relative separation speed after the break [m/s] (0 if stuck)
  double restitution = 0.0;      // rebound/impact
  double contact_duration = 0.0; // [s]; when bound: the simulated part, to the end of the first compression
  double peak_overlap = 0.0;     // [m]
  double peak_overlap_over_delta_c = 0.0;  // 0 without adhesion
  double peak_force = 0.0;       // largest repulsive F_n [N]
  double energy_ratio = 0.0;     // kinetic energy after / before
  double time_step = 0.0;        // [s]
  long steps = 0;
  double sticking_speed_undamped = 0.0;  // sqrt(2W/m*), W the JKR hysteresis energy (0 without adhesion)
};

CollisionResult collide(const PairSetup& s, double speed, double max_periods = 4000.0);

// The undamped JKR sticking speed from the hysteresis energy: v_s = sqrt(2·W/m*), W = w·F_C·δ_C with
// w = jkr::hysteresis_energy_ratio() (docs/physics.md).
double undamped_sticking_speed(const contact::PairConstants& pc);

struct CurvePoint {
  std::string branch;  // "approach" or "retract"
  double delta = 0.0;  // [m]
  double force = 0.0;  // F_n [N], positive = repulsive
  double contact_radius = 0.0;
  bool in_contact = false;
};

struct PulloffResult {
  double speed = 0.0;                  // separation speed [m/s]
  double peak_tension = 0.0;           // max(-F_n) on retraction [N]
  double peak_tension_over_fc = 0.0;
  double break_overlap = 0.0;          // last overlap in contact on retraction [m]
  double break_overlap_over_delta_c = 0.0;  // ≈ -1
  double snap_in_force_over_fc = 0.0;  // F_n when the contact is made on approach, ≈ -8/9
  double damping_force_over_fc = 0.0;  // η_N·speed/F_C at x = 1: the dynamic share of the measured force
  long steps = 0;
  std::vector<CurvePoint> curve;
};

// JKR only (needs ω > 0). Approach from δ = -δ_C/2 to max_overlap, then separate to δ = -1.5δ_C, both at
// `speed`, with Δδ = resolution·δ_C per step. speed <= 0 picks the quasi-static speed at which the dashpot
// force η_N·speed is 10⁻⁴ F_C (at most 1 mm/s).
PulloffResult pulloff(const PairSetup& s, double speed = 0.0, double max_overlap_over_delta_c = 2.0,
                      double resolution = 1e-4, bool record_curve = false);

// The force–overlap curve of the laws (quasi-static: zero rates), approach then retraction, `points` samples per
// branch between delta_min and delta_max [m].
std::vector<CurvePoint> curve(const PairSetup& s, double delta_min, double delta_max, int points);

enum class ThresholdMode { sliding, rolling, twisting };
ThresholdMode parse_threshold_mode(const std::string& key, const std::string& name);

struct ThresholdResult {
  std::string mode;
  double limit = 0.0;      // F_crit [N] or the torque limit [N·m] at the start (JKR equilibrium, zero load)
  double applied = 0.0;    // final load [N] or [N·m]
  bool held = false;       // the contact never slipped/yielded and came to rest
  double final_rate = 0.0; // relative sliding speed [m/s] / rolling or twisting rate [rad/s] at the end
};

// Two equal spheres at the JKR zero-load equilibrium (x = 1). Equal and opposite loads are ramped up over
// `ramp_periods` periods of the resisting mode to fraction·limit and held for as long: tangential forces with
// rotation locked (sliding), torques perpendicular to n (rolling: Ω_i = -Ω_j, no slip at the contact point),
// torques about n (twisting).
ThresholdResult threshold(const PairSetup& s, ThresholdMode mode, double fraction, double ramp_periods = 40.0);

// The restitution coefficient against impact speed, JKR sphere–sphere and sphere–plane and the non-adhesive
// (Hertz) sphere–sphere at the same E, R and e: `points` speeds spaced logarithmically over [v_min, v_max].
struct RestitutionRow {
  double speed = 0.0;  // [m/s]
  double jkr_sphere = 0.0, jkr_plane = 0.0, hertz_sphere = 0.0;
  bool jkr_sphere_stuck = false;
};
std::vector<RestitutionRow> restitution_sweep(const PairSetup& s, double v_min, double v_max, int points);
// The largest sampled speed at which the JKR sphere–sphere impact stuck (0 if none did).
double largest_sticking_speed(const std::vector<RestitutionRow>& rows);

}  // namespace adem::twobody
