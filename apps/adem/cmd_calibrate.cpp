// adem calibrate: choose the parameters the paper does not state (E, e) from a sweep so that the deposition
// reproduces a target packing (default: the paper's Table 1 row 1, φ = 0.155, Z = 2.24), and with --verify
// predict the held-out rows of Table 1 and the cases of Table 3 at the calibrated (E, e) (docs/parameters.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "adem_version.hpp"
#include "analysis/calibration.hpp"
#include "analysis/paper.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/contact/material.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/scene/packing_file.hpp"
#include "dem/scene/deposition.hpp"
#include "workflow/sweep.hpp"
#include "workflow/run_summary.hpp"
#include "workflow/gnuplot.hpp"

namespace adem::cli {

namespace {

namespace fs = std::filesystem;
namespace cal = analysis::calibration;

struct CalibrateOptions {
  std::string sweep;
  std::string label;
  double fixed_E = 0.0;
  double fixed_e = -1.0;
  cal::Target target;
  std::string out;
  bool verify = false;
  std::string plans = default_plans_dir();
  std::vector<std::int64_t> seeds{1, 2};
  std::vector<std::string> cases;  // --verify: the labels to run (empty: all seven)
  std::int64_t count = 1000;
  std::vector<std::string> sets;
  bool quiet = false;
  bool sensitivity = false;
  double reference_E = contact::Material{}.youngs_modulus;
  double reference_e = contact::Material{}.restitution;
};

// The paper's packings held out from the calibration (Liu, Li & Chen, Table 1 with N = 1000 and L = 20 r_p, and
// Table 3), with the paper's φ and Z. Table 1's rows 1, 3, 5 are Table 3's a, b, c (same r_p, U0, ω and numbers).
// Table 3 gives Ad only: the scenes (r_p, ω, U0 from Ad) are those of validation/plans/table3.toml, the plan
// `adem figure table3` runs, so the held-out comparison and the reproduced Table 3 are the same packings.
// The paper's Table 3 (analysis/paper.hpp); a, b, c are also Table 1's rows 1, 3 and 5.
using PaperCase = analysis::paper::Table3Row;
const auto& paper_cases = analysis::paper::table3;
std::string source_of(const PaperCase& pc) {
  const std::string l = pc.label;
  if (l == "a") return "Table 1 row 1 = Table 3 a";
  if (l == "b") return "Table 1 row 3 = Table 3 b";
  if (l == "c") return "Table 1 row 5 = Table 3 c";
  return "Table 3 " + l;
}

// The plan's case of this label (its first seed), checked to be built for the paper's Ad.
const workflow::SweepCase& plan_case(const workflow::SweepPlan& plan, const fs::path& file, const PaperCase& pc) {
  for (const auto& c : plan.cases)
    if (c.label == pc.label) {
      if (!c.adhesion_target || std::abs(*c.adhesion_target / pc.ad - 1.0) > 1e-9)
        throw InputError("plans", file.string() + ": case " + pc.label + " is not built for Ad = " +
                                      std::to_string(pc.ad) + " (adhesion_parameter)");
      return c;
    }
  throw InputError("plans", file.string() + " has no case " + pc.label);
}

// The plan's scene of the case (its keys in the plan's order, the seed aside), then the --set overrides, then the
// calibrated (E, e), N and the seed.
scene::SceneConfig case_config(const CalibrateOptions& o, const workflow::SweepCase& pcase, const cal::Result& r,
                               std::int64_t seed) {
  scene::SceneConfig cfg;
  for (const auto& [key, value] : pcase.overrides)
    if (key != "run.seed") scene::apply_override(cfg, key + "=" + value);
  for (const auto& s : o.sets) scene::apply_override(cfg, s);
  cfg.material.youngs_modulus = r.youngs_modulus;
  cfg.material.restitution = r.restitution;
  cfg.deposition.count = o.count;
  cfg.run.seed = seed;
  scene::resolve(cfg);
  return cfg;
}

nlohmann::json surrogate_json(const cal::Surrogate& s) {
  return {{"basis", "1, u, e, u^2, u e, e^2 with u = log10(E/Pa)"},
          {"volume_fraction", s.phi},
          {"coordination_number", s.Z},
          {"volume_fraction_rms_residual", s.phi_rms},
          {"coordination_rms_residual", s.Z_rms},
          {"runs", s.samples},
          {"distinct_points", s.distinct_points},
          {"youngs_modulus_range", {std::pow(10.0, s.u_min), std::pow(10.0, s.u_max)}},
          {"restitution_range", {s.e_min, s.e_max}}};
}

// --sensitivity: the seed statistics of a one-factor-at-a-time sweep as a table (CSV, Markdown) and a figure:
// φ and Z against E at e = reference e, and against e at E = reference E, one line per case label.
void run_sensitivity(const CalibrateOptions& o) {
  if (o.out.empty()) throw InputError("out", "is required with --sensitivity (the table and figure folder)");
  check::positive("reference-youngs-modulus", o.reference_E, "Pa");
  check::in_range("reference-restitution", o.reference_e, 0.0, 1.0);
  const auto points = cal::aggregate(cal::read_sweep(o.sweep, o.label, o.fixed_E, o.fixed_e));
  std::vector<std::string> labels;
  for (const auto& p : points)
    if (std::find(labels.begin(), labels.end(), p.label) == labels.end()) labels.push_back(p.label);
  std::ostringstream csv, md, dE, de;
  csv << "label,youngs_modulus,restitution,runs,volume_fraction,volume_fraction_sd,coordination_number,"
         "coordination_number_sd\n";
  md << "| case | E [Pa] | e | runs | phi (mean +- sd) | Z (mean +- sd) |\n|---|---|---|---|---|---|\n";
  char buf[256];
  for (const auto& p : points) {
    std::snprintf(buf, sizeof buf, "%s,%.6g,%.6g,%zu,%.6g,%.6g,%.6g,%.6g\n", p.label.c_str(), p.youngs_modulus,
                  p.restitution, p.runs, p.phi_mean, p.phi_sd, p.Z_mean, p.Z_sd);
    csv << buf;
    std::snprintf(buf, sizeof buf, "| %s | %.3g | %.2f | %zu | %.4f +- %.4f | %.3f +- %.3f |\n", p.label.c_str(),
                  p.youngs_modulus, p.restitution, p.runs, p.phi_mean, p.phi_sd, p.Z_mean, p.Z_sd);
    md << buf;
  }
  // gnuplot data: one block per label (two blank lines between blocks), x, φ, sd, Z, sd, each block in
  // ascending x (the reference point of a series comes first in a plan's order; the lines must not zigzag).
  for (const auto& l : labels) {
    std::vector<std::pair<double, std::string>> series_E, series_e;
    for (const auto& p : points) {
      if (p.label != l) continue;
      std::snprintf(buf, sizeof buf, " %.6g %.6g %.6g %.6g\n", p.phi_mean, p.phi_sd, p.Z_mean, p.Z_sd);
      if (p.restitution == o.reference_e) series_E.emplace_back(p.youngs_modulus, buf);
      if (p.youngs_modulus == o.reference_E) series_e.emplace_back(p.restitution, buf);
    }
    auto block = [&](std::ostringstream& out, std::vector<std::pair<double, std::string>>& series) {
      std::sort(series.begin(), series.end());
      out << "# " << l << "\n";
      for (const auto& [x, rest] : series) {
        std::snprintf(buf, sizeof buf, "%.6g", x);
        out << buf << rest;
      }
      out << "\n\n";
    };
    block(dE, series_E);
    block(de, series_e);
  }
  const fs::path dir = o.out;
  fs::create_directories(dir);
  io::write_text_atomically(dir / "sensitivity.csv", csv.str());
  io::write_text_atomically(dir / "sensitivity.md", md.str());
  io::write_text_atomically(dir / "sensitivity_E.dat", dE.str());
  io::write_text_atomically(dir / "sensitivity_e.dat", de.str());
  std::string words;  // gnuplot titles, one word per label ("all" for rows without one)
  for (const auto& l : labels) words += (words.empty() ? "" : " ") + (l.empty() ? std::string("all") : l);
  std::ostringstream gp;
  const std::string fE = "sensitivity_E.dat", fe = "sensitivity_e.dat";  // beside the script
  gp << "set terminal pngcairo size 1200,900 font ',11'\nset output outfile\n"
     << "labels = '" << words << "'\nn = words(labels)\nset multiplot layout 2,2\nset grid\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n"
     << "set key outside right\nset logscale x\nset xlabel 'E [Pa] (e = " << o.reference_e << ")'\n"
     << "set ylabel 'volume fraction phi'\n"
     << "plot for [i=0:n-1] '" << fE << "' index i using 1:2:3 with yerrorlines title word(labels, i+1)\n"
     << "set ylabel 'coordination number Z'\n"
     << "plot for [i=0:n-1] '" << fE << "' index i using 1:4:5 with yerrorlines title word(labels, i+1)\n"
     << "unset logscale x\nset xlabel 'e (E = " << o.reference_E << " Pa)'\nset ylabel 'volume fraction phi'\n"
     << "plot for [i=0:n-1] '" << fe << "' index i using 1:2:3 with yerrorlines title word(labels, i+1)\n"
     << "set ylabel 'coordination number Z'\n"
     << "plot for [i=0:n-1] '" << fe << "' index i using 1:4:5 with yerrorlines title word(labels, i+1)\n"
     << "unset multiplot\n";
  const bool png = workflow::run_gnuplot(dir / "sensitivity.png", gp.str());
  std::cout << md.str();
  std::printf("wrote %s/{sensitivity.csv,sensitivity.md,sensitivity_E.dat,sensitivity_e.dat,%s}\n", o.out.c_str(),
              png ? "sensitivity.png" : "sensitivity.gp (gnuplot missing: no PNG)");
}

void run_calibrate(const CalibrateOptions& o) {
  if (o.sweep.empty()) throw InputError("sweep", "is required (a sweep folder or its summary.json/summary.csv)");
  if (o.sensitivity) {
    run_sensitivity(o);
    return;
  }
  if (o.count < 1) throw InputError("count", "must be >= 1, got " + std::to_string(o.count));
  if (o.seeds.empty()) throw InputError("seeds", "needs at least one seed");
  for (auto s : o.seeds)
    if (s < 0) throw InputError("seeds", "must be >= 0, got " + std::to_string(s));
  const auto samples = cal::read_sweep(o.sweep, o.label, o.fixed_E, o.fixed_e);
  const cal::Surrogate sur = cal::fit(samples);
  const cal::Result r = cal::calibrate(sur, o.target);
  // Load and validate the verification scenes before anything runs or is written.
  workflow::SweepPlan table3;
  const fs::path table3_file = fs::path(o.plans) / "table3.toml";
  if (o.verify) {
    if (!fs::exists(table3_file)) throw InputError("plans", "no plan " + table3_file.string());
    table3 = workflow::load_plan(table3_file);
    for (const auto& l : o.cases)
      if (std::none_of(std::begin(paper_cases), std::end(paper_cases), [&](const PaperCase& pc) { return l == pc.label; }))
        throw InputError("cases", "unknown case '" + l + "' (one of a, b, c, d, e, f, g)");
    for (const auto& pc : paper_cases) (void)case_config(o, plan_case(table3, table3_file, pc), r, o.seeds.front());
  }
  auto chosen = [&](const PaperCase& pc) {
    return o.cases.empty() || std::find(o.cases.begin(), o.cases.end(), pc.label) != o.cases.end();
  };

  nlohmann::json j;
  j["version"] = ADEM_VERSION;
  j["sweep"] = o.sweep;
  j["label"] = o.label;
  j["target"] = {{"volume_fraction", o.target.volume_fraction},
                 {"coordination_number", o.target.coordination},
                 {"volume_fraction_scale", o.target.phi_scale},
                 {"coordination_scale", o.target.Z_scale}};
  j["surrogate"] = surrogate_json(sur);
  j["calibrated"] = {{"youngs_modulus", r.youngs_modulus},
                     {"restitution", r.restitution},
                     {"predicted_volume_fraction", r.volume_fraction},
                     {"predicted_coordination_number", r.coordination},
                     {"misfit", r.misfit},
                     {"on_boundary", r.on_boundary},
                     {"starts", r.starts},
                     {"nlopt_status", r.nlopt_status}};
  std::printf("sweep        %s: %zu runs, %zu distinct (E, e); E in [%.3g, %.3g] Pa, e in [%.3g, %.3g]\n",
              o.sweep.c_str(), sur.samples, sur.distinct_points, std::pow(10.0, sur.u_min), std::pow(10.0, sur.u_max),
              sur.e_min, sur.e_max);
  std::printf("surrogate    quadratic in (log10 E, e); RMS residual phi %.4f, Z %.4f (includes the seed scatter)\n",
              sur.phi_rms, sur.Z_rms);
  std::printf("target       phi = %.4f (scale %.3g), Z = %.4f (scale %.3g)\n", o.target.volume_fraction,
              o.target.phi_scale, o.target.coordination, o.target.Z_scale);
  std::printf("calibrated   E = %.4g Pa, e = %.4f -> phi = %.4f, Z = %.4f, misfit chi2 = %.4g%s\n", r.youngs_modulus,
              r.restitution, r.volume_fraction, r.coordination, r.misfit,
              r.on_boundary ? " (on the sweep's boundary: the target may lie outside its range)" : "");

  if (o.verify) {
    std::printf("verify       depositions at the calibrated (E, e), N = %lld, seeds", static_cast<long long>(o.count));
    for (auto s : o.seeds) std::printf(" %lld", static_cast<long long>(s));
    std::printf(" (Table 1's N = 4000 rows are not run: they repeat rows 1, 3, 5 at L = 40 r_p)\n");
    std::printf("  %-5s %-27s %8s %6s %6s | %7s %7s %7s | %6s %6s %6s | %7s\n", "case", "source", "Ad", "r_p um",
                "U0", "phi", "paper", "diff", "Z", "paper", "diff", "wall s");
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& pc : paper_cases) {
      if (!chosen(pc)) continue;
      const workflow::SweepCase& pcase = plan_case(table3, table3_file, pc);
      double phi_sum = 0.0, z_sum = 0.0, wall_sum = 0.0;
      nlohmann::json runs = nlohmann::json::array();
      double U0 = 0.0, radius = 0.0, omega = 0.0;
      for (auto seed : o.seeds) {
        const scene::SceneConfig cfg = case_config(o, pcase, r, seed);
        U0 = cfg.deposition.velocity;
        radius = cfg.particle.radius;
        omega = cfg.material.work_of_adhesion;
        scene::Deposition dep(cfg);
        const auto t0 = std::chrono::steady_clock::now();
        const bool converged = dep.run({}, {});
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        nlohmann::json s = workflow::run_summary(dep, wall, {ADEM_VERSION, ADEM_GIT_REVISION});
        if (!o.out.empty()) {
          const fs::path dir = fs::path(o.out) / "verify" / (std::string(pc.label) + "-seed" + std::to_string(seed));
          fs::create_directories(dir);
          io::write_text_atomically(dir / "case.toml", scene::to_toml(cfg));
          scene::write_packing(dir / "packing.h5", dep, {ADEM_VERSION, ADEM_GIT_REVISION});
          io::write_text_atomically(dir / "summary.json", s.dump(2) + "\n");
        }
        const double phi = s.value("volume_fraction", 0.0), z = s.value("coordination_number", 0.0);
        phi_sum += phi;
        z_sum += z;
        wall_sum += wall;
        runs.push_back({{"seed", seed}, {"volume_fraction", phi}, {"coordination_number", z}, {"converged", converged},
                        {"wall_time_s", wall}});
      }
      const double n = static_cast<double>(o.seeds.size());
      const double phi = phi_sum / n, z = z_sum / n;
      std::printf("  %-5s %-27s %8.3g %6.3g %6.3f | %7.4f %7.3f %+7.4f | %6.3f %6.2f %+6.3f | %7.1f\n", pc.label,
                  source_of(pc).c_str(), pc.ad, radius * 1e6, U0, phi, pc.volume_fraction, phi - pc.volume_fraction, z, pc.coordination,
                  z - pc.coordination, wall_sum);
      std::fflush(stdout);
      rows.push_back({{"case", pc.label},
                      {"source", source_of(pc)},
                      {"in_calibration", std::string(pc.label) == "a"},
                      {"particle_radius", radius},
                      {"work_of_adhesion", omega},
                      {"adhesion_parameter", pc.ad},
                      {"velocity", U0},
                      {"volume_fraction", phi},
                      {"coordination_number", z},
                      {"paper_volume_fraction", pc.volume_fraction},
                      {"paper_coordination_number", pc.coordination},
                      {"runs", runs}});
    }
    j["verify"] = {{"count", o.count}, {"seeds", o.seeds}, {"cases", rows}};
  }
  if (!o.out.empty()) {
    fs::create_directories(o.out);
    io::write_text_atomically(fs::path(o.out) / "calibration.json", j.dump(2) + "\n");
    if (!o.quiet) std::printf("wrote %s/calibration.json\n", o.out.c_str());
  }
}

void register_calibrate(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* c = app.add_subcommand(
      "calibrate", "Choose E and e from a sweep to reproduce a target packing (NLopt on a quadratic surrogate)");
  c->add_option("--sweep", o->sweep, "Sweep folder (its summary.json or summary.csv) or one of those files");
  c->add_option("--label", o->label, "Use only the sweep rows with this case label");
  c->add_option("--youngs-modulus", o->fixed_E, "E [Pa] of every row when the sweep has no such column");
  c->add_option("--restitution", o->fixed_e, "e of every row when the sweep has no such column");
  c->add_option("--phi", o->target.volume_fraction, "Target volume fraction (default: Table 1 row 1, 0.155)");
  c->add_option("--z", o->target.coordination, "Target coordination number (default: Table 1 row 1, 2.24)");
  c->add_option("--phi-scale", o->target.phi_scale, "Misfit scale of phi (default 0.01)");
  c->add_option("--z-scale", o->target.Z_scale, "Misfit scale of Z (default 0.1)");
  c->add_option("--out", o->out, "Output folder: calibration.json (and verify/<case>-seed<k>/ with --verify)");
  c->add_flag("--verify", o->verify, "Deposit the held-out paper cases (Tables 1 and 3) at the calibrated (E, e)");
  c->add_option("--seeds", o->seeds, "Seeds of the verification runs (default 1 2)")->delimiter(',');
  c->add_option("--cases", o->cases, "--verify: only these cases (default a b c d e f g; f, g take hours)")
      ->delimiter(',');
  c->add_option("--count", o->count, "N of the verification runs (default 1000)");
  c->add_option("--set", o->sets, "Scene key override for the verification runs (repeatable)");
  c->add_option("--plans", o->plans,
                "Folder of the sweep plans: --verify runs table3.toml's scenes (default: the source tree's "
                "validation/plans)");
  c->add_flag("--quiet", o->quiet, "Less output");
  c->add_flag("--sensitivity", o->sensitivity,
              "Instead of calibrating: tabulate and plot phi, Z of a one-factor-at-a-time sweep over E and e");
  c->add_option("--reference-youngs-modulus", o->reference_E, "--sensitivity: E of the e series (default 1e8)");
  c->add_option("--reference-restitution", o->reference_e, "--sensitivity: e of the E series (default 0.5)");
  c->callback([o] { run_calibrate(*o); });
}

const Registration registration(65, "calibrate", register_calibrate);

}  // namespace

}  // namespace adem::cli
