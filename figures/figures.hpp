#pragma once
// The paper's figures and tables (docs/reproduction.md), each as data (CSV), a gnuplot script and its PNG, with the
// paper's numbers (analysis/paper.hpp) next to ours where the paper gives them.
//
// Each figure names the sweep plans it needs (validation/plans/*.toml); a plan runs once into OUT/runs/<plan>
// through the sweep runner (resumable: a rerun reuses finished cases), lowest Ad first, and the figures are computed
// from its packings with the analysis library. quick uses each plan's [quick] variant (fewer, smaller runs) into
// OUT/runs/<plan>-quick. min_ad leaves out the cases below that Ad: those figures are then partial, their notes and
// figures.json say which cases were left out, and the plans' summary tables (which stand for whole plans) are not
// written. The plans run under their profile (workflow/profile.hpp) unless Options::profile replaces it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace adem::figures {

struct FigureInfo {
  const char* name;
  const char* what;
};
// Every figure the paper has that adem makes, in the paper's order (and the φ(z) profiles).
std::vector<FigureInfo> list();

struct Options {
  std::string name;             // one of list(), or "all"
  std::filesystem::path out;    // the results folder: one subfolder per figure, runs/ for the depositions
  std::filesystem::path plans;  // the folder of the sweep plans
  bool quick = false;
  int jobs = 1;         // depositions run at once (>= 1)
  double min_ad = 0.0;  // cases with Ad below this are left out (0: none)
  std::string profile;  // "" = the plans' own (paper-profile.toml), "none" = the built-in defaults, else a file
  std::vector<std::string> sets;  // "key=value" set in every case over the plans' keys (and in Fig. 10's material)
};

// The profile every figure plan names, in the plans folder (docs/reproduction.md, "The profile").
inline constexpr const char* paper_profile_file = "paper-profile.toml";

// Makes the chosen figures, printing each one's progress and notes on stdout, and rewrites OUT/figures.json (the
// figures made now replace their entries, the others stay). Returns that index. Bad options: InputError; a plan's
// failed case: runtime_error naming its logs.
nlohmann::json make(const Options& o);

}  // namespace adem::figures
