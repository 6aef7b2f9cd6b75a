#include "figures/packing_plots.hpp"

#include <cmath>
#include <cstdio>

#include "analysis/paper.hpp"
#include "workflow/gnuplot.hpp"

namespace adem::figures {

namespace {

namespace fs = std::filesystem;
namespace an = adem::analysis;
namespace paper = adem::analysis::paper;

// A gnuplot file name in double quotes.
std::string q(const fs::path& p) {
  std::string s(1, '"');
  s += p.string();
  s += '"';
  return s;
}

std::string gp_header(const std::string& title, const std::string& xlabel, const std::string& ylabel) {
  return "set terminal pngcairo size 900,620 font \",12\"\nset output outfile\nset datafile separator \",\"\n"
         "set title \"" +
         title + "\" noenhanced\nset xlabel \"" + xlabel + "\"\nset ylabel \"" + ylabel +
         "\"\nset grid\nset key top right\nset samples 600\n";
}

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

std::vector<std::string> packing_plots(const an::PackingAnalysis& a, const fs::path& dir) {
  std::vector<std::string> made;
  const auto& c = a.coordination;
  // P(Z)
  {
    std::string s = gp_header(a.label + ": P(Z) of the slab particles, <Z> = " + num(std::round(c.mean * 1e3) / 1e3),
                              "coordination number Z", "P(Z)");
    s += "set style fill solid 0.45 border -1\nset boxwidth 0.7\nset xrange [-0.5:" +
         num(static_cast<double>(c.distribution.size()) + 0.5) + "]\nset yrange [0:*]\nset xtics 1\n";
    s += "plot " + q("pz.csv") + " every ::1 using 1:3 with boxes lc rgb \"#1f77b4\" title \"geometric Z\"";
    if (c.has_force_contacts)
      s += ", \"\" every ::1 using 1:6 with linespoints pt 7 lc rgb \"#2ca02c\" title \"force-bearing contacts\"";
    if (c.normal_fit.ok) {
      const auto& f = c.normal_fit;
      s += ", " + num(f.amplitude) + "*exp(-(x-" + num(f.mean) + ")**2/(2*" + num(f.variance) + "))/sqrt(2*pi*" +
           num(f.variance) +
           ") with lines lw 2 lc rgb \"#d62728\" title sprintf(\"normal fit: mean %.3f, variance %.3f\", " +
           num(f.mean) + ", " + num(f.variance) + ")";
    }
    s += "\n";
    if (workflow::run_gnuplot(dir / "pz.png", s)) made.push_back("pz.png");
  }
  // g(r)
  {
    const double rmax = a.rdf.r.empty() ? 5.0 : (a.rdf.r.back() + 0.5 * a.rdf.bin_width) / a.diameter;
    std::string s = gp_header(a.label + ": radial distribution function in the slab (dr = " +
                                  num(std::round(a.rdf.bin_width / a.diameter * 1e3) / 1e3) + " d)",
                              "r / d", "g(r)");
    s += "set xrange [0:" + num(rmax) + "]\nset yrange [0:*]\nset xtics 0.5\n";
    // Marks at the distances the paper discusses: contact d, √3 d (edge-sharing triangles), 2 d (chains).
    for (const double m : {1.0, std::sqrt(3.0), 2.0})
      s += "set arrow from " + num(m) + ",graph 0 to " + num(m) + ",graph 1 nohead dt 3 lc rgb \"gray50\"\n";
    s += "plot " + q("gr.csv") +
         " every ::1 using 2:3 with steps lw 2 lc rgb \"#1f77b4\" title \"g(r)\", "
         "1 with lines dt 2 lc rgb \"gray40\" title \"g = 1\"\n";
    if (workflow::run_gnuplot(dir / "gr.png", s)) made.push_back("gr.png");
  }
  if (!a.forces.available) return made;
  // Unsigned P(f), log-log with the tail fits.
  {
    std::string s = gp_header(a.label + ": unsigned contact forces (normalised by their means)", "f / <f>", "P(f)");
    s += "set logscale xy\nset format x \"10^{%L}\"\nset format y \"10^{%L}\"\nset key bottom left\n";
    std::string plot = "plot ";
    auto fit_curve = [&](const an::GammaFit& f, const std::string& title, const char* colour, const char* dash) {
      if (!f.ok) return;
      plot += ", " + workflow::gnuplot_fit_density(f, 1e300) + " with lines lw 2 dt " + dash + " lc rgb \"" + colour +
              "\" title \"" + title + "\"";
    };
    bool first = true;
    for (const auto* d : {&a.forces.normal, &a.forces.tangential}) {
      if (!d->available) continue;
      const bool normal = d == &a.forces.normal;
      const char* colour = normal ? "#1f77b4" : "#d62728";
      const std::string name = normal ? "normal" : "tangential";
      if (!first) plot += ", ";
      first = false;
      plot += q(("pf_" + name + "_log.csv")) + " every ::1 using 3:($5 > 0 ? $5 : 1/0) with points pt " +
              (normal ? "7" : "5") + " ps 0.8 lc rgb \"" + colour + "\" title \"" + name + "\"";
      const auto& t = d->fits;
      if (t.small.ok)
        fit_curve(t.small, name + ": f^{" + num(std::round(t.small.theta * 1e3) / 1e3) + "} (small f)", colour, "1");
      if (t.large.ok)
        fit_curve(t.large, name + ": exp(-" + num(std::round(t.large.rate * 1e3) / 1e3) + " f) (large f)", colour, "2");
    }
    s += plot + "\n";
    if (workflow::run_gnuplot(dir / "pf.png", s)) made.push_back("pf.png");
  }
  // Signed normal force.
  {
    std::string s = gp_header(a.label + ": signed normal force (positive = attractive), attractive fraction " +
                                  num(std::round(a.forces.attractive_fraction * 1e3) / 1e3),
                              "f_n / <|f_n|>", "P(f_n)");
    s += "set style fill solid 0.45 border -1\nset logscale y\n";
    s += "plot " + q("pf_signed_lin.csv") +
         " every ::1 using 3:($5 > 0 ? $5 : 1/0):($2-$1) with boxes lc rgb \"#9467bd\" title \"signed normal force\"\n";
    if (workflow::run_gnuplot(dir / "pf_signed.png", s)) made.push_back("pf_signed.png");
  }
  return made;
}

bool profile_plot(const an::PackingAnalysis& a, const fs::path& dir) {
  const an::ProfileAnalysis& p = a.profile;
  const double d = a.diameter;
  const std::string bins = num(std::round(p.profile.bin_width / d * 1e3) / 1e3);
  std::string s = gp_header(a.label + ": phi(z) and Z(z), bins of " + bins + " d", "z / d", "volume fraction phi(z)");
  s += "set terminal pngcairo size 1000,700 font \",12\"\nset key below maxcols 3\n"
       "set y2label \"coordination Z(z)\"\nset ytics nomirror\nset y2tics\nset yrange [0:*]\nset y2range [0:*]\nset "
       "xrange [0:" +
       num(p.profile.height / d) + "]\n";
  std::string plot =
      "plot \"profile.csv\" every ::1 using 2:6 with histeps lw 2 lc rgb \"black\" title \"phi(z)\", "
      "\"\" every ::1 using 2:($8 > 0 ? $7 : 1/0) axes x1y2 with points pt 7 ps 0.6 lc rgb \"gray50\" "
      "title \"Z(z) (centres in the bin)\"";
  const an::Plateau& pl = p.plateau;
  if (pl.found) {
    s += "set object 1 rect from " + num(pl.extent.lo / d) + ",graph 0 to " + num(pl.extent.hi / d) +
         ",graph 1 fc rgb \"#2ca02c\" fs transparent solid 0.15 noborder behind\n";
    plot += ", (x >= " + num(pl.extent.lo / d) + " && x <= " + num(pl.extent.hi / d) + ") ? " + num(pl.phi) +
            " : 1/0 with lines lw 3 lc rgb \"#2ca02c\" title sprintf(\"bulk plateau: phi = %.3f\", " + num(pl.phi) +
            ")";
  }
  // The slab bounds of the h readings: verticals, one colour and dash per reading (surface and equivalent
  // often nearly coincide).
  struct Style {
    an::Reading reading;
    const char* colour;
    const char* dash;
  };
  for (const Style& st : {Style{an::Reading::top, "#d62728", "2"}, Style{an::Reading::surface, "#ff7f0e", "3"},
                          Style{an::Reading::equivalent, "#9467bd", "4"}}) {
    const an::SlabReading& x = p.reading(st.reading);
    if (!x.available) continue;
    const std::string line = std::string("lw 2 dt ") + st.dash + " lc rgb \"" + st.colour + "\"";
    for (const double z : {x.slab.lo, x.slab.hi})
      s += "set arrow from " + num(z / d) + ",graph 0 to " + num(z / d) + ",graph 1 nohead " + line + "\n";
    plot += ", 1/0 with lines " + line + " title sprintf(\"" + an::to_string(st.reading) + " slab: phi = %.3f\", " +
            num(x.phi) + ")";
  }
  s += plot + "\n";
  return workflow::run_gnuplot(dir / "profile.png", s);
}

std::vector<std::string> ensemble_plots(const an::PhiFit& phi, const an::ZFit& z, const an::EnsembleOptions& eo,
                                        const fs::path& dir) {
  std::vector<std::string> made;
  {
    std::string s = gp_header("Volume fraction vs adhesion parameter", "Ad", "volume fraction phi");
    s += "set logscale x\nset format x \"10^{%L}\"\nset key bottom left\nset yrange [0:0.7]\n";
    s += "plot " + q("ensemble.csv") + " every ::1 using 2:3 with points pt 7 lc rgb \"#1f77b4\" title \"runs\"";
    if (phi.ok)
      s += ", (x >= " + num(eo.phi_range.lo) + " && x <= " + num(std::min(eo.phi_range.hi, 1e300)) + ") ? " +
           num(phi.phi_rcp) + " - " + num(phi.alpha) + "*x**" + num(phi.lambda) +
           " : 1/0 with lines lw 2 lc rgb \"#d62728\" title sprintf(\"fit: alpha = %.3f, lambda = %.3f\", " +
           num(phi.alpha) + ", " + num(phi.lambda) + ")";
    s += ", " + num(paper::phi_rcp) + " - " + num(paper::alpha) + "*x**" + num(paper::lambda) +
         " with lines dt 2 lc rgb \"gray40\" title \"paper: " + num(paper::alpha) + " Ad^{" + num(paper::lambda) + "}\"\n";
    if (workflow::run_gnuplot(dir / "ensemble_phi.png", s)) made.push_back("ensemble_phi.png");
  }
  {
    std::string s = gp_header("Coordination number vs adhesion parameter", "Ad", "coordination number Z");
    s += "set logscale x\nset format x \"10^{%L}\"\nset key bottom left\n";
    s += "plot " + q("ensemble.csv") + " every ::1 using 2:4 with points pt 7 lc rgb \"#1f77b4\" title \"runs\"";
    if (z.ok)
      s += ", (x >= " + num(std::max(eo.z_range.lo, 1e-300)) + ") ? " + num(z.a) + " - " + num(z.b) +
           "*log10(x) : 1/0 with lines lw 2 lc rgb \"#d62728\" title sprintf(\"fit: a = %.3f, b = %.3f\", " + num(z.a) +
           ", " + num(z.b) + ")";
    s += ", (x >= 1) ? " + num(paper::z_a) + " - " + num(paper::z_b) + "*log10(x) : 1/0 with lines dt 2 lc rgb "
         "\"gray40\" title \"paper: " + num(paper::z_a) + " - " + num(paper::z_b) + " log10 Ad\"\n";
    if (workflow::run_gnuplot(dir / "ensemble_z.png", s)) made.push_back("ensemble_z.png");
  }
  return made;
}

}  // namespace adem::figures
