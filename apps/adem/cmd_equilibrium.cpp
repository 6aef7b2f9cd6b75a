// adem equilibrium: two-particle mechanical equilibrium (paper §3.4, docs/equilibrium.md).
//   diagram  the equilibrium lines θ_max(F) for several radii: CSV + HDF5 data, PNG + SVG figures
//   point    one configuration (θ, F_ext): holds or not, the closest limit, the margins, the largest load
//   verify   two-particle DEM runs 10 % inside/outside the sliding and rolling lines (hold/fail table)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>
#include <stdexcept>
#include <vector>

#include "adem_version.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "dem/io/atomic_file.hpp"
#include "equilibrium/diagram.hpp"
#include "equilibrium/dynamics.hpp"
#include "equilibrium/report.hpp"
#include "equilibrium/solver.hpp"
#include "figures/equilibrium_plots.hpp"

namespace adem::cli {

namespace {

namespace eq = adem::equilibrium;
namespace fs = std::filesystem;
constexpr double deg = contact::pi / 180.0;

// ---------------------------------------------------------------------------------------------------------------
// diagram

struct DiagramCli {
  PairOptions pair;
  std::vector<double> radii{1e-6, 10e-6, 50e-6};
  std::string axis = "fc";
  std::string lever = "radius";
  double force_min = 0.0, force_max = 0.0;
  int points = 361;
  int angles = 91;
  std::string out;
  CLI::App* cmd = nullptr;
};

void run_diagram(const DiagramCli& c) {
  if (c.cmd->count("--radius") > 0) throw InputError("radius", "the diagram takes its sizes from --radii");
  if (c.out.empty()) throw InputError("out", "an output directory is required");
  const auto t0 = std::chrono::steady_clock::now();
  eq::DiagramOptions o;
  o.setup = resolve(c.pair);
  o.radii = c.radii;
  o.radius_2 = c.cmd->count("--radius-2") > 0 ? c.pair.setup.sphere_j.radius : 0.0;
  o.axis = eq::parse_axis("axis", c.axis);
  o.lever = eq::parse_lever("lever", c.lever);
  o.force_min = c.force_min;
  o.force_max = c.force_max;
  o.points = c.points;
  o.angles = c.angles;
  eq::validate(o);  // everything is checked before any file is written
  const eq::Diagram d = eq::compute_diagram(o);
  const double t_compute = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const fs::path dir = c.out;
  const bool figures_made = figures::write_equilibrium_diagram(
      dir, d, o,
      {{"version", ADEM_VERSION}, {"git_revision", ADEM_GIT_REVISION}, {"command", "adem equilibrium diagram"}});
  const double t_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::write_text_atomically(dir / "summary.json", eq::diagram_json(d, o, t_compute, t_total).dump(2) + "\n");
  std::cout << eq::diagram_text(d, o, t_compute, t_total);
  std::printf("  wrote %s/{equilibrium_lines.csv,equilibrium_forces.csv,equilibrium.h5,summary.json}\n",
              dir.c_str());
  if (figures_made)
    std::printf("  figures %s/{equilibrium_diagram,equilibrium_schematic}.{png,svg}\n", dir.c_str());
  else
    std::printf("  gnuplot not available or failed: the scripts %s/*.gp are left for later\n", dir.c_str());
}

// ---------------------------------------------------------------------------------------------------------------
// point

struct PointCli {
  PairOptions pair;
  double theta = std::nan("");
  double force = std::nan("");
  double direction = 0.0;
  std::string lever = "radius";
  std::string rolling_model = "dem";
  std::string geometry = "rigid";
  bool json = false;
  std::string out;
};

void run_point(const PointCli& c) {
  const twobody::PairSetup s = resolve(c.pair);
  check::in_range("theta", c.theta, 0.0, 90.0);
  check::non_negative("force", c.force, "N");
  check::in_range("direction", c.direction, -90.0, 90.0);
  eq::Problem p = eq::make_problem(s, c.direction * deg, eq::parse_lever("lever", c.lever),
                                   eq::parse_rolling_model("rolling_model", c.rolling_model));
  p.compliant = eq::parse_compliant_geometry("geometry", c.geometry);
  const eq::PointQuery q{c.theta, c.force, c.direction};
  const eq::PointAssessment a = eq::assess_point(p, c.theta * deg, c.force);
  emit_json(eq::point_json(s, p, q, a), c.out, c.json);
  if (!c.json) std::cout << eq::point_text(s, p, q, a);
}

// ---------------------------------------------------------------------------------------------------------------
// verify

struct VerifyCli {
  PairOptions pair;
  int angles = 20;
  double margin = 0.1;
  std::string mechanism = "both";
  std::string geometry = "rigid";
  double min_angle = std::nan("");
  bool json = false;
  std::string out;
};

void run_verify(const VerifyCli& c) {
  const twobody::PairSetup s = resolve(c.pair);
  if (!contact::adhesive(s.model, s.material))
    throw InputError("model", "verify needs the jkr model with work of adhesion > 0");
  check::in_range("margin", c.margin, 0.0, 1.0, true, true);
  if (c.angles < 2 || c.angles > 1000) throw InputError("angles", "must be in [2, 1000], got " + std::to_string(c.angles));
  std::vector<eq::Mechanism> mechs;
  if (c.mechanism == "both" || c.mechanism == "sliding") mechs.push_back(eq::Mechanism::sliding);
  if (c.mechanism == "both" || c.mechanism == "rolling") mechs.push_back(eq::Mechanism::rolling);
  if (mechs.empty()) throw InputError("mechanism", "must be one of sliding, rolling, both, got '" + c.mechanism + "'");
  if (c.out.empty()) throw InputError("out", "an output directory is required");
  const bool compliant = eq::parse_compliant_geometry("geometry", c.geometry);
  if (!std::isnan(c.min_angle)) check::in_range("min_angle", c.min_angle, 0.0, 90.0, true, true);
  std::vector<std::vector<double>> angles;
  for (auto m : mechs) angles.push_back(eq::verification_angles(s, m, c.angles, c.min_angle * deg));

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<eq::VerificationPoint> all;
  for (std::size_t k = 0; k < mechs.size(); ++k) {
    const auto pts = eq::verify_line(s, mechs[k], angles[k], c.margin, compliant);
    all.insert(all.end(), pts.begin(), pts.end());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const eq::VerificationReport r = eq::report_verification(std::move(all), mechs, wall);
  const fs::path dir = c.out;
  const fs::path table = dir / "verification.csv";
  io::write_text_atomically(table, eq::verification_csv(r.points, s.sphere_i.radius));
  emit_json(eq::verification_json(s, r, c.margin, compliant), (dir / "verification.json").string(), c.json);
  if (!c.json) std::cout << eq::verification_text(r, table.string());
  if (r.agree != static_cast<int>(r.points.size()))
    throw std::runtime_error(std::to_string(r.points.size() - static_cast<std::size_t>(r.agree)) + " of " +
                             std::to_string(r.points.size()) + " DEM runs disagree with the solver (see " +
                             table.string() + ")");
}

// ---------------------------------------------------------------------------------------------------------------

void register_equilibrium(CLI::App& app) {
  CLI::App* eqc =
      app.add_subcommand("equilibrium", "Two-particle mechanical equilibrium: diagram, single point, DEM check");
  eqc->require_subcommand(1);

  auto d = std::make_shared<DiagramCli>();
  CLI::App* c = eqc->add_subcommand("diagram", "Equilibrium lines theta_max(F) (sliding, rolling, Hertz) for several radii");
  d->cmd = c;
  add_pair_options(*c, d->pair);
  c->add_option("--radii", d->radii, "Particle radii r_p [m], comma separated")->delimiter(',')->capture_default_str();
  c->add_option("--axis", d->axis, "Force axis: newton (N), fc (F/F_C), weight (F/(m g))")->capture_default_str();
  c->add_option("--lever", d->lever,
                "Lever of the tangential force: radius (r_p, paper) or contact-point (r_p - delta/2, DEM)")
      ->capture_default_str();
  c->add_option("--force-min", d->force_min, "Smallest force on the axis, in axis units (default 1e-3 F_C)");
  c->add_option("--force-max", d->force_max, "Largest force on the axis, in axis units (default 1e3 F_C)");
  c->add_option("--points", d->points, "Samples of the force axis")->capture_default_str();
  c->add_option("--angles", d->angles, "Samples of theta in [0, 90] deg for the F_max(theta) table")->capture_default_str();
  c->add_option("--out", d->out, "Output directory")->required();
  c->callback([d] { run_diagram(*d); });

  auto p = std::make_shared<PointCli>();
  c = eqc->add_subcommand("point", "Does p1 hold at contact angle theta under F_ext? Closest limit and margins");
  add_pair_options(*c, p->pair);
  c->add_option("--theta", p->theta, "Contact angle theta [deg] (contact plane vs horizontal), 0..90")->required();
  c->add_option("--force", p->force, "External force F_ext on p1 [N]")->required();
  c->add_option("--direction", p->direction, "Direction of F_ext from the downward vertical [deg], + towards down-slope")
      ->capture_default_str();
  c->add_option("--lever", p->lever, "radius (r_p) or contact-point (r_p - delta/2)")->capture_default_str();
  c->add_option("--rolling-model", p->rolling_model, "dem (k_r xi_crit) or pressure (front/rear forces)")
      ->capture_default_str();
  c->add_option("--geometry", p->geometry, "rigid (balance at theta) or compliant (at theta turned by the springs)")
      ->capture_default_str();
  c->add_flag("--json", p->json, "Print the result as JSON on stdout");
  c->add_option("--out", p->out, "Also write the JSON result to this file (atomically)");
  c->callback([p] { run_point(*p); });

  auto v = std::make_shared<VerifyCli>();
  c = eqc->add_subcommand("verify", "DEM runs 10 % inside and outside the sliding and rolling lines: hold or fail?");
  add_pair_options(*c, v->pair);
  c->add_option("--angles", v->angles, "Angles per line")->capture_default_str();
  c->add_option("--margin", v->margin, "Relative distance from the line (0.1 = 10 %)")->capture_default_str();
  c->add_option("--mechanism", v->mechanism, "sliding, rolling or both")->capture_default_str();
  c->add_option("--geometry", v->geometry, "Solver lines for the rigid or the compliant configuration")
      ->capture_default_str();
  c->add_option("--min-angle", v->min_angle, "Smallest angle [deg] (default: 5 deg rolling, the 4 F_C point sliding)");
  c->add_flag("--json", v->json, "Print the summary as JSON on stdout");
  c->add_option("--out", v->out, "Output directory (verification.csv, verification.json)")->required();
  c->callback([v] { run_verify(*v); });
}
const Registration registration(60, "equilibrium", register_equilibrium);

}  // namespace

}  // namespace adem::cli
