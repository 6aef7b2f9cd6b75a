#pragma once
// What `adem contact` and `adem demo` report of the two-body experiments (experiments.hpp): the JSON records
// and the text a user reads, built here so that the commands only parse, call and print.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dem/twobody/experiments.hpp"

namespace adem::twobody {

// The pair as run: model, spheres (or the plane), every material field by its scene-key name, the step fraction.
nlohmann::json to_json(const PairSetup& s);

// The force–overlap curve as CSV (SI columns; with ω > 0 also δ/δ_C, a/a0, F/F_C).
std::string curve_csv(const std::vector<CurvePoint>& points, const contact::PairConstants& pc);

nlohmann::json collision_json(const PairSetup& s, const CollisionResult& r);
std::string collision_text(const PairSetup& s, const CollisionResult& r);

nlohmann::json pulloff_json(const PairSetup& s, const PulloffResult& r);
std::string pulloff_text(const PairSetup& s, const PulloffResult& r);
// The recorded approach–separation path (pulloff(..., record_curve = true)) as CSV.
std::string pulloff_curve_csv(const PairSetup& s, const PulloffResult& r);

nlohmann::json threshold_json(const PairSetup& s, const ThresholdResult& r, double fraction);
std::string threshold_text(const ThresholdResult& r);

// The restitution coefficient against impact speed, JKR sphere–sphere and sphere–plane and the non-adhesive
// (Hertz) sphere–sphere at the same E, R and e: `points` speeds spaced logarithmically over [v_min, v_max].
struct RestitutionRow {
  double speed = 0.0;  // [m/s]
  double jkr_sphere = 0.0, jkr_plane = 0.0, hertz_sphere = 0.0;
  bool jkr_sphere_stuck = false;
};
std::vector<RestitutionRow> restitution_sweep(const PairSetup& s, double v_min, double v_max, int points);
std::string restitution_csv(const std::vector<RestitutionRow>& rows);
// The largest sampled speed at which the JKR sphere–sphere impact stuck (0 if none did).
double largest_sticking_speed(const std::vector<RestitutionRow>& rows);

}  // namespace adem::twobody
