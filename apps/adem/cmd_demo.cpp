// adem demo: the contact laws at the paper's case-a parameters (r_p = 1 µm, ω = 30 mJ/m², defaults for the
// unstated E, σ, e) — force–overlap curves, restitution vs impact speed, pull-off — as CSV, JSON and PNG.
#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "figures/contact_demo.hpp"
#include "workflow/gnuplot.hpp"

namespace adem::cli {

namespace {

struct DemoOptions {
  PairOptions pair;
  std::string out = "results";
};

void run_demo(const DemoOptions& o) {
  const twobody::PairSetup s = resolve(o.pair);
  const figures::ContactDemo d = figures::contact_demo(s, o.out);
  const contact::PairConstants& pc = d.constants;
  std::printf("adem demo: contact laws at r_p = %.3g m, w = %.3g J/m^2, E = %.3g Pa, e = %.3g\n", s.sphere_i.radius,
              s.material.work_of_adhesion, s.material.youngs_modulus, s.material.restitution);
  std::printf("  F_C = %.4g N, a0 = %.4g m, delta_C = %.4g m\n", pc.F_C, pc.a0, pc.delta_C);
  std::printf("  pull-off: peak tension %.5f F_C, break at %.5f delta_C, snap-in %.5f F_C\n",
              d.pulloff.peak_tension_over_fc, d.pulloff.break_overlap_over_delta_c, d.pulloff.snap_in_force_over_fc);
  std::printf("  sphere-sphere impacts stick up to ~%.3g m/s (undamped JKR: %.4g m/s)\n", d.largest_sticking_speed,
              d.undamped_sticking_speed);
  std::printf("  wrote %s/{contact_curve.csv,restitution.csv,pulloff.json}%s\n", o.out.c_str(),
              d.figures_made                   ? " and the PNG figures"
              : workflow::gnuplot_available() ? " (a figure failed: see the .gp scripts)"
                                              : " (gnuplot missing: .gp scripts only)");
}

}  // namespace

namespace {
void register_demo(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* c = app.add_subcommand("demo", "Contact-law demo: curves, restitution vs speed, pull-off (CSV/JSON/PNG)");
  add_pair_options(*c, o->pair);
  c->add_option("--out", o->out, "Output directory")->capture_default_str();
  c->callback([o] { run_demo(*o); });
}
const Registration registration(90, "demo", register_demo);
}  // namespace

}  // namespace adem::cli
