#pragma once
// The held-out verification of a calibration (adem calibrate --verify; docs/parameters.md): the paper's packings
// not used in the fit (Table 1 with N = 1000 and L = 20 r_p, whose rows 1, 3, 5 are Table 3's a, b, c, and Table 3
// a-g), deposited at the calibrated (E, e) and compared with the paper's φ and Z. Table 3 gives Ad only: the
// scenes (r_p, ω, U0 from Ad) are those of validation/plans/table3.toml, the plan `adem figure table3` runs, so the
// held-out comparison and the reproduced Table 3 are the same packings.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/calibration.hpp"
#include "analysis/paper.hpp"
#include "dem/io/provenance.hpp"
#include "workflow/sweep.hpp"

namespace adem::validation {

struct HeldOutOptions {
  std::filesystem::path plans;             // holds table3.toml
  std::vector<std::string> cases;          // labels to run (empty: all seven)
  std::vector<std::int64_t> seeds{1, 2};
  std::int64_t count = 1000;               // N of every run
  std::vector<std::string> sets;           // scene overrides ("key=value") after the plan's keys
  std::filesystem::path out;               // when set: OUT/verify/<case>-seed<k>/{case.toml,packing.h5,summary.json}
};

struct HeldOutRow {
  const analysis::paper::Table3Row* paper = nullptr;
  std::string source;                     // "Table 1 row 1 = Table 3 a", "Table 3 d", ...
  double particle_radius = 0.0, work_of_adhesion = 0.0, velocity = 0.0;
  double volume_fraction = 0.0, coordination = 0.0, wall_time_s = 0.0;  // seed means; wall summed
  nlohmann::json runs;                    // per seed: seed, volume_fraction, coordination_number, converged, wall
  nlohmann::json to_json() const;
};

// The verification's table as `adem calibrate --verify` prints it: the header (N, the seeds, the columns) and one
// line per row (ours against the paper's φ and Z, the differences, the wall time).
std::string held_out_header(std::int64_t count, const std::vector<std::int64_t>& seeds);
std::string held_out_line(const HeldOutRow& h);

// The verification of one calibration: constructing it loads the plan and checks the options and every case's
// scene (InputError naming the option), so that nothing runs or is written on bad input; run() then deposits the
// chosen cases in Table 3's order, telling `each` of every row as it is done.
class HeldOut {
 public:
  HeldOut(HeldOutOptions o, const analysis::calibration::Result& calibrated, io::Provenance made_by);
  std::vector<HeldOutRow> run(const std::function<void(const HeldOutRow&)>& each = {}) const;

 private:
  HeldOutOptions o_;
  analysis::calibration::Result calibrated_;
  io::Provenance made_by_;
  std::filesystem::path file_;  // the plan
  workflow::SweepPlan plan_;
};

}  // namespace adem::validation
