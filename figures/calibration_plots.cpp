#include "figures/calibration_plots.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <utility>

#include "dem/io/atomic_file.hpp"
#include "workflow/gnuplot.hpp"

namespace adem::figures {

namespace fs = std::filesystem;

SensitivityFiles sensitivity(const std::vector<analysis::calibration::Point>& points, double reference_E,
                             double reference_e, const fs::path& dir) {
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
      if (p.restitution == reference_e) series_E.emplace_back(p.youngs_modulus, buf);
      if (p.youngs_modulus == reference_E) series_e.emplace_back(p.restitution, buf);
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
     << "set key outside right\nset logscale x\nset xlabel 'E [Pa] (e = " << reference_e << ")'\n"
     << "set ylabel 'volume fraction phi'\n"
     << "plot for [i=0:n-1] '" << fE << "' index i using 1:2:3 with yerrorlines title word(labels, i+1)\n"
     << "set ylabel 'coordination number Z'\n"
     << "plot for [i=0:n-1] '" << fE << "' index i using 1:4:5 with yerrorlines title word(labels, i+1)\n"
     << "unset logscale x\nset xlabel 'e (E = " << reference_E << " Pa)'\nset ylabel 'volume fraction phi'\n"
     << "plot for [i=0:n-1] '" << fe << "' index i using 1:2:3 with yerrorlines title word(labels, i+1)\n"
     << "set ylabel 'coordination number Z'\n"
     << "plot for [i=0:n-1] '" << fe << "' index i using 1:4:5 with yerrorlines title word(labels, i+1)\n"
     << "unset multiplot\n";
  const bool png = workflow::run_gnuplot(dir / "sensitivity.png", gp.str());
  return {md.str(), png};
}

}  // namespace adem::figures
