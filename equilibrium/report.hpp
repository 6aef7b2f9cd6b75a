#pragma once
// What `adem equilibrium` reports (docs/equilibrium.md): the diagram's summary.json and its per-radius lines, one
// point's loads, margins and largest load, and the DEM verification's tally — JSON records and the text a user
// reads, built here so that the command only parses, calls and prints.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "equilibrium/diagram.hpp"
#include "equilibrium/dynamics.hpp"
#include "equilibrium/solver.hpp"

namespace adem::equilibrium {

// summary.json of a diagram: the set-up, the axis, the timings, per radius F_C, the weight, the forces at 90° in
// F_C (null where a line does not exist), the Hertz line's largest angle and the NLopt check.
nlohmann::json diagram_json(const Diagram& d, const DiagramOptions& o, double compute_time_s, double wall_time_s);
std::string diagram_text(const Diagram& d, const DiagramOptions& o, double compute_time_s, double wall_time_s);

// One configuration as asked: the angle θ and the direction β of F_ext from the downward vertical [deg], F_ext [N].
struct PointQuery {
  double theta_deg = 0.0;
  double force = 0.0;
  double direction_deg = 0.0;
};
nlohmann::json point_json(const twobody::PairSetup& s, const Problem& p, const PointQuery& q, const PointAssessment& a);
std::string point_text(const twobody::PairSetup& s, const Problem& p, const PointQuery& q, const PointAssessment& a);

// The verification of some mechanisms' lines: the points and their tallies.
struct VerificationReport {
  std::vector<VerificationPoint> points;
  std::vector<Mechanism> mechanisms;
  int agree = 0;  // over every mechanism
  double wall_time_s = 0.0;
};
VerificationReport report_verification(std::vector<VerificationPoint> points, const std::vector<Mechanism>& mechanisms,
                                       double wall_time_s);
nlohmann::json verification_json(const twobody::PairSetup& s, const VerificationReport& r, double margin,
                                 bool compliant);
// The table of points and each mechanism's tally; `table` names the CSV file the table is written to.
std::string verification_text(const VerificationReport& r, const std::string& table);

}  // namespace adem::equilibrium
