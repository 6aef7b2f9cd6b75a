// adem contact: the contact laws as a user tool (curve, collide, pulloff, threshold).
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/twobody/report.hpp"

namespace adem::cli {

namespace {

struct CurveOptions {
  PairOptions pair;
  double min_overlap = std::numeric_limits<double>::quiet_NaN();
  double max_overlap = std::numeric_limits<double>::quiet_NaN();
  int points = 401;
  std::string out;
};

void run_curve(const CurveOptions& o) {
  const twobody::PairSetup s = resolve(o.pair);
  const contact::PairConstants pc = twobody::pair_constants(s);
  const double scale = pc.delta_C > 0.0 ? pc.delta_C : 1e-3 * pc.R;
  const double lo = std::isnan(o.min_overlap) ? -1.5 * scale : o.min_overlap;
  const double hi = std::isnan(o.max_overlap) ? 4.0 * scale : o.max_overlap;
  if (!std::isnan(o.min_overlap)) check::finite("min_overlap", lo);
  if (!std::isnan(o.max_overlap)) check::finite("max_overlap", hi);
  const auto pts = twobody::curve(s, lo, hi, o.points);
  const std::string csv = twobody::curve_csv(pts, pc);
  if (o.out.empty()) {
    std::cout << csv;
  } else {
    io::write_text_atomically(o.out, csv);
    std::cout << "wrote " << pts.size() << " points (" << contact::to_string(s.model) << ") to " << o.out << "\n";
  }
}

struct CollideOptions {
  PairOptions pair;
  double speed = 0.0;
  bool json = false;
  std::string out;
};

void run_collide(const CollideOptions& o) {
  const twobody::PairSetup s = resolve(o.pair);
  const twobody::CollisionResult r = twobody::collide(s, o.speed);
  emit_json(twobody::collision_json(s, r), o.out, o.json);
  if (!o.json) std::cout << twobody::collision_text(s, r);
}

struct PulloffOptions {
  PairOptions pair;
  double speed = 0.0;
  double max_overlap = 2.0;
  double resolution = 1e-4;
  bool json = false;
  std::string out;
  std::string curve;
};

void run_pulloff(const PulloffOptions& o) {
  const twobody::PairSetup s = resolve(o.pair);
  const twobody::PulloffResult r = twobody::pulloff(s, o.speed, o.max_overlap, o.resolution, !o.curve.empty());
  if (!o.curve.empty()) io::write_text_atomically(o.curve, twobody::pulloff_curve_csv(s, r));
  emit_json(twobody::pulloff_json(s, r), o.out, o.json);
  if (!o.json) std::cout << twobody::pulloff_text(s, r);
}

struct ThresholdOptions {
  PairOptions pair;
  std::string mode = "sliding";
  double fraction = 0.9;
  bool json = false;
  std::string out;
};

void run_threshold(const ThresholdOptions& o) {
  const twobody::PairSetup s = resolve(o.pair);
  const auto r = twobody::threshold(s, twobody::parse_threshold_mode("mode", o.mode), o.fraction);
  emit_json(twobody::threshold_json(s, r, o.fraction), o.out, o.json);
  if (!o.json) std::cout << twobody::threshold_text(r);
}

void add_json_out(CLI::App* c, bool& as_json, std::string& out) {
  c->add_flag("--json", as_json, "Print the result as JSON on stdout");
  c->add_option("--out", out, "Also write the JSON result to this file (atomically)");
}

}  // namespace

namespace {
void register_contact(CLI::App& app) {
  CLI::App* contact = app.add_subcommand("contact", "The adhesive contact laws: curves, collisions, pull-off, thresholds");
  contact->require_subcommand(1);

  auto curve_o = std::make_shared<CurveOptions>();
  CLI::App* c = contact->add_subcommand("curve", "Normal force and contact radius vs overlap (approach, tension, break)");
  add_pair_options(*c, curve_o->pair);
  c->add_option("--min-overlap", curve_o->min_overlap, "Smallest overlap [m] (default -1.5 delta_C)");
  c->add_option("--max-overlap", curve_o->max_overlap, "Largest overlap [m] (default 4 delta_C)");
  c->add_option("--points", curve_o->points, "Samples per branch")->capture_default_str();
  c->add_option("--out", curve_o->out, "CSV file (default: stdout)");
  c->callback([curve_o] { run_curve(*curve_o); });

  auto col_o = std::make_shared<CollideOptions>();
  c = contact->add_subcommand("collide", "Head-on collision: restitution, sticking, duration, peak overlap");
  add_pair_options(*c, col_o->pair);
  c->add_option("--speed", col_o->speed, "Relative approach speed [m/s]")->required();
  add_json_out(c, col_o->json, col_o->out);
  c->callback([col_o] { run_collide(*col_o); });

  auto po_o = std::make_shared<PulloffOptions>();
  c = contact->add_subcommand("pulloff", "Displacement-controlled approach and separation: peak tension, break overlap");
  add_pair_options(*c, po_o->pair);
  c->add_option("--speed", po_o->speed, "Approach/separation speed [m/s] (default: quasi-static, dashpot force 1e-4 F_C)");
  c->add_option("--max-overlap", po_o->max_overlap, "Deepest overlap of the approach, in delta_C")->capture_default_str();
  c->add_option("--resolution", po_o->resolution, "Overlap increment per step, in delta_C")->capture_default_str();
  c->add_option("--curve", po_o->curve, "Write the recorded force-overlap path to this CSV file");
  add_json_out(c, po_o->json, po_o->out);
  c->callback([po_o] { run_pulloff(*po_o); });

  auto th_o = std::make_shared<ThresholdOptions>();
  c = contact->add_subcommand("threshold", "Ramp a sliding force / rolling torque / twisting moment to a fraction of its limit");
  add_pair_options(*c, th_o->pair);
  c->add_option("--mode", th_o->mode, "sliding, rolling or twisting")->capture_default_str();
  c->add_option("--fraction", th_o->fraction, "Final load as a fraction of the limit")->capture_default_str();
  add_json_out(c, th_o->json, th_o->out);
  c->callback([th_o] { run_threshold(*th_o); });
}
const Registration registration(50, "contact", register_contact);
}  // namespace

}  // namespace adem::cli
