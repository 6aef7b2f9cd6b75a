// Validation cases on whole depositions (docs/validation.md): the paper's regimes, the collapse on Ad, and
// the paper's tables. Each deposition is a full `adem deposit` run in-process (scene::Deposition), analysed with
// the same code as `adem analyze`; the runs of a case go two at a time on threads (the engine has no globals).
//
// The expected ranges are read from the paper (shared/reference): Abstract and §3.1–3.2 for the regimes,
// Table 1 and Table 3 for the tables. These are comparisons with a published simulation whose Young's modulus,
// Poisson ratio and restitution are not stated (docs/parameters.md): a failure here is a finding about those
// parameters, reported as such, and the tolerances are not widened to hide it.
#include "validation/packing_cases.hpp"

#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <mutex>
#include <string>

#include "analysis/paper.hpp"
#include "analysis/profile.hpp"
#include "analysis/scene_packing.hpp"
#include "analysis/structure.hpp"
#include "dem/common/check.hpp"
#include "dem/scene/deposition.hpp"
#include "workflow/costs.hpp"
#include "workflow/sweep.hpp"

namespace adem::validation {

namespace {

struct Run {
  std::string label;
  double radius = 1e-6, velocity = 0.5, work_of_adhesion = 0.03;
  std::int64_t count = 1000;
  double box_length = 0.0;  // 0 = 20 r_p
  std::int64_t seed = 1;
  double youngs_modulus = 0.0;  // 0 = the default material's
  double gravity = 0.0;         // 0 = the scene's default, 9.81 m/s²
};

struct Result {
  double phi = 0.0, z = 0.0, ad = 0.0;
  bool converged = false;
};

// Ad = ω / (2 ρ_p U0² R), R = r_p / 2  →  U0 = sqrt(ω / (2 ρ_p R Ad)).
double velocity_for(double ad, double radius, double omega, double density) {
  return scene::velocity_for_adhesion(ad, omega, density, radius);
}

// The resolved scene of a run, in the figures' protocol (workflow/sweep.hpp): a stream below Ad = 0.3, the
// adaptive step below 0.01 — the same scene, and so the same cost record, as the figure plans' case of it.
scene::SceneConfig scene_of(const Run& r) {
  scene::SceneConfig cfg;
  cfg.particle.radius = r.radius;
  cfg.deposition.velocity = r.velocity;
  cfg.material.work_of_adhesion = r.work_of_adhesion;
  cfg.deposition.count = r.count;
  cfg.deposition.box_length = r.box_length;
  cfg.run.seed = r.seed;
  if (r.youngs_modulus > 0.0) cfg.material.youngs_modulus = r.youngs_modulus;
  if (r.gravity > 0.0) cfg.deposition.gravity = r.gravity;
  workflow::apply_paper_protocol(cfg);
  scene::resolve(cfg);
  return cfg;
}

// The resolved scenes of a list of runs (what a case will deposit, for its estimate).
std::vector<scene::SceneConfig> scenes_of(const std::vector<Run>& runs) {
  std::vector<scene::SceneConfig> out;
  for (const auto& r : runs) out.push_back(scene_of(r));
  return out;
}

// One deposition, analysed in the figures' reading: φ, Z of the slab under the mean surface height
// (analysis/profile.hpp). Its wall time goes to `done` (docs/validation.md, "Estimates").
Result deposit(const scene::SceneConfig& cfg, const Deposited& done) {
  const auto t0 = std::chrono::steady_clock::now();
  scene::Deposition dep(cfg);
  Result out;
  out.converged = dep.run();
  const auto p = analysis::packing_of(dep);
  const auto co = analysis::coordination(p);
  const analysis::ProfileAnalysis pa =
      analysis::analyse_profile(p, co.per_particle, analysis::default_slab_lo, analysis::default_slab_hi);
  const analysis::SlabReading& reading = pa.reading(analysis::figure_reading);
  out.phi = reading.available ? reading.phi : analysis::slab_volume_fraction(p);
  out.z = reading.available ? reading.coordination : co.mean;
  out.ad = scene::adhesion_parameter(cfg);
  if (done) done(cfg, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return out;
}

// Two runs at a time (the machine's cores), results in the order of the runs; `done` is called from one thread
// at a time. A scene listed twice (Table 3 a-c are Table 1's L = 20 r_p rows) is deposited once: the engine is
// deterministic, so its second run would repeat the first to the bit.
std::vector<Result> deposit_all(const std::vector<Run>& runs, const Deposited& done) {
  std::mutex m;
  const Deposited one_at_a_time = [&](const scene::SceneConfig& cfg, double wall_s) {
    const std::lock_guard<std::mutex> lock(m);
    if (done) done(cfg, wall_s);
  };
  const std::vector<scene::SceneConfig> scenes = scenes_of(runs);
  const std::vector<scene::SceneConfig> unique = distinct_scenes(scenes);
  std::vector<Result> res(unique.size());
  for (std::size_t k = 0; k < unique.size(); k += 2) {
    auto first = std::async(std::launch::async, [&, k] { return deposit(unique[k], one_at_a_time); });
    if (k + 1 < unique.size()) res[k + 1] = deposit(unique[k + 1], one_at_a_time);
    res[k] = first.get();
  }
  std::map<std::string, std::size_t> index;  // scene key -> its deposition
  for (std::size_t k = 0; k < unique.size(); ++k) index[workflow::case_key(unique[k])] = k;
  std::vector<Result> out;
  for (const auto& cfg : scenes) out.push_back(res[index.at(workflow::case_key(cfg))]);
  return out;
}

Check in_range(const std::string& q, double lo, double hi, double m, const std::string& reason) {
  Check c = absolute(q, 0.5 * (lo + hi), m, 0.5 * (hi - lo), reason);
  return c;
}

constexpr double density = 2500.0;

}  // namespace

// Depositions at Ad ≈ 100, 4.8, 0.1 and 1e-3 (one per regime of the paper's abstract: asymptotic > 20,
// adhesion 1–20, RLP 0.01–1, RCP < 0.01) must land in the φ and Z ranges the paper reports for the regime.
namespace {
std::vector<Run> regimes_runs(bool quick) {
  const std::int64_t n = quick ? 300 : 1000;
  return {
      {"asymptotic", 1e-6, velocity_for(100.0, 1e-6, 0.03, density), 0.03, n},
      {"adhesion", 10e-6, 0.5, 0.03, n},
      {"RLP", 50e-6, velocity_for(0.1, 50e-6, 0.03, density), 0.03, n},
      {"RCP", 50e-6, velocity_for(1e-3, 50e-6, 1e-3, density), 1e-3, n},
  };
}
}  // namespace

std::vector<scene::SceneConfig> regimes_scenes(bool quick) { return scenes_of(regimes_runs(quick)); }

std::vector<Check> regimes(bool quick, const Deposited& done) {
  const std::vector<Run> runs = regimes_runs(quick);
  const auto res = deposit_all(runs, done);
  std::vector<Check> c;
  const std::string why_asym = "paper: phi 0.128 (Ad > 100) to 0.155 (Ad = 48), Z 2.09 to 2.24; band +-0.005 / 0.05";
  c.push_back(in_range("asymptotic Ad = 100: phi", 0.123, 0.160, res[0].phi, why_asym));
  c.push_back(in_range("asymptotic Ad = 100: Z", 2.04, 2.29, res[0].z, why_asym));
  const std::string why_adh = "paper case c (Ad = 4.8): phi 0.372, Z 3.18; fits give 0.340, 3.16; band +-0.04 / 0.2";
  c.push_back(in_range("adhesion Ad = 4.8: phi", 0.33, 0.41, res[1].phi, why_adh));
  c.push_back(in_range("adhesion Ad = 4.8: Z", 2.98, 3.38, res[1].z, why_adh));
  const std::string why_rlp = "paper: RLP around Ad = 0.1 (phi 0.55-0.60); Z within the isostatic limits 4-6";
  c.push_back(in_range("RLP Ad = 0.1: phi", 0.53, 0.62, res[2].phi, why_rlp));
  c.push_back(in_range("RLP Ad = 0.1: Z", 4.0, 6.0, res[2].z, why_rlp));
  const std::string why_rcp = "paper: phi_RCP = 0.64 (cases f, g: 0.642, 0.641); Z within 4-6 (cases f, g: 4.77, 5.69)";
  c.push_back(in_range("RCP Ad = 1e-3: phi", 0.60, 0.66, res[3].phi, why_rcp));
  c.push_back(in_range("RCP Ad = 1e-3: Z", 4.0, 6.0, res[3].z, why_rcp));
  for (std::size_t k = 0; k < runs.size(); ++k)
    c.push_back(boolean(runs[k].label + ": packing at rest", true, res[k].converged, "within run.max_time"));
  return c;
}

namespace {

// One way of reaching an Ad: a particle radius, a work of adhesion, a Young's modulus and a gravity (0 = the
// defaults).
struct Combo {
  double r, omega, E;
  const char* name;
  double g = 0.0;
};

// Seeds 1 and 2 of every combination at the given Ad.
std::vector<Run> collapse_runs(bool quick, double ad, const std::vector<Combo>& combos) {
  const std::int64_t n = quick ? 300 : 1000;
  std::vector<Run> runs;
  for (const auto& k : combos)
    for (std::int64_t s : {1, 2})
      runs.push_back({"", k.r, velocity_for(ad, k.r, k.omega, density), k.omega, n, 0.0, s, k.E, k.g});
  return runs;
}

// φ of each combination (mean of seeds 1 and 2) must agree with the grand mean within 3 × the seed spread of a
// 2-seed mean (pooled over the combinations), and at least 0.005.
std::vector<Check> collapse_at_ad(bool quick, double ad, const std::vector<Combo>& combos, const Deposited& done) {
  const std::vector<Run> runs = collapse_runs(quick, ad, combos);
  const auto res = deposit_all(runs, done);
  // Per combination: mean of the seeds; the seed spread: pooled standard deviation of the seeds about their mean.
  std::vector<double> mean;
  double ss = 0.0;
  int dof = 0;
  for (std::size_t k = 0; k < combos.size(); ++k) {
    const double a = res[2 * k].phi, b = res[2 * k + 1].phi;
    mean.push_back(0.5 * (a + b));
    ss += (a - mean.back()) * (a - mean.back()) + (b - mean.back()) * (b - mean.back());
    dof += 1;
  }
  const double sd = std::sqrt(ss / dof);
  double grand = 0.0;
  for (double m : mean) grand += m;
  grand /= static_cast<double>(mean.size());
  // A combination mean of 2 seeds scatters by sd/√2 about the true value: 3 of those is a 3σ band.
  const double band = 3.0 * sd / std::sqrt(2.0);
  std::vector<Check> c;
  for (std::size_t k = 0; k < mean.size(); ++k)
    c.push_back(absolute("Ad " + check::format_value(ad) + ", " + combos[k].name + ": phi (mean of 2 seeds)", grand, mean[k],
                         std::max(band, 0.005), "3 x the seed spread of a 2-seed mean (pooled sd " +
                             std::to_string(sd).substr(0, 6) + "), at least 0.005"));
  for (std::size_t k = 0; k < runs.size(); ++k)
    c.push_back(boolean(std::string(combos[k / 2].name) + ", seed " + std::to_string(runs[k].seed) +
                            ": packing at rest", true, res[k].converged, "within run.max_time"));
  return c;
}

// The same Ad = 4.8 from three (r_p, U0, ω) at the default E: φ must agree within the seed-to-seed spread
// (paper §3.1: φ is a function of Ad alone in the adhesion regime). Measured: it does not (docs/validation.md).
constexpr double equal_ad_value = 4.8;
const std::vector<Combo> equal_ad_combos = {{10e-6, 0.03, 0.0, "r_p 10 um, w 30 mJ/m2"},
                                            {1e-6, 0.03, 0.0, "r_p 1 um, w 30 mJ/m2"},
                                            {5e-6, 0.015, 0.0, "r_p 5 um, w 15 mJ/m2"}};

// The same Ad = 4.8 and the same ω/(E·R), the second group of the JKR impact: the hysteresis a capture dissipates,
// W ∝ F_C·δ_C ∝ ω^(5/3) R^(4/3) E^(-2/3), over the impact energy ∝ ω R²/Ad is ∝ Ad·(ω/(E R))^(2/3). With both
// groups fixed, φ must agree within the seed spread; (1 µm, 30 mJ/m²) needs E = 1e9 Pa to match the 10 µm and
// 5 µm combinations at 1e8 Pa (ω/(E R) = 6e-5 for all three).
const std::vector<Combo> equal_ad_elastic_combos = {{10e-6, 0.03, 1e8, "r_p 10 um, w 30 mJ/m2, E 1e8 Pa"},
                                                    {1e-6, 0.03, 1e9, "r_p 1 um, w 30 mJ/m2, E 1e9 Pa"},
                                                    {5e-6, 0.015, 1e8, "r_p 5 um, w 15 mJ/m2, E 1e8 Pa"}};

// Ad = 0.96 (Table 3 e) at r_p = 10 and 50 µm with every dimensionless group of the scene equal: Ad, ω/(E R) (E/5
// at 50 µm), the weight number B = (8/9) ρ g r_p²/(ω θ_crit), the weight torque over the rolling yield, and the
// fall's g H / U0² (both by g/25). At the default E and g the 50 µm packing is 0.03 denser (docs/deposition.md,
// "Gravity and the 50 µm packings"); fully similar, the two must agree within the seed spread.
constexpr double equal_ad_similar_value = 0.96;
const std::vector<Combo> equal_ad_similar_combos = {
    {10e-6, 0.03, 1e8, "r_p 10 um, E 1e8 Pa, g 9.81 m/s2"},
    {50e-6, 0.03, 2e7, "r_p 50 um, E 2e7 Pa, g 0.3924 m/s2", 9.81 / 25.0}};

}  // namespace

std::vector<Check> equal_ad(bool quick, const Deposited& done) {
  return collapse_at_ad(quick, equal_ad_value, equal_ad_combos, done);
}
std::vector<scene::SceneConfig> equal_ad_scenes(bool quick) {
  return scenes_of(collapse_runs(quick, equal_ad_value, equal_ad_combos));
}
std::vector<Check> equal_ad_elastic(bool quick, const Deposited& done) {
  return collapse_at_ad(quick, equal_ad_value, equal_ad_elastic_combos, done);
}
std::vector<scene::SceneConfig> equal_ad_elastic_scenes(bool quick) {
  return scenes_of(collapse_runs(quick, equal_ad_value, equal_ad_elastic_combos));
}
std::vector<Check> equal_ad_similar(bool quick, const Deposited& done) {
  return collapse_at_ad(quick, equal_ad_similar_value, equal_ad_similar_combos, done);
}
std::vector<scene::SceneConfig> equal_ad_similar_scenes(bool quick) {
  return scenes_of(collapse_runs(quick, equal_ad_similar_value, equal_ad_similar_combos));
}

namespace {

// Table 1: r_p = 1, 5, 10 µm at U0 = 0.5 m/s, ω = 30 mJ/m², each at L = 20 r_p (N) and 40 r_p (4 N).
std::vector<Run> table1_runs(bool quick) {
  const std::int64_t n = quick ? 250 : 1000;
  std::vector<Run> runs;
  for (double r : {1e-6, 5e-6, 10e-6}) {
    runs.push_back({"L20", r, 0.5, 0.03, n, 20.0 * r});
    runs.push_back({"L40", r, 0.5, 0.03, 4 * n, 40.0 * r});
  }
  return runs;
}

// Table 3: our scene of each case (r_p, ω; U0 from the paper's Ad), in the order of analysis::paper::table3.
std::vector<Run> table3_runs(bool quick) {
  const std::int64_t n = quick ? 250 : 1000;
  struct Scene {
    double r, omega;
  };
  const Scene scenes[] = {{1e-6, 0.03}, {5e-6, 0.03}, {10e-6, 0.03}, {5e-6, 0.03}, {50e-6, 0.03}, {50e-6, 1e-3}, {50e-6, 1e-3}};
  std::vector<Run> runs;
  for (std::size_t k = 0; k < analysis::paper::table3.size(); ++k) {
    const auto& p = analysis::paper::table3[k];
    runs.push_back({p.label, scenes[k].r, velocity_for(p.ad, scenes[k].r, scenes[k].omega, density), scenes[k].omega, n});
  }
  return runs;
}

}  // namespace

std::vector<Run> paper_tables_runs(bool quick) {
  std::vector<Run> runs = table1_runs(quick);
  for (auto& r : table3_runs(quick)) runs.push_back(r);
  return runs;
}

std::vector<scene::SceneConfig> paper_tables_scenes(bool quick) { return scenes_of(paper_tables_runs(quick)); }

// Table 1 (the box is large enough: φ at L = 40 r_p equals φ at 20 r_p) and Table 3 (φ, Z of cases a–g
// against the paper).
std::vector<Check> paper_tables(bool quick, const Deposited& done) {
  const auto all = deposit_all(paper_tables_runs(quick), done);
  const std::size_t n1 = table1_runs(quick).size();
  std::vector<Check> c;
  const auto& t1 = analysis::paper::table1;  // in the order of the runs: r_p 1, 5, 10 um, each at L 20 then 40
  const char* rows[] = {"r_p 1 um", "r_p 5 um", "r_p 10 um"};
  for (std::size_t k = 0; k < 3; ++k) {
    c.push_back(absolute(std::string("Table 1 ") + rows[k] + ": phi(L 40) - phi(L 20)", 0.0,
                         all[2 * k + 1].phi - all[2 * k].phi, 0.02,
                         "paper's difference <= 0.005; one seed each, seed sd ~0.01"));
    for (std::size_t l = 0; l < 2; ++l) {
      const std::string row = std::string("Table 1 ") + rows[k] + (l ? ", L 40" : ", L 20");
      c.push_back(absolute(row + ": phi", t1[2 * k + l].volume_fraction, all[2 * k + l].phi, 0.03, "paper value +- 0.03"));
      c.push_back(absolute(row + ": Z", t1[2 * k + l].coordination, all[2 * k + l].z, 0.2, "paper value +- 0.2"));
    }
  }
  const auto& t3 = analysis::paper::table3;  // the paper's values (analysis/paper.hpp), in the order of the runs
  for (std::size_t k = 0; k < t3.size(); ++k) {
    const std::string row = std::string("Table 3 case ") + t3[k].label;
    c.push_back(absolute(row + ": phi", t3[k].volume_fraction, all[n1 + k].phi, 0.03, "paper value +- 0.03"));
    c.push_back(absolute(row + ": Z", t3[k].coordination, all[n1 + k].z, 0.2, "paper value +- 0.2"));
  }
  return c;
}

}  // namespace adem::validation
