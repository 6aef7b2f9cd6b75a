// adem analyze: structure, force networks and tail fits of packings (ours or other codes'), and the ensemble
// fits φ(Ad), Z(Ad) over several runs. Everything is read and analysed before anything is written, so bad input
// leaves no partial output. docs/analysis.md documents every definition.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "analysis/readers.hpp"
#include "analysis/report.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/input_file.hpp"
#include "figures/packing_plots.hpp"
#include "workflow/gnuplot.hpp"

namespace adem::cli {

namespace {

namespace fs = std::filesystem;
namespace an = adem::analysis;
using nlohmann::json;

struct AnalyzeOptions {
  std::vector<std::string> files;
  std::string out;
  std::string format = "auto";
  std::string box;
  std::string periodic;
  std::string slab = "0.3,0.8";
  double contact_tolerance = an::default_contact_tolerance;
  double dr = 0.0;
  double r_max = 0.0;
  std::vector<std::string> fit_ranges;
  double force_bin_width = 0.1;
  std::string phi_reading = "top";
  double profile_bin = an::default_profile_bin_d;
  double surface_grid = an::default_surface_grid_d;
  double plateau_start = an::default_plateau_start_d;
  double plateau_tolerance = an::default_plateau_tolerance;
  bool include_floor_forces = false;
  std::string phi_rcp = "0.64";
  std::string phi_fit_range = "0.01,20";
  std::string z_fit_range = "1,inf";
  bool json = false;
  bool no_plots = false;
};

// "LO,HI" with HI possibly "inf".
std::pair<double, double> parse_range(const std::string& key, const std::string& text) {
  const auto comma = text.find(',');
  auto num = [&](const std::string& t) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || std::isnan(v))
      throw InputError(key, "must be LO,HI (numbers, HI may be inf), got '" + text + "'");
    return v;
  };
  if (comma == std::string::npos) throw InputError(key, "must be LO,HI (HI may be inf), got '" + text + "'");
  const double lo = num(text.substr(0, comma)), hi = num(text.substr(comma + 1));
  if (!std::isfinite(lo) || !(hi > lo)) throw InputError(key, "must be LO,HI with finite LO < HI, got '" + text + "'");
  return {lo, hi};
}

struct PackingResult {
  an::PackingAnalysis analysis;
  std::string dir_name;  // "" for a single packing (outputs directly in DIR)
};

// Output sub-directory names: the file stem, or parent_stem for every file whose stem is shared by another
// input (run1/packing.h5, run2/packing.h5 → run1_packing, run2_packing), then numbered if still not unique.
std::vector<std::string> output_names(const std::vector<std::string>& files) {
  std::map<std::string, int> stems;
  for (const auto& f : files) ++stems[fs::path(f).stem().string()];
  std::vector<std::string> names;
  std::map<std::string, int> used;
  for (const auto& f : files) {
    const fs::path p(f);
    std::string base = p.stem().string();
    if (stems[base] > 1) {
      const std::string parent = fs::absolute(p).parent_path().filename().string();
      if (!parent.empty()) base = parent + "_" + base;
    }
    std::string name = base;
    for (int k = 2; used.count(name); ++k) name = base + "_" + std::to_string(k);
    used[name] = 1;
    names.push_back(name);
  }
  return names;
}

void run_analyze(const AnalyzeOptions& o) {
  // 1. Options, validated once.
  an::ReadOptions ro;
  ro.format = an::parse_format("format", o.format);
  if (!o.box.empty()) ro.box = an::parse_box("box", o.box);
  if (!o.periodic.empty()) ro.periodic = an::parse_periodic("periodic", o.periodic);
  an::AnalysisOptions ao;
  const auto [slo, shi] = parse_range("slab", o.slab);
  ao.slab_lo = slo;
  ao.slab_hi = shi;
  check::in_range("slab", slo, 0.0, 1.0);
  check::in_range("slab", shi, 0.0, 1.0);
  check::in_range("contact_tolerance", o.contact_tolerance, 0.0, 0.5);
  ao.contact_tolerance = o.contact_tolerance;
  if (o.dr != 0.0) check::in_range("dr", o.dr, 0.0, 1.0, true);
  if (o.r_max != 0.0) check::positive("r_max", o.r_max);
  ao.rdf_bin_width_d = o.dr;
  ao.rdf_r_max_d = o.r_max;
  ao.reading = an::parse_reading("phi_reading", o.phi_reading);
  ao.profile.bin_width_d = o.profile_bin;
  ao.profile.surface_grid_d = o.surface_grid;
  ao.profile.plateau_start_d = o.plateau_start;
  ao.profile.plateau_tolerance = o.plateau_tolerance;
  an::validate(ao.profile);
  check::positive("force_bin_width", o.force_bin_width);
  ao.forces.bin_width = o.force_bin_width;
  ao.forces.include_floor = o.include_floor_forces;
  for (const auto& fr : o.fit_ranges) {
    const auto eq = fr.find('=');
    const std::string kind = eq == std::string::npos ? "" : fr.substr(0, eq);
    if (kind != "small" && kind != "large")
      throw InputError("fit_range", "must be small=LO,HI or large=LO,HI (units of the mean force), got '" + fr + "'");
    const auto [lo, hi] = parse_range("fit_range", fr.substr(eq + 1));
    if (lo < 0.0) throw InputError("fit_range", "LO must be >= 0, got '" + fr + "'");
    (kind == "small" ? ao.forces.small : ao.forces.large) = an::FitRange{lo, hi};
  }
  an::EnsembleOptions eo;
  if (o.phi_rcp == "free") {
    eo.phi_rcp = std::nullopt;
  } else {
    char* end = nullptr;
    const double v = std::strtod(o.phi_rcp.c_str(), &end);
    if (end != o.phi_rcp.c_str() + o.phi_rcp.size())
      throw InputError("phi_rcp", "must be a number or 'free', got '" + o.phi_rcp + "'");
    check::in_range("phi_rcp", v, 0.0, 1.0, true, true);
    eo.phi_rcp = v;
  }
  const auto [plo, phi_hi] = parse_range("phi_fit_range", o.phi_fit_range);
  const auto [zlo, zhi] = parse_range("z_fit_range", o.z_fit_range);
  eo.phi_range = {plo, phi_hi};
  eo.z_range = {zlo, zhi};

  // 2. Read and analyse everything (any error stops here, before any output).
  std::vector<PackingResult> packings;
  std::vector<an::EnsembleRun> runs;
  const std::vector<std::string> names = output_names(o.files);
  for (std::size_t index = 0; index < o.files.size(); ++index) {
    const std::string& file = o.files[index];
    const fs::path path = file;
    io::require_file("", path, "a packing (or summary.json) file");
    const an::Format f = ro.format == an::Format::automatic ? an::detect_format(path) : ro.format;
    if (f == an::Format::summary) {
      runs.push_back(an::read_summary(path));
      continue;
    }
    an::ReadOptions r = ro;
    r.format = f;
    const an::LoadedPacking lp = an::read_packing(path, r);
    PackingResult pr;
    try {
      pr.analysis = an::analyze(lp.packing, ao);
    } catch (const InputError& e) {  // the options are valid: what failed is this packing's (--phi-reading bulk)
      throw InputError(e.key(), file + ": " + e.detail());
    }
    pr.analysis.label = file;
    pr.analysis.format = an::to_string(lp.format);
    pr.analysis.adhesion_parameter = lp.adhesion_parameter;
    pr.dir_name = names[index];
    if (lp.adhesion_parameter)
      runs.push_back(
          {pr.dir_name, *lp.adhesion_parameter, pr.analysis.volume_fraction, pr.analysis.coordination_number});
    packings.push_back(std::move(pr));
  }
  if (packings.size() == 1) packings[0].dir_name.clear();
  const bool ensemble = runs.size() >= 2 || (runs.size() == 1 && packings.empty());
  an::PhiFit phi_fit;
  an::ZFit z_fit;
  if (ensemble) {
    phi_fit = an::fit_volume_fraction(runs, eo);
    z_fit = an::fit_coordination(runs, eo);
  }

  // 3. Outputs.
  const fs::path dir = o.out;
  json root;
  root["format"] = "adem-analysis-1";
  root["packings"] = json::array();
  for (const auto& pr : packings) {
    const fs::path pdir = pr.dir_name.empty() ? dir : dir / pr.dir_name;
    const an::PackingAnalysis& a = pr.analysis;
    io::write_text_atomically(pdir / "pz.csv", an::pz_csv(a));
    io::write_text_atomically(pdir / "gr.csv", an::rdf_csv(a));
    io::write_text_atomically(pdir / "profile.csv", an::profile_csv(a));
    json files = {"pz.csv", "gr.csv", "profile.csv"};
    if (a.forces.available) {
      io::write_text_atomically(pdir / "pf_signed_lin.csv", an::histogram_csv(a.forces.signed_normal.linear));
      files.push_back("pf_signed_lin.csv");
      for (const auto* d : {&a.forces.normal, &a.forces.tangential}) {
        if (!d->available) continue;
        const std::string name = d == &a.forces.normal ? "normal" : "tangential";
        io::write_text_atomically(pdir / ("pf_" + name + "_lin.csv"), an::histogram_csv(d->linear));
        io::write_text_atomically(pdir / ("pf_" + name + "_log.csv"), an::histogram_csv(d->log));
        files.push_back("pf_" + name + "_lin.csv");
        files.push_back("pf_" + name + "_log.csv");
      }
    }
    if (!o.no_plots) {
      for (const auto& png : figures::packing_plots(a, pdir)) files.push_back(png);
      if (figures::profile_plot(a, pdir)) files.push_back("profile.png");
    }
    json j = an::to_json(a);
    j["output_directory"] = pdir.string();
    j["outputs"] = files;
    root["packings"].push_back(j);
  }
  if (ensemble) {
    json e;
    e["runs"] = json::array();
    for (const auto& r : runs)
      e["runs"].push_back({{"run", r.label},
                           {"adhesion_parameter", r.adhesion},
                           {"volume_fraction", r.volume_fraction},
                           {"coordination_number", r.coordination},
                           {"regime", an::to_string(an::regime(r.adhesion))}});
    e["phi_fit"] = an::to_json(phi_fit);
    e["phi_fit"]["ad_range"] = {eo.phi_range.lo,
                                std::isfinite(eo.phi_range.hi) ? json(eo.phi_range.hi) : json(nullptr)};
    e["z_fit"] = an::to_json(z_fit);
    e["z_fit"]["ad_range"] = {eo.z_range.lo, std::isfinite(eo.z_range.hi) ? json(eo.z_range.hi) : json(nullptr)};
    io::write_text_atomically(dir / "ensemble.csv", an::ensemble_csv(runs));
    json files = {"ensemble.csv"};
    if (!o.no_plots)
      for (const auto& png : figures::ensemble_plots(phi_fit, z_fit, eo, dir)) files.push_back(png);
    e["outputs"] = files;
    root["ensemble"] = e;
  } else {
    root["ensemble"] = nullptr;
  }
  io::write_text_atomically(dir / "analysis.json", root.dump(2) + "\n");

  if (o.json) {
    std::cout << root.dump(2) << "\n";
    return;
  }
  for (std::size_t k = 0; k < packings.size(); ++k) {
    if (k > 0) std::cout << "\n";
    std::cout << an::summary_table(packings[k].analysis);
  }
  if (ensemble) std::cout << (packings.empty() ? "" : "\n") << an::ensemble_table(runs, phi_fit, z_fit);
  std::cout << "wrote " << (dir / "analysis.json").string()
            << (o.no_plots                      ? " and the CSV tables"
                : workflow::gnuplot_available() ? ", CSV tables and PNG plots"
                                                : " and CSV tables (gnuplot missing: .gp scripts only)")
            << "\n";
}

void register_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* c = app.add_subcommand(
      "analyze",
      "Packing analysis: phi (four readings of the slab), phi(z) and Z(z) profiles, Z, P(Z), g(r), contact "
      "network, force distributions; ensemble fits phi(Ad), Z(Ad)");
  c->add_option(
       "files", o->files,
       "Packings (packing.h5, CSV, XYZ, LAMMPS dump custom) and/or run summaries (JSON); several files with Ad "
       "give the ensemble fits")
      ->required();
  c->add_option("--out", o->out, "Output directory (analysis.json, CSV tables, PNG plots)")->required();
  c->add_option("--format", o->format, "Input format: auto, h5, csv, xyz, lammps or summary")->capture_default_str();
  c->add_option("--box", o->box, "Box lengths LX,LY [m] (CSV/XYZ without a box header; overrides the file's box)");
  c->add_option("--periodic", o->periodic, "Periodic directions: xy, x, y or none (default: from the file, else xy)");
  c->add_option("--slab", o->slab, "Slab LO,HI as fractions of the packing height h")->capture_default_str();
  c->add_option("--phi-reading", o->phi_reading,
                "Which reading of the slab phi is THE phi (table, volume_fraction, ensemble fit): top, surface, "
                "equivalent or bulk")
      ->capture_default_str();
  c->add_option("--profile-bin", o->profile_bin,
                "Bin width of the phi(z), Z(z) profiles in mean diameters, in (0, 1]; also the bulk plateau's step")
      ->capture_default_str();
  c->add_option("--surface-grid", o->surface_grid, "Spacing of the surface height map in mean diameters, in (0, 1]")
      ->capture_default_str();
  c->add_option("--plateau-start", o->plateau_start,
                "Bottom z_a of the bulk plateau in mean diameters (the floor zone below it is excluded)")
      ->capture_default_str();
  c->add_option("--plateau-tolerance", o->plateau_tolerance,
                "Relative tolerance of the bulk plateau: its top 1-d window holds at least (1 - tol) of its phi")
      ->capture_default_str();
  c->add_option("--contact-tolerance", o->contact_tolerance,
                "epsilon: contact when |x_i - x_j| < (r_i + r_j)(1 + epsilon); 0 = strict")
      ->capture_default_str();
  c->add_option("--dr", o->dr, "g(r) bin width in mean diameters (default: 0.05 if phi < 0.4, else 0.02)");
  c->add_option("--r-max", o->r_max, "g(r) range in mean diameters (default: min(5, L/2d))");
  c->add_option("--fit-range", o->fit_ranges,
                "Force-fit range in units of the mean force: small=LO,HI and/or large=LO,HI (HI may be inf); "
                "default: the lower third (0, Q(1/3)] and the upper third [Q(2/3), inf); repeat for both")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  c->add_option("--force-bin-width", o->force_bin_width, "Linear force-histogram bin width (units of the mean)")
      ->capture_default_str();
  c->add_flag("--include-floor-forces", o->include_floor_forces,
              "Include particle-floor contacts in the force statistics");
  c->add_option("--phi-rcp", o->phi_rcp, "phi_RCP of the ensemble fit: a number or 'free'")->capture_default_str();
  c->add_option("--phi-fit-range", o->phi_fit_range, "Ad range LO,HI of the phi(Ad) fit")->capture_default_str();
  c->add_option("--z-fit-range", o->z_fit_range, "Ad range LO,HI of the Z(Ad) fit")->capture_default_str();
  c->add_flag("--json", o->json, "Print analysis.json on stdout instead of the table");
  c->add_flag("--no-plots", o->no_plots, "Skip the gnuplot figures");
  c->callback([o] { run_analyze(*o); });
}
const Registration registration(20, "analyze", register_analyze);

}  // namespace

}  // namespace adem::cli
