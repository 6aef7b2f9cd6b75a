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

// The restitution sweep (experiments.hpp) as CSV: speed and the three restitution coefficients.
std::string restitution_csv(const std::vector<RestitutionRow>& rows);

}  // namespace adem::twobody
