#pragma once
// What adem analyze writes (docs/analysis.md, "Outputs"): the tables, the plots (packing_plots.hpp) and analysis.json
// of a study (analysis/study.hpp), after the study has read and analysed every input.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/study.hpp"

namespace adem::figures {

// The outputs of adem analyze for a study, each file atomically: per packing its CSV tables and (plots) its plots
// in dir or dir/NAME, the ensemble's table and plots in dir, and dir/analysis.json, which it returns (every
// packing's analysis with its folder and outputs, the ensemble or null; docs/analysis.md, "Outputs").
nlohmann::json write_study(const analysis::Study& s, const std::filesystem::path& dir, bool plots);

}  // namespace adem::figures
