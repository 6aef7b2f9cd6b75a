// adem calibrate: choose the parameters the paper does not state (E, e), and with a sweep over readings the reading
// too (one calibration per reading, the best chosen), from a sweep so that the deposition
// reproduces a target packing (default: the paper's Table 1 row 1, φ = 0.155, Z = 2.24), and with --verify
// predict the held-out rows of Table 1 and the cases of Table 3 at the calibrated (E, e) (docs/parameters.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <iostream>
#include <memory>

#include "adem_version.hpp"
#include "analysis/calibration.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/contact/material.hpp"
#include "dem/io/atomic_file.hpp"
#include "figures/calibration_plots.hpp"
#include "validation/held_out.hpp"
#include "workflow/profile.hpp"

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
  std::vector<std::string> readings;  // the discrete choices to calibrate over (empty: every reading of the sweep)
  std::vector<std::string> labels;    // a joint calibration over these cases (Table 3's targets)
  bool quiet = false;
  bool sensitivity = false;
  double reference_E = contact::Material{}.youngs_modulus;
  double reference_e = contact::Material{}.restitution;
};

// --sensitivity: the seed statistics of a one-factor-at-a-time sweep as a table (CSV, Markdown) and a figure:
// φ and Z against E at e = reference e, and against e at E = reference E, one line per case label.
void run_sensitivity(const CalibrateOptions& o) {
  if (o.out.empty()) throw InputError("out", "is required with --sensitivity (the table and figure folder)");
  check::positive("reference-youngs-modulus", o.reference_E, "Pa");
  check::in_range("reference-restitution", o.reference_e, 0.0, 1.0);
  const auto points = cal::aggregate(cal::read_sweep(o.sweep, o.label, o.fixed_E, o.fixed_e));
  const figures::SensitivityFiles f = figures::sensitivity(points, o.reference_E, o.reference_e, o.out);
  std::cout << f.markdown;
  std::printf("wrote %s/{sensitivity.csv,sensitivity.md,sensitivity_E.dat,sensitivity_e.dat,%s}\n", o.out.c_str(),
              f.png ? "sensitivity.png" : "sensitivity.gp (gnuplot missing: no PNG)");
}

void run_calibrate(const CalibrateOptions& o) {
  if (o.sweep.empty()) throw InputError("sweep", "is required (a sweep folder or its summary.json/summary.csv)");
  if (o.sensitivity) {
    run_sensitivity(o);
    return;
  }
  for (const auto& name : o.readings) workflow::reading(name, "readings");  // names adem knows
  if (!o.labels.empty() && !o.label.empty()) throw InputError("labels", "and --label exclude each other");
  const std::vector<cal::LabelTarget> targets = cal::paper_targets(o.labels, o.target);
  const auto samples = cal::read_sweep(o.sweep, o.label, o.fixed_E, o.fixed_e);
  const std::vector<cal::Choice> choices = cal::calibrate_choices(samples, targets, o.readings);
  const cal::Choice& best = choices.front();
  const cal::Surrogate& sur = best.surrogate;
  const cal::Result& r = best.result;
  // The verification's options and scenes checked before anything runs or is written; its runs are under the best
  // reading (its keys before --set).
  validation::HeldOutOptions ho;
  ho.plans = o.plans;
  ho.cases = o.cases;
  ho.seeds = o.seeds;
  ho.count = o.count;
  if (!best.reading.empty())
    for (const auto& [k, v] : workflow::reading(best.reading, "readings").keys) ho.sets.push_back(k + "=" + v);
  ho.sets.insert(ho.sets.end(), o.sets.begin(), o.sets.end());
  if (!o.out.empty()) ho.out = o.out;
  std::optional<validation::HeldOut> verify;
  if (o.verify) verify.emplace(ho, r, io::Provenance{ADEM_VERSION, ADEM_GIT_REVISION});

  nlohmann::json j = cal::calibration_json(o.sweep, o.label, o.target, sur, r);
  j["version"] = ADEM_VERSION;
  if (!best.reading.empty()) {
    j["reading"] = best.reading;
    j["choices"] = cal::choices_json(choices);
    std::cout << cal::choices_text(choices);
    std::printf("best reading %s\n", best.reading.c_str());
  }
  if (o.labels.empty()) {
    std::cout << cal::calibration_text(o.sweep, o.target, sur, r);
  } else {
    j["joint"] = cal::choices_json({best})[0]["cases"];
    std::cout << cal::joint_text(best);
  }

  if (o.verify) {
    std::cout << validation::held_out_header(o.count, o.seeds);
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : verify->run([](const validation::HeldOutRow& h) {
           std::cout << validation::held_out_line(h) << std::flush;
         }))
      rows.push_back(row.to_json());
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
  c->add_option("--labels", o->labels,
                "A joint calibration over these cases of the sweep (Table 3 labels, e.g. a,c), each against the paper's "
                "row")
      ->delimiter(',');
  c->add_option("--readings", o->readings,
                "Calibrate over only these readings of a sweep with [grid] reading (default: all it has; names: " +
                    workflow::reading_names() + ")")
      ->delimiter(',');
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
