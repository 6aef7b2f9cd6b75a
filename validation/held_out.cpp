#include "validation/held_out.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "analysis/report.hpp"
#include "dem/common/error.hpp"
#include "dem/common/format.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/scene/deposition.hpp"
#include "dem/scene/packing_file.hpp"
#include "workflow/run_summary.hpp"

namespace adem::validation {

namespace fs = std::filesystem;
using PaperCase = analysis::paper::Table3Row;

namespace {

std::string source_of(const PaperCase& pc) {
  const std::string l = pc.label;
  if (l == "a") return "Table 1 row 1 = Table 3 a";
  if (l == "b") return "Table 1 row 3 = Table 3 b";
  if (l == "c") return "Table 1 row 5 = Table 3 c";
  return "Table 3 " + l;
}

// The plan's case of this label (its first seed), checked to be built for the paper's Ad.
const workflow::SweepCase& plan_case(const workflow::SweepPlan& plan, const fs::path& file, const PaperCase& pc) {
  for (const auto& c : plan.cases)
    if (c.label == pc.label) {
      if (!c.adhesion_target || std::abs(*c.adhesion_target / pc.ad - 1.0) > 1e-9)
        throw InputError("plans", file.string() + ": case " + pc.label + " is not built for Ad = " +
                                      std::to_string(pc.ad) + " (adhesion_parameter)");
      return c;
    }
  throw InputError("plans", file.string() + " has no case " + pc.label);
}

// The plan's scene of the case (its keys in the plan's order, the seed aside), then the overrides, then the
// calibrated (E, e), N and the seed.
scene::SceneConfig case_config(const HeldOutOptions& o, const workflow::SweepCase& pcase,
                               const analysis::calibration::Result& r, std::int64_t seed) {
  scene::SceneConfig cfg;
  for (const auto& [key, value] : pcase.overrides)
    if (key != "run.seed") scene::apply_override(cfg, key + "=" + value);
  for (const auto& s : o.sets) scene::apply_override(cfg, s);
  cfg.material.youngs_modulus = r.youngs_modulus;
  cfg.material.restitution = r.restitution;
  cfg.deposition.count = o.count;
  cfg.run.seed = seed;
  scene::resolve(cfg);
  return cfg;
}

}  // namespace

nlohmann::json HeldOutRow::to_json() const {
  return {{"case", paper->label},
          {"source", source},
          {"in_calibration", std::string(paper->label) == "a"},
          {"particle_radius", particle_radius},
          {"work_of_adhesion", work_of_adhesion},
          {"adhesion_parameter", paper->ad},
          {"velocity", velocity},
          {"volume_fraction", volume_fraction},
          {"coordination_number", coordination},
          {"paper_volume_fraction", paper->volume_fraction},
          {"paper_coordination_number", paper->coordination},
          {"runs", runs}};
}

HeldOut::HeldOut(HeldOutOptions o, const analysis::calibration::Result& calibrated, io::Provenance made_by)
    : o_(std::move(o)), calibrated_(calibrated), made_by_(std::move(made_by)), file_(o_.plans / "table3.toml") {
  if (o_.count < 1) throw InputError("count", "must be >= 1, got " + std::to_string(o_.count));
  if (o_.seeds.empty()) throw InputError("seeds", "needs at least one seed");
  for (auto s : o_.seeds)
    if (s < 0) throw InputError("seeds", "must be >= 0, got " + std::to_string(s));
  if (!fs::exists(file_)) throw InputError("plans", "no plan " + file_.string());
  plan_ = workflow::load_plan(file_);
  const auto& paper = analysis::paper::table3;
  for (const auto& l : o_.cases)
    if (std::none_of(std::begin(paper), std::end(paper), [&](const PaperCase& pc) { return l == pc.label; }))
      throw InputError("cases", "unknown case '" + l + "' (one of a, b, c, d, e, f, g)");
  for (const auto& pc : paper) (void)case_config(o_, plan_case(plan_, file_, pc), calibrated_, o_.seeds.front());
}

std::vector<HeldOutRow> HeldOut::run(const std::function<void(const HeldOutRow&)>& each) const {
  std::vector<HeldOutRow> rows;
  for (const auto& pc : analysis::paper::table3) {
    if (!o_.cases.empty() && std::find(o_.cases.begin(), o_.cases.end(), pc.label) == o_.cases.end()) continue;
    const workflow::SweepCase& pcase = plan_case(plan_, file_, pc);
    HeldOutRow row;
    row.paper = &pc;
    row.source = source_of(pc);
    row.runs = nlohmann::json::array();
    double phi_sum = 0.0, z_sum = 0.0;
    for (auto seed : o_.seeds) {
      const scene::SceneConfig cfg = case_config(o_, pcase, calibrated_, seed);
      row.velocity = cfg.deposition.velocity;
      row.particle_radius = cfg.particle.radius;
      row.work_of_adhesion = cfg.material.work_of_adhesion;
      scene::Deposition dep(cfg);
      const auto t0 = std::chrono::steady_clock::now();
      const bool converged = dep.run({}, {});
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const nlohmann::json s = workflow::run_summary(dep, wall, made_by_);
      if (!o_.out.empty()) {
        const fs::path dir = o_.out / "verify" / (std::string(pc.label) + "-seed" + std::to_string(seed));
        fs::create_directories(dir);
        io::write_text_atomically(dir / "case.toml", scene::to_toml(cfg));
        scene::write_packing(dir / "packing.h5", dep, made_by_);
        io::write_text_atomically(dir / "summary.json", s.dump(2) + "\n");
      }
      // φ and Z by the figures' reading of the slab (docs/analysis.md), as Table 3's figure.
      const double phi = analysis::figure_volume_fraction(s), z = analysis::figure_coordination(s);
      phi_sum += phi;
      z_sum += z;
      row.wall_time_s += wall;
      row.runs.push_back({{"seed", seed},
                          {"volume_fraction", phi},
                          {"coordination_number", z},
                          {"converged", converged},
                          {"wall_time_s", wall}});
    }
    const double n = static_cast<double>(o_.seeds.size());
    row.volume_fraction = phi_sum / n;
    row.coordination = z_sum / n;
    if (each) each(row);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string held_out_header(std::int64_t count, const std::vector<std::int64_t>& seeds) {
  using common::printf_string;
  std::string t =
      printf_string("verify       depositions at the calibrated (E, e), N = %lld, seeds", static_cast<long long>(count));
  for (auto s : seeds) t += printf_string(" %lld", static_cast<long long>(s));
  t += " (Table 1's N = 4000 rows are not run: they repeat rows 1, 3, 5 at L = 40 r_p)\n";
  t += printf_string("  %-5s %-27s %8s %6s %6s | %7s %7s %7s | %6s %6s %6s | %7s\n", "case", "source", "Ad", "r_p um",
                     "U0", "phi", "paper", "diff", "Z", "paper", "diff", "wall s");
  return t;
}

std::string held_out_line(const HeldOutRow& h) {
  const auto& pc = *h.paper;
  return common::printf_string("  %-5s %-27s %8.3g %6.3g %6.3f | %7.4f %7.3f %+7.4f | %6.3f %6.2f %+6.3f | %7.1f\n",
                               pc.label, h.source.c_str(), pc.ad, h.particle_radius * 1e6, h.velocity,
                               h.volume_fraction, pc.volume_fraction, h.volume_fraction - pc.volume_fraction,
                               h.coordination, pc.coordination, h.coordination - pc.coordination, h.wall_time_s);
}

}  // namespace adem::validation
