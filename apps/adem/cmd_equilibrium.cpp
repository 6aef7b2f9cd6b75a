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
#include <sstream>
#include <stdexcept>
#include <vector>

#include "adem_version.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "dem/io/atomic_file.hpp"
#include "equilibrium/diagram.hpp"
#include "equilibrium/dynamics.hpp"
#include "equilibrium/solver.hpp"
#include "figures/equilibrium_plots.hpp"

namespace adem::cli {

namespace {

using nlohmann::json;
namespace eq = adem::equilibrium;
namespace fs = std::filesystem;
constexpr double deg = contact::pi / 180.0;

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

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

std::string micron(double r) {
  std::ostringstream s;
  s << r * 1e6 << " µm";
  return s.str();
}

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
  const fs::path lines_csv = dir / "equilibrium_lines.csv";
  eq::write_lines_csv(d, lines_csv);
  eq::write_forces_csv(d, dir / "equilibrium_forces.csv");
  eq::write_h5(d, o, dir / "equilibrium.h5",
               {{"version", ADEM_VERSION}, {"git_revision", ADEM_GIT_REVISION},
                {"command", "adem equilibrium diagram"}});
  const std::string partner =
      o.setup.plane ? "sphere on a plane" : (o.radius_2 > 0.0 ? "sphere on a sphere" : "equal spheres");
  std::ostringstream t1, t2;
  std::ostringstream params;
  params << partner << ", ω = " << o.setup.material.work_of_adhesion * 1e3 << " mJ/m^2, μ_f = "
         << o.setup.material.friction << ", " << figures::rolling_yield_label(o.setup.material) << ", E = "
         << o.setup.material.youngs_modulus << " Pa, ν = " << o.setup.material.poisson_ratio << ", lever "
         << (o.lever == eq::Lever::radius ? "r_p" : "r_p - δ/2");
  t1 << "Two-particle equilibrium with the DEM's contact laws (below a line: equilibrium)\\n{/*0.85 " << params.str()
     << "}";
  t2 << "Two-particle equilibrium, the paper's front/rear-force view of the rolling limit\\n{/*0.85 " << params.str()
     << "}";
  const bool png1 = figures::equilibrium_figure(dir, "equilibrium_diagram", d, lines_csv, false, t1.str());
  const bool png2 = figures::equilibrium_figure(dir, "equilibrium_schematic", d, lines_csv, true, t2.str());
  const double t_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  json j;
  j["setup"] = to_json(o.setup);
  j["radii"] = o.radii;
  j["axis"] = eq::to_string(d.axis);
  j["lever"] = eq::to_string(d.lever);
  j["compute_time_s"] = t_compute;
  j["wall_time_s"] = t_total;
  j["max_rel_disagreement_nlopt_vs_closed_forms"] = d.max_rel_disagreement;
  for (const auto& rl : d.lines) {
    const eq::LineSummary ls = eq::summarize(rl);
    json r;
    r["radius"] = rl.radius;
    r["critical_force"] = rl.F_C;
    r["weight"] = rl.weight;
    r["sliding_force_at_90deg_over_fc"] = finite_or_null(ls.sliding_at_90_over_fc);
    r["rolling_force_at_90deg_over_fc"] = finite_or_null(ls.rolling_at_90_over_fc);
    r["pressure_force_at_90deg_over_fc"] = finite_or_null(ls.pressure_at_90_over_fc);
    r["hertz_max_angle_deg"] = ls.hertz_max_angle_deg;
    r["max_rel_disagreement_nlopt"] = rl.max_rel_disagreement;
    r["nlopt_fallbacks"] = rl.nlopt_fallbacks;
    j["lines"].push_back(r);
  }
  io::write_text_atomically(dir / "summary.json", j.dump(2) + "\n");

  std::printf("equilibrium diagram: %zu radii, axis %s, lever %s, %d forces x %d angles, %.3f s (%.3f s with files)\n",
              d.lines.size(), eq::to_string(d.axis), eq::to_string(d.lever), o.points, o.angles, t_compute, t_total);
  for (const auto& rl : d.lines) {
    const eq::LineSummary ls = eq::summarize(rl);
    std::printf("  r_p = %-8s F_C = %.4g N, weight = %.4g N | at 90 deg: sliding %.4g F_C, rolling %.4g F_C, "
                "pressure view %.4g F_C | Hertz line <= %.3g deg | NLopt vs closed forms %.2g\n",
                micron(rl.radius).c_str(), rl.F_C, rl.weight, ls.sliding_at_90_over_fc, ls.rolling_at_90_over_fc,
                ls.pressure_at_90_over_fc, ls.hertz_max_angle_deg, rl.max_rel_disagreement);
  }
  std::printf("  wrote %s/{equilibrium_lines.csv,equilibrium_forces.csv,equilibrium.h5,summary.json}\n",
              dir.c_str());
  if (png1 && png2)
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

bool parse_geometry(const std::string& name) {
  if (name == "rigid") return false;
  if (name == "compliant") return true;
  throw InputError("geometry", "must be one of rigid, compliant, got '" + name + "'");
}

void run_point(const PointCli& c) {
  const twobody::PairSetup s = resolve(c.pair);
  check::in_range("theta", c.theta, 0.0, 90.0);
  check::non_negative("force", c.force, "N");
  check::in_range("direction", c.direction, -90.0, 90.0);
  eq::Problem p = eq::make_problem(s, c.direction * deg, eq::parse_lever("lever", c.lever),
                                   eq::parse_rolling_model("rolling_model", c.rolling_model));
  p.compliant = parse_geometry(c.geometry);
  const double theta = c.theta * deg;
  const eq::PointAssessment a = eq::assess_point(p, theta, c.force);
  const eq::Loads& l = a.loads;
  const eq::Margins& m = a.margins;
  const double F_max = a.max_force;
  const eq::Limit binding = a.binding;
  json jmax = nullptr, jper = json::object();
  if (p.adhesive) {
    jmax = finite_or_null(F_max);
    jper["sliding"] = finite_or_null(a.max_force_sliding);
    jper["rolling"] = finite_or_null(a.max_force_rolling);
  }
  json j;
  j["setup"] = to_json(s);
  j["theta_deg"] = c.theta;
  j["force"] = c.force;
  j["direction_deg"] = c.direction;
  j["lever"] = eq::to_string(p.lever);
  j["rolling_model"] = eq::to_string(p.rolling_model);
  j["geometry"] = c.geometry;
  j["loaded_angle_deg"] = (l.psi - p.direction) / deg;
  j["critical_force"] = p.pc.F_C;
  j["normal_force"] = l.N;
  j["tangential_force"] = l.T;
  j["rolling_torque"] = l.M;
  j["contact_radius"] = l.a;
  j["lever_arm"] = l.l;
  j["holds"] = m.holds;
  j["closest_limit"] = eq::to_string(m.closest);
  j["margins"] = {{"sliding", finite_or_null(m.sliding)}, {"rolling", finite_or_null(m.rolling)},
                  {"pull_off", finite_or_null(m.pull_off)}};
  j["demand"] = {{"sliding", m.sliding_demand}, {"rolling", m.rolling_demand}, {"pull_off", m.pull_off_demand}};
  j["capacity"] = {{"sliding", m.sliding_capacity}, {"rolling", m.rolling_capacity}, {"pull_off", m.pull_off_capacity}};
  j["max_force"] = jmax;
  j["max_force_by_limit"] = jper;
  j["binding_limit_at_max_force"] = eq::to_string(binding);
  j["load_factor"] = std::isfinite(F_max) && c.force > 0.0 ? json(F_max / c.force) : json(nullptr);
  emit_json(j, c.out, c.json);
  if (c.json) return;

  auto pct = [](double v) {
    if (!std::isfinite(v)) return std::string(v < 0 ? "-inf (no capacity)" : "(off)");
    char b[32];
    std::snprintf(b, sizeof b, "%.2f %%", 100.0 * v);
    return std::string(b);
  };
  std::printf("theta = %g deg, F_ext = %.6g N", c.theta, c.force);
  if (p.adhesive) std::printf(" (%.4g F_C)", c.force / p.pc.F_C);
  std::printf(", direction %g deg from the vertical; %s, lever %s, rolling model %s, %s geometry\n", c.direction,
              contact::to_string(s.model), eq::to_string(p.lever), eq::to_string(p.rolling_model), c.geometry.c_str());
  if (p.compliant)
    std::printf("loaded configuration: theta' = %.6g deg (turned by the springs)\n", (l.psi - p.direction) / deg);
  std::printf("contact: F_ne = %.6g N (+ compressive), F_s = %.6g N, M_r = %.6g N m, a = %.6g m\n", l.N, l.T, l.M, l.a);
  std::printf("  %-9s %-14s %-14s %s\n", "limit", "demand", "capacity", "margin (1 - demand/capacity)");
  std::printf("  %-9s %-14.6g %-14.6g %s   [N]\n", "sliding", m.sliding_demand, m.sliding_capacity, pct(m.sliding).c_str());
  std::printf("  %-9s %-14.6g %-14.6g %s   [N m]\n", "rolling", m.rolling_demand, m.rolling_capacity, pct(m.rolling).c_str());
  std::printf("  %-9s %-14.6g %-14.6g %s   [N, tension]\n", "pull-off", m.pull_off_demand, m.pull_off_capacity,
              pct(m.pull_off).c_str());
  std::printf("%s: closest limit %s (margin %s)\n", m.holds ? "HOLDS" : "FAILS", eq::to_string(m.closest),
              pct(m.closest_margin).c_str());
  if (!p.adhesive && p.rolling_model == eq::RollingModel::dem)
    std::printf("(without adhesion the DEM's rolling resistance k_r = 4F_C(a/a0)^(3/2) vanishes; "
                "--rolling-model pressure gives the paper's Hertz view)\n");
  if (p.adhesive) {
    if (std::isfinite(F_max))
      std::printf("largest load at this angle: %.6g N (%s binds), %.4g x the applied load\n", F_max,
                  eq::to_string(binding), c.force > 0.0 ? F_max / c.force : std::nan(""));
    else
      std::printf("largest load at this angle: unlimited (no limit binds up to 1e8 F_C)\n");
  }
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
  const bool compliant = parse_geometry(c.geometry);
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

  int agree = 0;
  json summary = json::object();  // by mechanism name
  for (auto mech : mechs) {
    const eq::VerificationTally t = eq::tally(all, mech);
    agree += t.agree;
    json sm = {{"points", t.points}, {"held", t.held}, {"agree", t.agree}};
    if (t.flagged_failures > 0) {
      sm["onset_min"] = t.onset_min;
      sm["onset_max"] = t.onset_max;
    }
    summary[eq::to_string(mech)] = sm;
  }
  const fs::path dir = c.out;
  io::write_text_atomically(dir / "verification.csv", eq::verification_csv(all, s.sphere_i.radius));
  json j;
  j["setup"] = to_json(s);
  j["margin"] = c.margin;
  j["geometry"] = c.geometry;
  j["points"] = all.size();
  j["agree"] = agree;
  j["wall_time_s"] = wall;
  j["by_mechanism"] = summary;
  emit_json(j, (dir / "verification.json").string(), c.json);
  if (!c.json) {
    std::printf("%-8s %9s %14s %6s %8s %8s %12s\n", "line", "theta", "line F [N]", "x line", "expected", "DEM",
                "onset/line");
    for (const auto& v : all)
      std::printf("%-8s %9.3f %14.6g %6.2f %8s %8s %12s\n", eq::to_string(v.mechanism), v.theta / deg, v.line_force,
                  v.fraction, v.expect_hold ? "hold" : "fail", v.outcome.held ? "held" : "failed",
                  v.outcome.flagged ? std::to_string(v.outcome.flag_load / v.line_force).c_str() : "-");
    std::printf("%d of %zu points agree with the solver (%.2f s); table in %s/verification.csv\n", agree, all.size(),
                wall, dir.c_str());
    for (auto& [name, sm] : summary.items())
      std::printf("  %s: %d points, %d held, %d agree; onset of the law's flag at %+.3f%% .. %+.3f%% of the line\n",
                  name.c_str(), sm.value("points", 0), sm.value("held", 0), sm.value("agree", 0),
                  100.0 * sm.value("onset_min", 0.0), 100.0 * sm.value("onset_max", 0.0));
  }
  if (agree != static_cast<int>(all.size()))
    throw std::runtime_error(std::to_string(all.size() - static_cast<std::size_t>(agree)) + " of " +
                             std::to_string(all.size()) + " DEM runs disagree with the solver (see " +
                             (dir / "verification.csv").string() + ")");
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
