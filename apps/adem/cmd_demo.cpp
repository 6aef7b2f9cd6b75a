// adem demo: the contact laws at the paper's case-a parameters (r_p = 1 µm, ω = 30 mJ/m², defaults for the
// unstated E, σ, e) — force–overlap curves, restitution vs impact speed, pull-off — as CSV, JSON and PNG.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/io/atomic_file.hpp"
#include "workflow/gnuplot.hpp"

namespace adem::cli {

namespace {

namespace fs = std::filesystem;

struct DemoOptions {
  PairOptions pair;
  std::string out = "results";
};

void run_demo(const DemoOptions& o) {
  twobody::PairSetup s = resolve(o.pair);
  const fs::path dir = o.out;
  const contact::PairConstants pc = twobody::pair_constants(s);

  // 1. Force–overlap curves, JKR and Hertz at the same E and R.
  std::ostringstream csv;
  csv.precision(10);
  csv << "model,branch,delta_over_delta_c,force_over_fc,a_over_a0\n";
  for (auto model : {contact::NormalModel::jkr, contact::NormalModel::hertz}) {
    twobody::PairSetup m = s;
    m.model = model;
    for (const auto& p : twobody::curve(m, -1.5 * pc.delta_C, 4.0 * pc.delta_C, 551))
      csv << contact::to_string(model) << ',' << p.branch << ',' << p.delta / pc.delta_C << ',' << p.force / pc.F_C
          << ',' << p.contact_radius / pc.a0 << "\n";
  }
  io::write_text_atomically(dir / "contact_curve.csv", csv.str());
  const bool curve_png = workflow::run_gnuplot(dir / "contact_curve.png", R"GP(set terminal pngcairo size 900,600 font ",12"
set output outfile
set datafile separator ","
set title "JKR and Hertz normal force vs overlap (r_p = 1 um, w = 30 mJ/m^2)"
set xlabel "overlap delta / delta_C"
set ylabel "normal force F_n / F_C  (positive = repulsive)"
set grid
set key top left
set xrange [-1.6:4.1]
set yrange [-1.2:4]
set arrow from -1,-5.0/9 to -1,0 nohead dt 2 lc rgb "gray40"
plot "contact_curve.csv" every ::1 using (strcol(1) eq "jkr" && strcol(2) eq "approach" ? $3 : 1/0):4 \
       with lines lw 2 lc rgb "#1f77b4" title "JKR approach (snap-in at delta = 0)", \
     "" every ::1 using (strcol(1) eq "jkr" && strcol(2) eq "retract" ? $3 : 1/0):4 with lines lw 2 dt 2 lc rgb "#d62728" \
       title "JKR retraction (break at -delta_C)", \
     "" every ::1 using (strcol(1) eq "hertz" ? $3 : 1/0):4 with lines lw 2 lc rgb "#2ca02c" title "Hertz", \
     -1 with lines lc rgb "gray60" dt 3 title "-F_C"
)GP");

  // 2. Restitution vs impact speed, sphere–sphere and sphere–plane, JKR and non-adhesive.
  std::ostringstream rcsv;
  rcsv.precision(8);
  rcsv << "speed_m_s,jkr_sphere,jkr_plane,hertz_sphere\n";
  double v_stick = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double v = 0.01 * std::pow(10.0, 3.0 * k / 40.0);  // 0.01 .. 10 m/s
    twobody::PairSetup plane = s;
    plane.plane = true;
    twobody::PairSetup hertz = s;
    hertz.model = contact::NormalModel::hertz;
    const auto a = twobody::collide(s, v), b = twobody::collide(plane, v), c = twobody::collide(hertz, v);
    if (a.stuck) v_stick = v;
    rcsv << v << ',' << a.restitution << ',' << b.restitution << ',' << c.restitution << "\n";
  }
  io::write_text_atomically(dir / "restitution.csv", rcsv.str());
  const bool rest_png = workflow::run_gnuplot(dir / "restitution.png", R"GP(set terminal pngcairo size 900,600 font ",12"
set output outfile
set datafile separator ","
set title "Restitution coefficient vs impact speed (r_p = 1 um, e = 0.5)"
set xlabel "relative impact speed [m/s]"
set ylabel "restitution coefficient"
set logscale x
set grid
set key top left
set yrange [-0.02:0.7]
plot "restitution.csv" every ::1 using 1:2 with linespoints lw 2 title "JKR sphere-sphere", \
     "" every ::1 using 1:3 with linespoints lw 2 title "JKR sphere-plane", \
     "" every ::1 using 1:4 with lines lw 2 dt 2 title "Hertz (non-adhesive)"
)GP");

  // 3. Pull-off.
  const auto po = twobody::pulloff(s);
  nlohmann::json j;
  j["setup"] = to_json(s);
  j["critical_force"] = pc.F_C;
  j["critical_overlap"] = pc.delta_C;
  j["peak_tension_over_fc"] = po.peak_tension_over_fc;
  j["break_overlap_over_delta_c"] = po.break_overlap_over_delta_c;
  j["snap_in_force_over_fc"] = po.snap_in_force_over_fc;
  j["largest_sticking_speed_sampled"] = v_stick;
  io::write_text_atomically(dir / "pulloff.json", j.dump(2) + "\n");

  std::printf("adem demo: contact laws at r_p = %.3g m, w = %.3g J/m^2, E = %.3g Pa, e = %.3g\n", s.sphere_i.radius,
              s.material.work_of_adhesion, s.material.youngs_modulus, s.material.restitution);
  std::printf("  F_C = %.4g N, a0 = %.4g m, delta_C = %.4g m\n", pc.F_C, pc.a0, pc.delta_C);
  std::printf("  pull-off: peak tension %.5f F_C, break at %.5f delta_C, snap-in %.5f F_C\n", po.peak_tension_over_fc,
              po.break_overlap_over_delta_c, po.snap_in_force_over_fc);
  std::printf("  sphere-sphere impacts stick up to ~%.3g m/s (undamped JKR: %.4g m/s)\n", v_stick,
              twobody::undamped_sticking_speed(pc));
  std::printf("  wrote %s/{contact_curve.csv,restitution.csv,pulloff.json}%s\n", dir.c_str(),
              curve_png && rest_png ? " and the PNG figures" : workflow::gnuplot_available() ? " (a figure failed: see the .gp scripts)" : " (gnuplot missing: .gp scripts only)");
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
