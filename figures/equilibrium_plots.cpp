#include "figures/equilibrium_plots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "workflow/gnuplot.hpp"

namespace adem::figures {

namespace {

namespace eq = adem::equilibrium;
namespace fs = std::filesystem;

const char* axis_title(eq::Axis a) {
  switch (a) {
    case eq::Axis::newton: return "external force F_{ext} (N)";
    case eq::Axis::weight: return "external force F_{ext} / (m_p g)  (particle weights)";
    case eq::Axis::fc: break;
  }
  return "external force F_{ext} / F_C   (F_C = 1.5 π ω R, pull-off force)";
}

// Groups radii whose line is the same (to 1e-9) so that coinciding lines get one legend entry.
std::vector<std::vector<std::size_t>> groups(const eq::Diagram& d, std::vector<double> eq::RadiusLines::*line) {
  std::vector<std::vector<std::size_t>> g;
  for (std::size_t i = 0; i < d.lines.size(); ++i) {
    bool placed = false;
    for (auto& grp : g) {
      const auto& a = d.lines[grp.front()].*line;
      const auto& b = d.lines[i].*line;
      bool same = true;
      for (std::size_t k = 0; k < a.size() && same; ++k) same = std::abs(a[k] - b[k]) <= 1e-9 * std::max(1.0, a[k]);
      if (same) {
        grp.push_back(i);
        placed = true;
        break;
      }
    }
    if (!placed) g.push_back({i});
  }
  return g;
}

std::string radii_label(const eq::Diagram& d, const std::vector<std::size_t>& grp) {
  std::ostringstream s;
  s << "r_p = ";
  for (std::size_t k = 0; k < grp.size(); ++k) s << (k ? ", " : "") << d.lines[grp[k]].radius * 1e6;
  s << " µm";
  return s.str();
}

const char* colour(std::size_t i) {
  static const char* c[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#ff7f0e", "#8c564b"};
  return c[i % 6];
}

// Column (1-based) of a line in equilibrium_lines.csv: 1 = force axis, then 7 columns per radius.
int column(std::size_t radius_index, int offset) { return 2 + 7 * static_cast<int>(radius_index) + offset; }
enum Col { c_force_n = 0, c_sliding, c_rolling, c_pressure, c_hertz, c_region, c_region_pressure };

std::string plot_script(const eq::Diagram& d, const fs::path& csv, bool schematic,
                        const std::string& title) {
  std::size_t shade = 0;  // the largest radius is shaded
  for (std::size_t i = 0; i < d.lines.size(); ++i)
    if (d.lines[i].radius > d.lines[shade].radius) shade = i;
  std::ostringstream s;
  s << "set terminal pngcairo size 1000,720 enhanced font \"Sans,12\"\n"
    << "set output outfile\n"
    << "set datafile separator \",\"\n"
    << "set title \"" << title << "\"\n"
    << "set xlabel \"" << axis_title(d.axis) << "\"\n"
    << "set ylabel \"contact angle θ (degrees; contact plane vs horizontal)\"\n"
    << "set logscale x\nset format x \"10^{%T}\"\n"
    << "set xrange [" << d.force_axis.front() << ":" << d.force_axis.back() << "]\n"
    << "set yrange [0:95]\nset ytics 0,15,90\nset mytics 3\n"
    << "set grid xtics ytics mxtics lc rgb \"#dddddd\"\n"
    << "set key inside right top box opaque font \",10.5\" spacing 1.1 width -2 samplen 3\n";
  std::vector<std::string> items;
  std::string f = "'";  // the CSV beside the script, which runs in its folder
  f += csv.filename().string();
  f += '\'';
  auto add = [&](const std::string& what) { items.push_back(what); };
  const int region = schematic ? c_region_pressure : c_region;
  add(f + " every ::1 using 1:" + std::to_string(column(shade, region)) +
      " with filledcurves x1 fs solid 0.35 noborder lc rgb \"#9ecae1\" title \"equilibrium region, " +
      radii_label(d, {shade}) + "\"");
  // Sliding: one line per group of coinciding radii (in F/F_C the sliding line is universal).
  for (const auto& g : groups(d, &eq::RadiusLines::theta_sliding)) {
    const std::string lc = g.size() == d.lines.size() ? "black" : colour(g.front());
    add(f + " every ::1 using 1:" + std::to_string(column(g.front(), c_sliding)) + " with lines lw 2.5 dt 1 lc rgb \"" +
        lc + "\" title \"se. sliding, " + radii_label(d, g) + "\"");
  }
  auto member = schematic ? &eq::RadiusLines::theta_pressure : &eq::RadiusLines::theta_rolling;
  const int col = schematic ? c_pressure : c_rolling;
  const std::string name = schematic ? "re. rolling, rear force ≥ -F_C" : "re. rolling, k_r ξ_{crit}";
  const char* dts[] = {"(8,5)", "(18,6)", "(16,4,3,4)", "(8,3,2,3)", "(4,4)", "(24,4)"};
  for (const auto& g : groups(d, member)) {
    const std::string lc = g.size() == d.lines.size() ? "#444444" : colour(g.front());
    add(f + " every ::1 using 1:" + std::to_string(column(g.front(), col)) + " with lines lw 2.5 dt " +
        dts[g.front() % 6] + " lc rgb \"" + lc + "\" title \"" + name + ", " + radii_label(d, g) + "\"");
  }
  for (const auto& g : groups(d, &eq::RadiusLines::theta_hertz)) {
    add(f + " every ::1 using 1:" + std::to_string(column(g.front(), c_hertz)) +
        " with lines lw 2 dt (2,3) lc rgb \"" + colour(g.front()) + "\" title \"Hertz, rear force ≥ 0, " +
        radii_label(d, g) + "\"");
  }
  s << "plot ";
  for (std::size_t k = 0; k < items.size(); ++k) s << (k ? ", \\\n     " : "") << items[k];
  s << "\n";
  s << "set terminal svg size 1000,720 enhanced font \"Sans,12\" background rgb \"white\"\n"
    << "set output svgfile\n"
    << "replot\nunset output\n";
  return s.str();
}

}  // namespace

std::string rolling_yield_label(const contact::Material& m) {
  std::ostringstream os;
  if (m.critical_rolling_length > 0.0)
    os << "ξ_{crit} = " << m.critical_rolling_length * 1e9 << " nm, one length for every size";
  else
    os << "θ_{crit} = " << m.critical_rolling_angle << " (ξ_{crit} = θ_{crit} R)";
  return os.str();
}

bool equilibrium_figure(const fs::path& dir, const std::string& stem, const eq::Diagram& d, const fs::path& csv, bool schematic,
            const std::string& title) {
  const fs::path png = dir / (stem + ".png"), svg = dir / (stem + ".svg");
  return workflow::run_gnuplot(png, plot_script(d, csv, schematic, title), {{"svgfile", svg}});
}


bool write_equilibrium_diagram(const fs::path& dir, const eq::Diagram& d, const eq::DiagramOptions& o,
                               const std::vector<std::pair<std::string, std::string>>& attributes) {
  const fs::path lines_csv = dir / "equilibrium_lines.csv";
  eq::write_lines_csv(d, lines_csv);
  eq::write_forces_csv(d, dir / "equilibrium_forces.csv");
  eq::write_h5(d, o, dir / "equilibrium.h5", attributes);
  const std::string partner =
      o.setup.plane ? "sphere on a plane" : (o.radius_2 > 0.0 ? "sphere on a sphere" : "equal spheres");
  std::ostringstream params;
  params << partner << ", ω = " << o.setup.material.work_of_adhesion * 1e3 << " mJ/m^2, μ_f = "
         << o.setup.material.friction << ", " << rolling_yield_label(o.setup.material) << ", E = "
         << o.setup.material.youngs_modulus << " Pa, ν = " << o.setup.material.poisson_ratio << ", lever "
         << (o.lever == eq::Lever::radius ? "r_p" : "r_p - δ/2");
  const std::string t1 =
      "Two-particle equilibrium with the DEM's contact laws (below a line: equilibrium)\\n{/*0.85 " + params.str() + "}";
  const std::string t2 =
      "Two-particle equilibrium, the paper's front/rear-force view of the rolling limit\\n{/*0.85 " + params.str() + "}";
  const bool png1 = equilibrium_figure(dir, "equilibrium_diagram", d, lines_csv, false, t1);
  const bool png2 = equilibrium_figure(dir, "equilibrium_schematic", d, lines_csv, true, t2);
  return png1 && png2;
}

}  // namespace adem::figures
