#include "figures/contact_demo.hpp"

#include <sstream>

#include "dem/io/atomic_file.hpp"
#include "dem/twobody/report.hpp"
#include "workflow/gnuplot.hpp"

namespace adem::figures {

namespace {

constexpr const char* curve_script = R"GP(set terminal pngcairo size 900,600 font ",12"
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
)GP";

constexpr const char* restitution_script = R"GP(set terminal pngcairo size 900,600 font ",12"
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
)GP";

}  // namespace

ContactDemo contact_demo(const twobody::PairSetup& s, const std::filesystem::path& dir) {
  ContactDemo d;
  d.constants = twobody::pair_constants(s);
  const contact::PairConstants& pc = d.constants;

  // 1. Force–overlap curves, JKR and Hertz at the same E and R, in units of δ_C, F_C, a0.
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
  const bool curve_png = workflow::run_gnuplot(dir / "contact_curve.png", curve_script);

  // 2. Restitution against impact speed, 0.01–10 m/s (sphere–sphere and sphere–plane JKR, Hertz sphere–sphere).
  const auto rows = twobody::restitution_sweep(s, 0.01, 10.0, 41);
  d.largest_sticking_speed = twobody::largest_sticking_speed(rows);
  d.undamped_sticking_speed = twobody::undamped_sticking_speed(pc);
  io::write_text_atomically(dir / "restitution.csv", twobody::restitution_csv(rows));
  const bool rest_png = workflow::run_gnuplot(dir / "restitution.png", restitution_script);
  d.figures_made = curve_png && rest_png;

  // 3. Pull-off.
  d.pulloff = twobody::pulloff(s);
  nlohmann::json j;
  j["setup"] = twobody::to_json(s);
  j["critical_force"] = pc.F_C;
  j["critical_overlap"] = pc.delta_C;
  j["peak_tension_over_fc"] = d.pulloff.peak_tension_over_fc;
  j["break_overlap_over_delta_c"] = d.pulloff.break_overlap_over_delta_c;
  j["snap_in_force_over_fc"] = d.pulloff.snap_in_force_over_fc;
  j["largest_sticking_speed_sampled"] = d.largest_sticking_speed;
  io::write_text_atomically(dir / "pulloff.json", j.dump(2) + "\n");
  return d;
}

}  // namespace adem::figures
