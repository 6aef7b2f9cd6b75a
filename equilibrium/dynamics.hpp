#pragma once
// Verification of the equilibrium lines against dynamics (docs/equilibrium.md, "Verification against dynamics"): the two-body DEM
// (dem/twobody, the same contact composite as the deposition engine) run at a given (θ, F_ext).
//
// Set-up: p2 fixed at the origin (or the plane z = 0); p1 placed along the contact normal at angle θ from the
// vertical, at the JKR zero-load equilibrium overlap (x = 1, δ = (2/3)·6^(1/3)·δ_C, an exact rest state at
// F_ext = 0); no gravity. The vertical external force on p1 is ramped linearly from 0 to F_ext over `ramp`
// periods of the mechanism's slowest mode and then held for `hold` periods. For a plane the plane cannot tilt,
// so the force is tilted instead: F_ext at angle θ from the plane's normal (the same ψ = θ).
// One mechanism is isolated per run:
//   sliding   p1's rotation is locked (no rolling, the torque balance is carried by the lock)
//   rolling   μ_f is raised to `rolling_friction` so that the contact cannot slide; only rolling can yield
// Classification: the run FAILED if the law's own flag fired (sliding: the Coulomb limit was reached;
// rolling: |ξ_r| > ξ_crit, plastic rolling), the contact broke, or p1 moved tangentially by more than
// `motion_threshold`·r_1; otherwise it HELD. A failed run stops once the motion is confirmed.
//
// Mode periods (for the ramp): sliding 2π·sqrt(m_1/k_T), rolling 2π·sqrt((I_1 + m_1·r_1²)/(k_r·R)) (p1 rolling
// about the contact point against the rolling spring, rotational stiffness k_r·R), both at the zero-load
// contact radius a0 (the loaded contact is stiffer, so these are upper bounds). The step is the two-body step of
// the pair (twobody::time_step), reduced by sqrt(x) at the target load's contact radius x = a/a0 (the contact
// stiffnesses grow ∝ a).
#include <limits>
#include <string>
#include <vector>

#include "dem/twobody/experiments.hpp"

namespace adem::equilibrium {

enum class Mechanism { sliding, rolling };
const char* to_string(Mechanism m);

struct DemOptions {
  double ramp = 40.0;              // ramp duration [mode periods]
  double hold = 20.0;              // hold after the ramp [mode periods]
  double rolling_friction = 1e6;   // μ_f used to suppress sliding in rolling runs
  double motion_threshold = 0.05;  // tangential displacement of p1 that counts as motion [r_1]
};

struct DemOutcome {
  bool held = false;
  bool flagged = false;        // the law's slip / plastic-rolling flag fired
  bool moved = false;          // tangential motion beyond the threshold
  bool broken = false;         // the contact broke
  double flag_load = 0.0;      // F_ext when the flag first fired [N]
  double displacement = 0.0;   // final tangential displacement of p1 [m]
  double final_speed = 0.0;    // |v_1| at the end [m/s]
  double final_angle = 0.0;    // angle of the contact normal from the vertical at the end [rad] (spheres)
  double time_step = 0.0;
  long steps = 0;
};

// s: validated pair set-up (JKR). theta in [0, π/2] [rad], force ≥ 0 [N].
DemOutcome run_dem(const twobody::PairSetup& s, Mechanism m, double theta, double force, const DemOptions& o = {});

// One verification point: the solver's line for the isolated mechanism (NLopt, lever r_1 - δ/2 as in the DEM),
// the load fraction of it that was applied, and what the DEM did.
struct VerificationPoint {
  Mechanism mechanism = Mechanism::sliding;
  double theta = 0.0;       // [rad]
  double line_force = 0.0;  // solver's F_max(θ) [N]
  double fraction = 0.0;    // applied F_ext / line_force
  bool expect_hold = false; // fraction < 1
  DemOutcome outcome;
  bool agrees() const { return outcome.held == expect_hold; }
};

// The default angles of a line: `count` angles evenly spaced from the lower end to 90°. Rolling starts at 5°
// (below, the rolling spring's own rotation at the limit, ≈ θ_crit/2 of arc, is a sizable fraction of θ and
// moves the configuration during loading); sliding starts where the sliding line is 4 F_C (above tanθ = μ the
// line falls steeply from +inf, and there a small elastic change of θ changes F_max a lot).
// `lower` [rad] replaces the lower end when it is a number (e.g. 0.5° for the compliant geometry).
std::vector<double> verification_angles(const twobody::PairSetup& s, Mechanism m, int count,
                                        double lower = std::numeric_limits<double>::quiet_NaN());

// Runs the DEM at (1 - margin) and (1 + margin) times the line at each angle; the line is the solver's for the
// rigid configuration at θ, or with `compliant` for the configuration turned by the springs (balance.hpp).
std::vector<VerificationPoint> verify_line(const twobody::PairSetup& s, Mechanism m, const std::vector<double>& thetas,
                                           double margin = 0.1, bool compliant = false, const DemOptions& o = {});

// The tally of a verification for one mechanism: its points, how many held, how many agree with the solver, and
// over the points expected to fail whose law flagged, the range of the flag's onset relative to the line
// (flag load / line force - 1).
struct VerificationTally {
  int points = 0, held = 0, agree = 0;
  int flagged_failures = 0;
  double onset_min = 0.0, onset_max = 0.0;  // valid when flagged_failures > 0
};
VerificationTally tally(const std::vector<VerificationPoint>& points, Mechanism m);

// The points as CSV, one row each after the header (mechanism, θ in degrees, the line, the fraction, expected and
// observed outcome, the flag and its onset over the line, the final displacement over r1 and angle in degrees).
std::string verification_csv(const std::vector<VerificationPoint>& points, double r1);

}  // namespace adem::equilibrium
