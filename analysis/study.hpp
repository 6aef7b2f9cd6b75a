#pragma once
// What `adem analyze` does with its inputs, as one function: every packing (ours or another code's) and run summary
// read and analysed, and the ensemble fits φ(Ad), Z(Ad) over those that carry an Ad (docs/analysis.md). Everything
// is read and analysed before anything is written, so that bad input leaves no partial output: run_study throws
// (InputError naming the file and the key) before its caller writes a byte.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "analysis/ensemble.hpp"
#include "analysis/readers.hpp"
#include "analysis/report.hpp"

namespace adem::analysis {

struct StudyOptions {
  ReadOptions read;
  AnalysisOptions analysis;
  EnsembleOptions ensemble;
};

struct StudyPacking {
  PackingAnalysis analysis;
  std::string dir_name;  // its output folder under the study's; "" for a single packing (outputs directly there)
};

struct Study {
  std::vector<StudyPacking> packings;
  std::vector<EnsembleRun> runs;  // every input with an Ad: the packings' (their chosen reading) and the summaries
  bool ensemble = false;          // two runs with an Ad, or a summary alone: the fits are made
  PhiFit phi_fit;
  ZFit z_fit;
  EnsembleOptions ensemble_options;
};

// files: packings (any reader format) and run summaries (summary.json), detected per file unless o.read.format
// names one. The options are assumed validated (the parse functions below and analysis::validate).
Study run_study(const std::vector<std::string>& files, const StudyOptions& o);

// Output folder names of the inputs: the file stem, or parent_stem for every file whose stem another input shares
// (run1/packing.h5, run2/packing.h5 → run1_packing, run2_packing), then numbered if still not unique.
std::vector<std::string> output_names(const std::vector<std::string>& files);

// The CSV tables of one packing, (file name, content), in the order analysis.json lists them.
std::vector<std::pair<std::string, std::string>> packing_tables(const PackingAnalysis& a);

// The "ensemble" object of analysis.json without its "outputs" (null without an ensemble).
nlohmann::json ensemble_json(const Study& s);

// The tables printed on the terminal: each packing's summary, then the ensemble's.
std::string study_report(const Study& s);

// Option text → values, InputError naming the key otherwise:
// "LO,HI" with finite LO < HI (HI may be "inf").
std::pair<double, double> parse_range(const std::string& key, const std::string& text);
// "small=LO,HI" or "large=LO,HI" (units of the mean force, LO ≥ 0) into the force options.
void parse_fit_range(const std::string& key, const std::string& text, ForceOptions& forces);
// φ_RCP of the ensemble fit: a number in (0, 1), or "free" (fitted: nullopt).
std::optional<double> parse_phi_rcp(const std::string& key, const std::string& text);

}  // namespace adem::analysis
