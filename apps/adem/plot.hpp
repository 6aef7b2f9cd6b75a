#pragma once
// Figures through gnuplot (a Debian package): a script is written next to the figure and run. When gnuplot
// is missing the script stays, and the caller is told, so the figure can be made later.
#include <filesystem>
#include <string>

namespace adem::cli {

bool gnuplot_available();
// Writes `script` to <png without extension>.gp and runs gnuplot on it; returns true if the PNG was made.
bool run_gnuplot(const std::filesystem::path& png, const std::string& script);
// The same with gnuplot started in the PNG's folder, so the script can name its data files relative to it and
// `gnuplot NAME.gp` run in that folder re-makes the figure (when the script defaults `outfile` to NAME.png).
bool run_gnuplot_in_folder(const std::filesystem::path& png, const std::string& script);

}  // namespace adem::cli
