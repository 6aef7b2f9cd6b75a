#pragma once
// Figures through gnuplot (a Debian package): a script is written next to the figure and run in that folder. The
// script names its data files relative to its folder and defaults `outfile` to the PNG's name, so `gnuplot NAME.gp`
// run there re-makes the figure (for restyling). When gnuplot is missing the script stays, and the caller is told.
#include <filesystem>
#include <map>
#include <string>

#include "analysis/forces.hpp"

namespace adem::workflow {

bool gnuplot_available();
// A tail fit's density (analysis::fit_density) as a gnuplot expression in x, NaN outside its range; an open range
// is drawn up to x = hi_open.
std::string gnuplot_fit_density(const analysis::GammaFit& g, double hi_open);
// Writes `script` to <png without extension>.gp and runs gnuplot on it in the PNG's folder; returns true if the
// PNG was made. The PNG is written to a temporary name given as `outfile` and renamed into place. `outputs` are
// other files the script writes (variable -> its file, e.g. svgfile -> NAME.svg): each defaults to its name in the
// script and is written through a temporary name in the same way.
bool run_gnuplot(const std::filesystem::path& png, const std::string& script,
                 const std::map<std::string, std::filesystem::path>& outputs = {});

}  // namespace adem::workflow
