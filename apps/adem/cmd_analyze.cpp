// adem analyze: structure, force networks and tail fits of packings (ours or other codes'), and the ensemble
// fits φ(Ad), Z(Ad) over several runs (analysis/study.hpp: read and analysed before anything is written;
// figures::write_study the outputs). docs/analysis.md documents every definition.
#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/readers.hpp"
#include "analysis/study.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "figures/analysis_outputs.hpp"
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

void run_analyze(const AnalyzeOptions& o) {
  // 1. Options, validated once.
  an::StudyOptions so;
  an::ReadOptions& ro = so.read;
  ro.format = an::parse_format("format", o.format);
  if (!o.box.empty()) ro.box = an::parse_box("box", o.box);
  if (!o.periodic.empty()) ro.periodic = an::parse_periodic("periodic", o.periodic);
  an::AnalysisOptions& ao = so.analysis;
  const auto [slo, shi] = an::parse_range("slab", o.slab);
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
  for (const auto& fr : o.fit_ranges) an::parse_fit_range("fit_range", fr, ao.forces);
  so.ensemble.phi_rcp = an::parse_phi_rcp("phi_rcp", o.phi_rcp);
  const auto [plo, phi_hi] = an::parse_range("phi_fit_range", o.phi_fit_range);
  const auto [zlo, zhi] = an::parse_range("z_fit_range", o.z_fit_range);
  so.ensemble.phi_range = {plo, phi_hi};
  so.ensemble.z_range = {zlo, zhi};

  // 2. Read and analyse everything (any error stops here, before any output), then write.
  const an::Study study = an::run_study(o.files, so);
  const fs::path dir = o.out;
  const json root = figures::write_study(study, dir, !o.no_plots);

  if (o.json) {
    std::cout << root.dump(2) << "\n";
    return;
  }
  std::cout << an::study_report(study);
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
