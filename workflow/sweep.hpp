#pragma once
// Parameter studies: a sweep plan (TOML) expands into independent deposition cases, one folder each, and the
// finished cases merge into one summary table. The plan format (validation/plans/*.toml, docs/sweeps.md):
//
//   [plan]  name, description, seeds = [1, 2, 3]        every case runs once per seed (run.seed)
//           stream_below_ad = 1                         cases with Ad below it release as a stream (unless they set
//                                                       deposition.mode themselves): [[regime]] below_ad = 1,
//                                                       "deposition.mode" = "stream"
//           profile = "paper-profile.toml"              the profile (workflow/profile.hpp) beside the plan: its keys
//                                                       under every case's
//   [[regime]] below_ad = X, scene keys                 set in every case with Ad below X that does not set them
//                                                       itself (several regimes: in order)
//   [base]  scene keys for every case                   dotted names as in `adem deposit --set`
//   [[case]] label = "a", key overrides, and optionally adhesion_parameter = Ad: the release speed then follows
//            from Ad = ω / (2 ρ_p U0² R), R = r_p / 2 (docs/physics.md):  U0 = sqrt(ω / (2 ρ_p R Ad))
//            box_in_radii = k (in [base], a case or [quick]): the box side L = k r_p of each case
//   [grid]  key = [values, ...]                         cartesian product applied to every case; reading = ["name",
//                                                       ...] is a discrete axis of named readings (profile.hpp)
//   [quick] seeds, base, grid                           the reduced variant (--quick): its seeds replace the
//            plan's, its base keys are added after [base], its grid axes replace or extend [grid]
//
// Expansion order (and hence the case index): case, then grid, then seed. The grid keys vary in the alphabetical
// order of their names (TOML tables are unordered; toml++ keeps them sorted), the first slowest.
// Every case's scene is resolved and validated at expansion, so a bad plan fails before anything runs.
// Running the cases is the CLI's job (apps/adem/cmd_sweep.cpp: local processes, MPI ranks, job arrays).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dem/scene/config.hpp"
#include "workflow/profile.hpp"

namespace adem::workflow {

// The protocol of the paper's figures by regime (docs/reproduction.md, "The protocol"): a stream release below
// paper_stream_below_ad, the sequential one above; below paper_adaptive_below_ad (the random-close corner) the
// adaptive time step up to paper_max_step_ratio·dt0 and the pair list patched by sleep and wake (docs/deposition.md,
// "Integration", "Neighbours"; where they pay: docs/benchmarks.md, "The adaptive step above the corner", "Patching
// the pair list"). The figure plans (validation/plans/phi-u-omega.toml, table3.toml) carry it as [plan]
// stream_below_ad and a [[regime]] (tests/workflow/test_protocol.cpp holds them to these values); the validation
// cases that compare with the paper apply it with apply_paper_protocol.
inline constexpr double paper_stream_below_ad = 0.3;
inline constexpr double paper_adaptive_below_ad = 0.01;
inline constexpr double paper_max_step_ratio = 8.0;

// The protocol above applied to an unresolved scene by its Ad (the release mode, the step ratio and the list patches
// set).
void apply_paper_protocol(scene::SceneConfig& cfg);

// A regime of the plan: keys for the cases below an Ad ([[regime]]; [plan] stream_below_ad is one).
struct SweepRegime {
  std::string where;  // "plan.stream_below_ad" or "regime[k]" (error messages)
  double below_ad = 0.0;
  std::vector<std::pair<std::string, std::string>> overrides;  // key, TOML value
};

struct SweepCase {
  int index = 0;
  std::string label;
  std::int64_t seed = 1;
  std::optional<double> adhesion_target;                     // Ad the case was built for, if any
  std::string reading;                                       // its [grid] reading, if the plan has that axis
  std::vector<std::pair<std::string, std::string>> overrides;  // key, TOML value (base, case, grid, in order)
  scene::SceneConfig config;                                 // resolved
};

struct SweepPlan {
  std::string name;
  std::string description;
  Profile profile;                        // the plan's (or the one PlanSettings chose); none() without one
  std::vector<SweepRegime> regimes;       // [plan] stream_below_ad first, then the [[regime]] tables, in order
  std::vector<std::string> varied_keys;  // keys whose value differs between cases (the table's columns)
  std::vector<SweepCase> cases;
};

// How a plan is read beside its file: the profile in place of the plan's ("" keeps it, "none" drops it, else a
// profile file) and scene keys set in every case over the plan's own ("key=value", as `adem deposit --set`).
struct PlanSettings {
  std::string profile;
  std::vector<std::string> sets;
};

// Reads and expands a plan. Throws InputError naming the plan key (or the scene key) on bad input.
SweepPlan load_plan(const std::filesystem::path& file, bool quick = false, const PlanSettings& settings = {});

// "0007": the case's folder under OUT/cases/.
std::string case_folder(int index);
std::filesystem::path case_dir(const std::filesystem::path& out, int index);
// A case is finished when its summary.json exists (adem deposit writes it atomically, last).
// The case's summary.json says its packing came to rest (converged); false when it is missing or says otherwise.
bool case_at_rest(const std::filesystem::path& out, int index);
bool case_finished(const std::filesystem::path& out, int index);
// The same, and the case folder ran this case's scene (its case.toml equals the resolved scene); a finished
// case folder holding a different scene (the plan was edited) is an InputError naming --out.
bool case_finished(const std::filesystem::path& out, const SweepCase& c);

// The value of a scene key in a resolved config, formatted as in the summary table.
std::string config_value(const scene::SceneConfig& cfg, const std::string& key);
// The same for a case, where the key may also be reading_key (the case's [grid] reading).
inline constexpr const char* reading_key = "reading";
std::string case_value(const SweepCase& c, const std::string& key);

// One row per case from the cases' summary.json files, in index order: index, label, seed, the varied keys,
// the structure and the cost. Unfinished cases are left out; `missing` receives their indices.
nlohmann::json merge_rows(const SweepPlan& plan, const std::filesystem::path& out, std::vector<int>* missing);
// Writes OUT/summary.csv and OUT/summary.json (atomically) from merge_rows. Returns the unfinished indices
// (and writes nothing) when some case is not finished.
std::vector<int> write_summary(const SweepPlan& plan, const std::filesystem::path& out);
// Writes OUT/summary-partial.csv and OUT/summary-partial.json (atomically) from the cases finished so far, whatever
// is missing (a long sweep looked at before its end; never mistaken for the full table). Returns the unfinished
// indices.
std::vector<int> write_partial_summary(const SweepPlan& plan, const std::filesystem::path& out);
// The CSV text of merged rows (the columns above; numbers with 6 significant digits, wall time with 3).
std::string rows_csv(const SweepPlan& plan, const nlohmann::json& rows);

}  // namespace adem::workflow
