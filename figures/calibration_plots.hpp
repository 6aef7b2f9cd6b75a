#pragma once
// The sensitivity of a packing to the unstated (E, e) (adem calibrate --sensitivity; docs/parameters.md): the seed
// statistics of a one-factor-at-a-time sweep as a table and a figure, φ and Z against E at the reference e and
// against e at the reference E, one line per case label. The gnuplot script beside its PNG names its data files
// relative to its own folder.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/calibration.hpp"

namespace adem::figures {

struct SensitivityFiles {
  std::string markdown;  // the table, as in sensitivity.md
  bool png = false;      // sensitivity.png drawn (false: gnuplot missing, the script kept)
};

// Writes dir/{sensitivity.csv, sensitivity.md, sensitivity_E.dat, sensitivity_e.dat, sensitivity.png}.
SensitivityFiles sensitivity(const std::vector<analysis::calibration::Point>& points, double reference_E,
                             double reference_e, const std::filesystem::path& dir);

}  // namespace adem::figures
