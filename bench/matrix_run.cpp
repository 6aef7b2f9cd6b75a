// adem bench (bench/matrix_run.hpp). The definitions of the error, the score and the fronts are those of
// bench/statistics.hpp; this file runs the matrices and writes their tables.
//
// Pareto front: "slower" is the mean CPU time of the run (the CPU clock of the thread that ran it): on a shared
// machine it is not inflated by other jobs as the wall time is (both are reported). The reference itself defines
// the error and is not a candidate. Force-tail exponents (θ at small f, β at large f, docs/analysis.md) are fitted
// to the normalised force samples pooled over the seeds of a setting (a single small packing has too few
// contacts), and their error is the difference of the pooled fits, with the fits' own standard errors.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "analysis/forces.hpp"
#include "analysis/packing.hpp"
#include "analysis/scene_packing.hpp"
#include "bench/matrices.hpp"
#include "bench/matrix_run.hpp"
#include "bench/statistics.hpp"
#include "dem/common/error.hpp"
#include "dem/contact/scaling.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/scene/deposition.hpp"
#include "dem/twobody/experiments.hpp"
#include "workflow/costs.hpp"
#include "workflow/run_summary.hpp"

namespace adem::bench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The outcome of one run, with what the error needs.
struct RunResult {
  std::int64_t seed = 0;
  bool converged = false;
  double wall = 0.0, cpu = 0.0;
  double steps = 0.0;
  double integrated = 0.0, skipped_flight = 0.0, skipped_sleeping = 0.0, skip_factor = 0.0;
  double phi = 0.0, z = 0.0, z_var = 0.0;  // phi in the matrix's reading of the slab
  std::string phi_reading;
  double contact_evaluations = 0.0;
  std::vector<double> normal, tangential;  // force magnitudes normalised by this run's mean
};

json to_json(const RunResult& r) {
  return {{"seed", r.seed},
          {"converged", r.converged},
          {"wall_time_s", r.wall},
          {"cpu_time_s", r.cpu},
          {"steps", r.steps},
          {"particle_steps_integrated", r.integrated},
          {"particle_steps_skipped_flight", r.skipped_flight},
          {"particle_steps_skipped_sleeping", r.skipped_sleeping},
          {"skip_factor", r.skip_factor},
          {"contact_evaluations", r.contact_evaluations},
          {"volume_fraction", r.phi},
          {"phi_reading", r.phi_reading},
          {"coordination_number", r.z},
          {"coordination_variance", r.z_var},
          {"normal_force_samples", r.normal},
          {"tangential_force_samples", r.tangential}};
}

// A cached run in the given reading of the slab (a cache without one predates the readings: the top reading).
RunResult run_from_json(const json& j, const std::string& phi_reading) {
  if (j.value("phi_reading", std::string("top")) != phi_reading)
    throw std::runtime_error("cached run in another reading of the slab");
  RunResult r;
  r.phi_reading = phi_reading;
  r.seed = j.at("seed").get<std::int64_t>();
  r.converged = j.at("converged").get<bool>();
  r.wall = j.at("wall_time_s").get<double>();
  r.cpu = j.value("cpu_time_s", r.wall);
  r.steps = j.at("steps").get<double>();
  r.integrated = j.at("particle_steps_integrated").get<double>();
  r.skipped_flight = j.at("particle_steps_skipped_flight").get<double>();
  r.skipped_sleeping = j.at("particle_steps_skipped_sleeping").get<double>();
  r.skip_factor = j.at("skip_factor").get<double>();
  r.contact_evaluations = j.at("contact_evaluations").get<double>();
  r.phi = j.at("volume_fraction").get<double>();
  r.z = j.at("coordination_number").get<double>();
  r.z_var = j.at("coordination_variance").get<double>();
  r.normal = j.at("normal_force_samples").get<std::vector<double>>();
  r.tangential = j.at("tangential_force_samples").get<std::vector<double>>();
  return r;
}

// CPU time of the calling thread [s] (each run has a thread of its own).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

RunResult run_one(const scene::SceneConfig& base, const std::vector<std::string>& sets, std::int64_t seed,
                  const std::string& phi_reading, const io::Provenance& made_by) {
  scene::SceneConfig cfg = base;
  for (const auto& s : sets) scene::apply_override(cfg, s);
  cfg.run.seed = seed;
  scene::resolve(cfg);
  scene::Deposition dep(cfg);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  const bool converged = dep.run();
  const double cpu = cpu_seconds() - c0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const json s = workflow::run_summary(dep, wall, made_by);
  RunResult r;
  r.seed = seed;
  r.converged = converged;
  r.wall = wall;
  r.cpu = cpu;
  r.steps = s["steps"].get<double>();
  const auto& w = s["work"];
  r.integrated = w["particle_steps_integrated"].get<double>();
  r.skipped_flight = w["particle_steps_skipped_flight"].get<double>();
  r.skipped_sleeping = w["particle_steps_skipped_sleeping"].get<double>();
  r.skip_factor = w["skip_factor"].get<double>();
  r.contact_evaluations = w["contact_evaluations"].get<double>();
  r.phi_reading = phi_reading;
  const json& phi = s["volume_fraction_" + phi_reading];  // null where the reading does not exist: NaN, shown as such
  r.phi = phi.is_number() ? phi.get<double>() : std::numeric_limits<double>::quiet_NaN();
  r.z = s.value("coordination_number", 0.0);
  r.z_var = s.value("coordination_variance", 0.0);
  const auto forces = analysis::analyse_forces(analysis::packing_of(dep));
  if (forces.available) {
    r.normal = forces.normal.values;
    r.tangential = forces.tangential.values;
  }
  return r;
}

// Runs fn(k) for k in `items` on `jobs` threads, each taking the next item when its run is done (runs of very
// different lengths, as the settings of one seed are, keep both cores busy); results in the order of items. The
// first exception stops the handing out of items and is rethrown after the running ones finish.
template <class Fn>
std::vector<RunResult> run_parallel(const std::vector<int>& items, int jobs, Fn fn) {
  std::vector<RunResult> out(items.size());
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (std::size_t i = next++; i < items.size(); i = next++) {
      try {
        out[i] = fn(items[i]);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = items.size();
      }
    }
  };
  std::vector<std::thread> threads;
  const std::size_t n = std::min(items.size(), static_cast<std::size_t>(jobs));
  for (std::size_t t = 0; t < n; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

// What the bench scene cannot see: at U0 = 0.5 m/s every impact of case a sticks, so the time step's error on
// rebounding collisions (Ad < 1) never reaches φ or Z. The collision error of a setting is the largest change of
// the head-on sphere–sphere restitution over impact speeds of the paper's range that rebound (2–10 m/s), with the
// setting's material (after the reduced-stiffness rule) and time-step fraction, against the unreduced material at
// a fraction of 0.0025 (within 4e-4 of the result at half that). Reported beside the packing errors; the second
// score (error_score_with_collision) adds its relative size in units of restitution_goal, and the second front
// is taken on it.
constexpr double collision_speeds[] = {2.0, 3.0, 5.0, 10.0};
json collision_error(const scene::SceneConfig& c) {
  auto setup = [&](const contact::Material& m, double fraction) {
    twobody::PairSetup s;
    s.model = contact::effective_model(c.normal_model(), c.material);
    s.material = m;
    s.sphere_i = s.sphere_j = c.particle;
    s.time_step_fraction = fraction;
    return s;
  };
  const twobody::PairSetup run =
      setup(contact::reduce_stiffness(c.material, c.run.stiffness_reduction), c.run.time_step_fraction);
  const twobody::PairSetup converged = setup(c.material, 0.0025);
  json per_speed = json::array();
  double worst = 0.0, worst_relative = 0.0;
  for (double v : collision_speeds) {
    const double e = twobody::collide(run, v).restitution, e0 = twobody::collide(converged, v).restitution;
    per_speed.push_back({{"speed", v}, {"restitution", e}, {"converged", e0}});
    worst = std::max(worst, std::abs(e - e0));
    worst_relative = std::max(worst_relative, std::abs(e - e0) / e0);
  }
  return {
      {"max_abs_delta_restitution", worst}, {"max_relative_delta_restitution", worst_relative}, {"speeds", per_speed}};
}

template <class F>
std::vector<double> column(const std::vector<RunResult>& runs, F f) {
  std::vector<double> out;
  for (const auto& r : runs) out.push_back(f(r));
  return out;
}

json to_json(const QuantityError& e) {
  return {{"mean", e.mean},
          {"sd", e.sd},
          {"reference_mean", e.reference_mean},
          {"delta", e.delta},
          {"delta_standard_error", e.delta_standard_error},
          {"mean_paired_abs_delta", e.mean_paired_abs_delta},
          {"paired_standard_error", e.paired_standard_error}};
}

// Tail fits of the pooled normalised samples: θ (small f) and β (large f).
json tail_fits(const std::vector<RunResult>& runs, bool normal) {
  std::vector<double> pooled;
  for (const auto& r : runs)
    pooled.insert(pooled.end(), (normal ? r.normal : r.tangential).begin(), (normal ? r.normal : r.tangential).end());
  const auto fits = analysis::fit_tails(pooled);
  json j = {{"samples", pooled.size()}, {"theta_ok", fits.small.ok}, {"beta_ok", fits.large.ok}};
  if (fits.small.ok) j["theta"] = {fits.small.theta, fits.small.theta_error};
  if (fits.large.ok) j["beta"] = {fits.large.rate, fits.large.rate_error};
  return j;
}

json tail_error(const json& s, const json& ref) {
  json e;
  for (const char* k : {"theta", "beta"})
    if (s.contains(k) && ref.contains(k)) {
      const double d = s[k][0].get<double>() - ref[k][0].get<double>();
      const double se = std::hypot(s[k][1].get<double>(), ref[k][1].get<double>());
      e[k] = {{"delta", d}, {"standard_error", se}};
    }
  return e;
}

// ---------------------------------------------------------------------------------------------------------------
// The matrices

// "%.Nf" (fixed, optionally with a sign) and "%.Ng" (general) without a non-literal format string.
std::string fmt(const char* f, double v) {
  const std::string spec(f);
  std::ostringstream os;
  const bool sign = spec.find('+') != std::string::npos;
  const int prec = std::stoi(spec.substr(spec.find('.') + 1));
  if (sign) os << std::showpos;
  if (spec.back() == 'f') os << std::fixed;
  os << std::setprecision(prec) << v;
  return os.str();
}

// ---------------------------------------------------------------------------------------------------------------

// A matrix with its scene, validated (every setting and the reference build a Deposition) before any run or output.
struct Prepared {
  std::string name;
  Matrix m;
  scene::SceneConfig base;
};

Prepared prepare(const Options& o, const std::string& name) {
  Prepared p{name,
             name == "rebound"  ? rebound_matrix(o.quick)
             : name == "dense"  ? dense_matrix(o.quick)
             : name == "corner" ? corner_matrix(o.quick)
                                : settings_matrix(o.quick),
             {}};
  Matrix& m = p.m;
  scene::SceneConfig& base = p.base;
  if (o.seeds > 0) m.seeds = o.seeds;
  if (!o.rows.empty()) {  // a subset of the rows, in the matrix's order; the reference (and its cache) as always
    std::string names;
    for (const auto& st : m.settings) {
      if (!names.empty()) names += ", ";
      names += st.name;
    }
    for (const auto& want : o.rows)
      if (std::none_of(m.settings.begin(), m.settings.end(), [&](const Setting& st) { return st.name == want; })) {
        std::string msg = "unknown row '";
        msg += want + "' of matrix " + name + " (rows: " + names + ")";
        throw InputError("rows", msg);
      }
    std::erase_if(m.settings, [&](const Setting& st) {
      return std::find(o.rows.begin(), o.rows.end(), st.name) == o.rows.end();
    });
  }
  for (const auto& s : m.scene) scene::apply_override(base, s);
  for (const auto& s : o.sets) scene::apply_override(base, s);
  {
    scene::SceneConfig probe = base;
    scene::resolve(probe);
    for (const auto& st : m.settings) {
      scene::SceneConfig c = base;
      for (const auto& s : st.sets) scene::apply_override(c, s);
      scene::resolve(c);
      const scene::Deposition d(c);  // refuses an unstable time step
    }
    scene::SceneConfig c = base;
    for (const auto& s : m.reference) scene::apply_override(c, s);
    scene::resolve(c);
    const scene::Deposition d(c);
  }
  return p;
}

// Runs one matrix into DIR (bench.json, bench.md, reference/) and returns bench.json's content.
json run_matrix(const Options& o, const io::Provenance& made_by, const Report& report, Prepared& p,
                const fs::path& dir) {
  Matrix& m = p.m;
  const scene::SceneConfig& base = p.base;
  fs::create_directories(dir);
  std::mutex say_mutex;  // progress lines come from the worker threads
  auto say = [&](const std::string& line) {
    const std::lock_guard<std::mutex> lock(say_mutex);
    report.progress(line);
  };

  // The reference, cached per seed under DIR/reference/, keyed by its scene identity (as a checkpoint is: keys that
  // only say how it is run left out, keys added since read back at the values they stood for); the missing seeds
  // are run `jobs` at a time.
  std::vector<RunResult> ref(static_cast<std::size_t>(m.seeds));
  std::vector<int> missing;
  auto identity_of = [&](int k) {
    scene::SceneConfig c = base;
    for (const auto& s : m.reference) scene::apply_override(c, s);
    c.run.seed = k;
    scene::resolve(c);
    return scene::scene_identity(c);
  };
  auto cache_of = [&](int k) { return dir / "reference" / ("seed-" + std::to_string(k) + ".json"); };
  for (int k = 1; k <= m.seeds; ++k) {
    const fs::path cache = cache_of(k);
    bool cached = false;
    if (fs::exists(cache)) {
      std::ifstream in(cache);
      json j;
      try {
        in >> j;
        if (scene::scene_identity_read_back(j.at("config").dump()) == identity_of(k)) {
          ref[static_cast<std::size_t>(k - 1)] = run_from_json(j.at("run"), m.phi_reading);
          say("  reference seed " + std::to_string(k) + ": cached (" + cache.string() + ")");
          cached = true;
        }
      } catch (const std::exception&) {
        // an unreadable cache is recomputed
      }
    }
    if (!cached) missing.push_back(k);
  }
  std::atomic<bool> ref_estimated{false};  // after the first reference run: its wall time for every missing seed
  const std::vector<RunResult> computed = run_parallel(missing, o.jobs, [&](int k) {
    RunResult r = run_one(base, m.reference, k, m.phi_reading, made_by);
    io::write_text_atomically(cache_of(k), json{{"config", json::parse(identity_of(k))}, {"run", to_json(r)}}.dump() + "\n");
    say("  reference seed " + std::to_string(k) + ": " + fmt("%.1f", r.wall) + " s (cpu " + fmt("%.1f", r.cpu) + " s)");
    const double ref_total = r.wall * static_cast<double>(missing.size()) / std::max(1, o.jobs);
    if (ref_total > workflow::estimate_worth_saying_s && !ref_estimated.exchange(true))
      say("  estimate: " + std::to_string(missing.size()) + " reference seeds on " + std::to_string(o.jobs) +
          " jobs, about " + workflow::duration_text(ref_total) + " (then the settings)");
    return r;
  });
  for (std::size_t i = 0; i < missing.size(); ++i) ref[static_cast<std::size_t>(missing[i] - 1)] = computed[i];

  // The settings.
  struct Row {
    const Setting* setting;
    std::vector<RunResult> runs;
    json summary;
  };
  // The runs go seed by seed, every setting of a seed before the next seed: on a shared machine whose speed drifts
  // over the tens of minutes a matrix takes, each setting's mean CPU time then samples the same stretch of it, so
  // the cost ratios between settings (the front's cost axis) do not carry the drift.
  std::vector<Row> rows;
  for (const auto& st : m.settings)
    rows.push_back(Row{&st, std::vector<RunResult>(static_cast<std::size_t>(m.seeds)), {}});
  const int n_settings = static_cast<int>(m.settings.size());
  std::vector<int> items;  // seed-major: item = (seed - 1) * n_settings + setting
  for (int i = 0; i < m.seeds * n_settings; ++i) items.push_back(i);
  // The estimate of the whole matrix, once the first seed has run every setting: that seed's wall times summed,
  // times the seeds, over the jobs (the seeds of one scene cost alike on average; the first is one sample of them).
  std::mutex first_mutex;
  int first_left = n_settings;
  double first_wall = 0.0;
  const auto t_settings = std::chrono::steady_clock::now();
  const std::vector<RunResult> done = run_parallel(items, o.jobs, [&](int i) {
    const Setting& st = m.settings[static_cast<std::size_t>(i % n_settings)];
    const int k = i / n_settings + 1;
    RunResult r = run_one(base, st.sets, k, m.phi_reading, made_by);
    say("  " + st.name + " seed " + std::to_string(k) + ": " + fmt("%.2f", r.wall) + " s (cpu " + fmt("%.2f", r.cpu) +
        " s)");
    if (k == 1) {
      const std::lock_guard<std::mutex> lock(first_mutex);
      first_wall += r.wall;
      const double total = first_wall * m.seeds / std::max(1, o.jobs);
      if (--first_left == 0 && total > workflow::estimate_worth_saying_s) {
        const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settings).count();
        say("  estimate: the settings of seed 1 took " + workflow::duration_text(first_wall) + " of wall summed; " +
            std::to_string(m.seeds) + " seeds on " + std::to_string(o.jobs) + " jobs, about " +
            workflow::duration_text(std::max(0.0, total - spent)) + " more");
      }
    }
    return r;
  });
  for (int i = 0; i < m.seeds * n_settings; ++i)
    rows[static_cast<std::size_t>(i % n_settings)].runs[static_cast<std::size_t>(i / n_settings)] =
        done[static_cast<std::size_t>(i)];

  const auto phi_of = [](const RunResult& r) { return r.phi; };
  const auto z_of = [](const RunResult& r) { return r.z; };
  const auto var_of = [](const RunResult& r) { return r.z_var; };
  const json ref_normal = tail_fits(ref, true), ref_tangential = tail_fits(ref, false);
  auto summarise = [&](const std::vector<RunResult>& runs) {
    json s;
    s["wall_time_s"] = mean_sd(column(runs, [](const RunResult& r) { return r.wall; })).mean;
    s["cpu_time_s"] = mean_sd(column(runs, [](const RunResult& r) { return r.cpu; })).mean;
    s["steps"] = mean_sd(column(runs, [](const RunResult& r) { return r.steps; })).mean;
    s["particle_steps_integrated"] = mean_sd(column(runs, [](const RunResult& r) { return r.integrated; })).mean;
    s["particle_steps_skipped"] =
        mean_sd(column(runs, [](const RunResult& r) { return r.skipped_flight + r.skipped_sleeping; })).mean;
    s["skip_factor"] = mean_sd(column(runs, [](const RunResult& r) { return r.skip_factor; })).mean;
    s["converged"] = std::all_of(runs.begin(), runs.end(), [](const RunResult& r) { return r.converged; });
    s["volume_fraction"] = to_json(quantity_error(column(runs, phi_of), column(ref, phi_of)));
    s["coordination_number"] = to_json(quantity_error(column(runs, z_of), column(ref, z_of)));
    s["coordination_variance"] = to_json(quantity_error(column(runs, var_of), column(ref, var_of)));
    const json fn = tail_fits(runs, true), ft = tail_fits(runs, false);
    s["normal_force_tails"] = fn;
    s["tangential_force_tails"] = ft;
    s["normal_force_tail_error"] = tail_error(fn, ref_normal);
    s["tangential_force_tail_error"] = tail_error(ft, ref_tangential);
    const double score =
        error_score(s["volume_fraction"]["delta"].get<double>(), s["coordination_number"]["delta"].get<double>());
    s["error_score"] = score;
    json per_seed = json::array();
    for (const auto& r : runs) {
      json j = to_json(r);
      j.erase("normal_force_samples");
      j.erase("tangential_force_samples");
      per_seed.push_back(j);
    }
    s["runs"] = per_seed;
    return s;
  };
  for (auto& row : rows) {
    row.summary = summarise(row.runs);
    scene::SceneConfig c = base;
    for (const auto& st : row.setting->sets) scene::apply_override(c, st);
    scene::resolve(c);
    row.summary["collision_error"] = collision_error(c);
    row.summary["error_score_with_collision"] =
        error_score_with_collision(row.summary["error_score"].get<double>(),
                                   row.summary["collision_error"]["max_relative_delta_restitution"].get<double>());
  }
  const json ref_summary = summarise(ref);

  // Pareto fronts in (mean CPU time, error score): on the packing errors alone, and with the collision error.
  for (const char* score : {"error_score", "error_score_with_collision"}) {
    std::vector<double> cost, value;
    for (const auto& row : rows) {
      cost.push_back(row.summary["cpu_time_s"].get<double>());
      value.push_back(row.summary[score].get<double>());
    }
    const std::vector<bool> front = pareto_front(cost, value);
    for (std::size_t k = 0; k < rows.size(); ++k)
      rows[k].summary[std::string(score) == "error_score" ? "pareto" : "pareto_with_collision"] = bool(front[k]);
  }

  // The paper's case a at N = 1000 with the defaults: the skip factor against a full run (whose work is counted,
  // not run: a full case a would integrate ~1e10 particle-steps), and the wall time a full run would take at the
  // cost per integrated particle-step measured in the bench's full runs (so not when --rows leaves them out).
  json case_a;
  const auto full_row =
      std::find_if(rows.begin(), rows.end(), [](const Row& r) { return r.setting->name == "full"; });
  if (m.case_a && full_row != rows.end()) {
    const RunResult a = run_one(scene::SceneConfig{}, {}, 1, "top", made_by);
    say("  case a (N = 1000) seed 1: " + fmt("%.2f", a.wall) + " s");
    const json& full = full_row->summary;  // sleep and flight off at the default dt
    const double cost = full["cpu_time_s"].get<double>() / full["particle_steps_integrated"].get<double>();
    const double full_work = a.integrated + a.skipped_flight + a.skipped_sleeping;
    case_a = {{"particles", 1000},
              {"seed", 1},
              {"wall_time_s", a.wall},
              {"cpu_time_s", a.cpu},
              {"steps", a.steps},
              {"particle_steps_integrated", a.integrated},
              {"particle_steps_full_equivalent", full_work},
              {"skip_factor", a.skip_factor},
              {"full_cpu_time_estimate_s", cost * full_work},
              {"time_ratio_estimate", cost * full_work / a.cpu},
              {"full_cost_per_particle_step_s", cost},
              {"volume_fraction", a.phi},
              {"coordination_number", a.z}};
  }

  // Output.
  scene::SceneConfig resolved = base;
  scene::resolve(resolved);
  json out;
  out["version"] = made_by.version;
  out["git_revision"] = made_by.git_revision;
  out["matrix"] = p.name;
  out["quick"] = o.quick;
  out["seeds"] = m.seeds;
  out["scene"] = scene::to_json(resolved);
  out["scene_overrides"] = m.scene;
  for (const auto& s : o.sets) out["scene_overrides"].push_back(s);
  out["reference_overrides"] = m.reference;
  out["phi_reading"] = m.phi_reading;
  out["error_definition"] =
      "delta = mean over seeds (setting) - mean over seeds (reference), standard error from the seed spread; "
      "mean_paired_abs_delta = mean over seeds of |setting - reference| for the same seed; force tails fitted to "
      "the samples pooled over seeds; error_score = max(|delta phi|/0.005, |delta Z|/0.05); "
      "error_score_with_collision = max(error_score, max relative |delta e| over 2-10 m/s / 0.02)";
  out["goals"] = {
      {"volume_fraction", phi_goal}, {"coordination_number", z_goal}, {"relative_restitution", restitution_goal}};
  out["reference"] = ref_summary;
  out["reference"]["normal_force_tails"] = ref_normal;
  out["not_applicable"] = {
      {"threads", "the engine runs on one core (no threaded force loop); the thread count is not a setting"},
      {"reduced_stiffness", has_stiffness_key() ? "rows stiffness/k (" + stiffness_key + ")"
                                                : "pending: no scene key for the rescaling rule of E exists yet"}};
  json settings = json::array();
  for (const auto& row : rows) {
    json j = row.summary;
    j["name"] = row.setting->name;
    j["description"] = row.setting->what;
    j["overrides"] = row.setting->sets;
    j["default"] = row.setting->is_default;
    settings.push_back(j);
  }
  out["settings"] = settings;
  if (!case_a.is_null()) out["case_a"] = case_a;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  out["peak_rss_kb"] = ru.ru_maxrss;

  // The table (terminal and Markdown).
  std::ostringstream md;
  md << "| setting | cpu s | wall s | steps | integrated | skipped | skip × | φ | Δφ ± se [paired se] | Z | ΔZ ± se "
        "[paired se] | Δ var Z | Δθ_n | "
        "Δβ_n | Δe (2–10 m/s) | score | score with Δe | Pareto | Pareto with Δe | default |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto line = [&](const std::string& name, const json& s, bool is_ref) {
    const auto& ph = s["volume_fraction"];
    const auto& zz = s["coordination_number"];
    auto tail = [&](const char* k) {
      const auto& e = s["normal_force_tail_error"];
      return e.contains(k) ? fmt("%+.3f", e[k]["delta"].get<double>()) : std::string(is_ref ? "0" : "n/a");
    };
    md << "| " << name << " | " << fmt("%.3f", s["cpu_time_s"].get<double>()) << " | "
       << fmt("%.2f", s["wall_time_s"].get<double>()) << " | " << fmt("%.3g", s["steps"].get<double>()) << " | "
       << fmt("%.3g", s["particle_steps_integrated"].get<double>()) << " | "
       << fmt("%.3g", s["particle_steps_skipped"].get<double>()) << " | " << fmt("%.0f", s["skip_factor"].get<double>())
       << " | " << fmt("%.4f", ph["mean"].get<double>()) << " | " << fmt("%+.4f", ph["delta"].get<double>()) << " ± "
       << fmt("%.4f", ph["delta_standard_error"].get<double>()) << " ["
       << fmt("%.4f", ph["paired_standard_error"].get<double>()) << "] | " << fmt("%.3f", zz["mean"].get<double>())
       << " | " << fmt("%+.3f", zz["delta"].get<double>()) << " ± "
       << fmt("%.3f", zz["delta_standard_error"].get<double>()) << " ["
       << fmt("%.3f", zz["paired_standard_error"].get<double>()) << "] | "
       << fmt("%+.3f", s["coordination_variance"]["delta"].get<double>()) << " | " << tail("theta") << " | "
       << tail("beta") << " | "
       << (s.contains("collision_error") ? fmt("%.4f", s["collision_error"]["max_abs_delta_restitution"].get<double>())
                                         : std::string("-"))
       << " | " << (is_ref ? std::string("-") : fmt("%.2f", s["error_score"].get<double>())) << " | "
       << (is_ref ? std::string("-") : fmt("%.2f", s["error_score_with_collision"].get<double>())) << " | "
       << (is_ref ? "ref" : (s["pareto"].get<bool>() ? "**P**" : "")) << " | "
       << (is_ref ? "ref" : (s["pareto_with_collision"].get<bool>() ? "**P**" : "")) << " | "
       << (s.value("default", false) ? "**D**" : "") << " |\n";
  };
  line("reference", out["reference"], true);
  for (const auto& s : out["settings"]) line(s["name"].get<std::string>(), s, false);
  std::ostringstream doc;
  doc << "# adem bench (matrix " << p.name << ", " << (o.quick ? "quick" : "full") << ", " << m.seeds << " seeds)\n\n";
  doc << "Scene overrides:";
  for (const auto& s : out["scene_overrides"]) doc << " `" << s.get<std::string>() << "`";
  doc << "; reference:";
  for (const auto& s : m.reference) doc << " `" << s << "`";
  doc << ".\n\nφ in the " << m.phi_reading
      << " reading of the slab (docs/analysis.md, \"The four readings\").\n\nError: "
      << out["error_definition"].get<std::string>() << ". P = on the Pareto front of (CPU time, "
      << "error score), on the packing errors alone and with the collision error; D = the defaults. Threads: not "
      << "applicable (one core). Reduced stiffness: " << out["not_applicable"]["reduced_stiffness"].get<std::string>()
      << ".\n\n";
  doc << md.str();
  if (!case_a.is_null())
    doc << "\nPaper case a (N = 1000, seed 1, defaults): cpu " << fmt("%.2f", case_a["cpu_time_s"].get<double>())
        << " s (wall " << fmt("%.2f", case_a["wall_time_s"].get<double>()) << " s), "
        << fmt("%.3g", case_a["particle_steps_integrated"].get<double>()) << " particle-steps integrated, "
        << fmt("%.0f", case_a["skip_factor"].get<double>()) << "× fewer than a full run; a full run estimated at "
        << fmt("%.3g", case_a["full_cpu_time_estimate_s"].get<double>()) << " s of CPU (at the cost per particle-step "
        << "of the full rows): time ratio " << fmt("%.0f", case_a["time_ratio_estimate"].get<double>()) << "×.\n";
  io::write_text_atomically(dir / "bench.json", out.dump(2) + "\n");
  io::write_text_atomically(dir / "bench.md", doc.str());
  report.table(doc.str() + "wrote " + dir.string() + "/{bench.json,bench.md}\n");
  return out;
}

// `--matrix both` (the sticking and the rebounding scene) and `--matrix all` (also the dense one): two fronts over
// the settings every matrix has; the defaults must be accurate where impacts stick at first contact, where they
// rebound, and where a captured particle rolls into place.
// - The worst-case front: a setting's combined score is the largest of its scores with the collision error (each
//   scene's packing errors, and the restitution of its material), its cost the sum of its mean CPU times in the
//   scenes; dominance in (summed cost, worst score).
// - The per-scene front: the scenes' costs and scores are separate objectives (2 per scene); a setting dominates
//   another if it is no slower and no less accurate in every scene and strictly better in one of those. A setting
//   that is cheaper everywhere but less accurate in one regime is a trade-off here, not a better choice; and since
//   no CPU times of different scenes are added, the front holds for scenes timed on different days.
void write_combined(const std::string& name, const std::vector<std::pair<std::string, json>>& matrices,
                    const fs::path& dir, const io::Provenance& made_by, const Report& report) {
  struct Entry {
    std::string name;
    double cpu = 0.0, score = 0.0;
    std::vector<double> cpus, scores;  // per matrix, in the order of `matrices`
    bool is_default = false;
    bool pareto = false, pareto_per_scene = false;
  };
  std::vector<Entry> entries;
  for (const auto& a : matrices.front().second["settings"]) {
    Entry e{a["name"].get<std::string>(), 0.0, 0.0, {}, {}, a["default"].get<bool>(), false, false};
    for (const auto& [mname, mj] : matrices)
      for (const auto& b : mj["settings"])
        if (b["name"] == a["name"]) {
          const double sb = b["error_score_with_collision"].get<double>();
          const double cb = b["cpu_time_s"].get<double>();
          e.cpu += cb;
          e.score = std::max(e.score, sb);
          e.cpus.push_back(cb);
          e.scores.push_back(sb);
        }
    if (e.scores.size() == matrices.size()) entries.push_back(e);  // in every matrix
  }
  {
    std::vector<double> cost, score;
    std::vector<std::vector<double>> costs, scores;
    for (const auto& e : entries) {
      cost.push_back(e.cpu);
      score.push_back(e.score);
      costs.push_back(e.cpus);
      scores.push_back(e.scores);
    }
    const std::vector<bool> front = pareto_front(cost, score), per_scene = pareto_front_per_scene(costs, scores);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      entries[k].pareto = front[k];
      entries[k].pareto_per_scene = per_scene[k];
    }
  }
  // The scenes by their role: `settings` is the sticking scene.
  auto scene_of = [](const std::string& m) { return m == "settings" ? std::string("sticking") : m; };
  std::string names;
  for (const auto& [mname, mj] : matrices) names += (names.empty() ? "" : ", ") + mname;
  json out;
  out["version"] = made_by.version;
  out["git_revision"] = made_by.git_revision;
  out["matrix"] = name;
  out["matrices"] = json::array();
  for (const auto& [mname, mj] : matrices) out["matrices"].push_back(mname);
  out["definition"] =
      "settings run in every matrix; cpu_time_s = sum of the mean CPU times per run in the scenes "
      "(cpu_time_s_<scene>); error_score = max of the error_score_with_collision of the scenes "
      "(error_score_<scene>); pareto: not dominated in (cpu_time_s, error_score); pareto_per_scene: not dominated "
      "with every cpu_time_s_<scene> and error_score_<scene> a separate objective";
  json rows = json::array();
  std::ostringstream md;
  md << "# adem bench (matrices " << names << ": the combined front)\n\n"
     << "Settings run in every scene. Cost: the sum of the mean CPU times per run in the scenes; score: the "
        "largest of the scores with the collision error (<matrix>/bench.md). P = on the worst-case front of "
        "(summed cost, largest score); P/scene = on the per-scene front (each scene's CPU time and score a "
        "separate objective); D = the defaults.\n\n"
     << "| setting |";
  for (const auto& [mname, mj] : matrices) md << " cpu s, " << scene_of(mname) << " |";
  md << " cpu s (sum) |";
  for (const auto& [mname, mj] : matrices) md << " score, " << scene_of(mname) << " |";
  md << " combined score | Pareto | Pareto per scene | default |\n|---|";
  for (std::size_t i = 0; i < 2 * matrices.size(); ++i) md << "---|";
  md << "---|---|---|---|---|\n";
  for (const auto& e : entries) {
    json r = {{"name", e.name},
              {"cpu_time_s", e.cpu},
              {"error_score", e.score},
              {"pareto", e.pareto},
              {"pareto_per_scene", e.pareto_per_scene},
              {"default", e.is_default}};
    md << "| " << e.name << " |";
    for (std::size_t i = 0; i < matrices.size(); ++i) {
      r["cpu_time_s_" + scene_of(matrices[i].first)] = e.cpus[i];
      md << " " << fmt("%.3f", e.cpus[i]) << " |";
    }
    md << " " << fmt("%.3f", e.cpu) << " |";
    for (std::size_t i = 0; i < matrices.size(); ++i) {
      r["error_score_" + scene_of(matrices[i].first)] = e.scores[i];
      md << " " << fmt("%.2f", e.scores[i]) << " |";
    }
    md << " " << fmt("%.2f", e.score) << " | " << (e.pareto ? "**P**" : "") << " | "
       << (e.pareto_per_scene ? "**P/scene**" : "") << " | " << (e.is_default ? "**D**" : "") << " |\n";
    rows.push_back(r);
  }
  out["settings"] = rows;
  io::write_text_atomically(dir / "bench.json", out.dump(2) + "\n");
  io::write_text_atomically(dir / "bench.md", md.str());
  report.table("\n" + md.str() + "wrote " + dir.string() + "/{bench.json,bench.md}\n");
}

}  // namespace

void run(const Options& o, const io::Provenance& made_by, const Report& report) {
  if (o.out.empty()) throw InputError("out", "is required (the output directory)");
  const std::vector<std::string> single = {"settings", "rebound", "dense", "corner"};
  const bool is_single = std::find(single.begin(), single.end(), o.matrix) != single.end();
  if (!is_single && o.matrix != "both" && o.matrix != "all")
    throw InputError("matrix",
                     "unknown matrix '" + o.matrix +
                         "' (allowed: settings, rebound, dense, corner, both, all; scaling is bench/scaling.sh)");
  if (o.seeds != -1 && (o.seeds < 1 || o.seeds > 2000))
    throw InputError("seeds", "must be in [1, 2000], got " + std::to_string(o.seeds));
  if (o.jobs < 1 || o.jobs > 64) throw InputError("jobs", "must be in [1, 64], got " + std::to_string(o.jobs));
  if (is_single) {
    Prepared p = prepare(o, o.matrix);
    run_matrix(o, made_by, report, p, o.out);
    return;
  }
  // `all` runs the dense scene first, then the two of `both`; each scene's table is written when it is done.
  const std::vector<std::string> names = o.matrix == "both" ? std::vector<std::string>{"settings", "rebound"}
                                                            : std::vector<std::string>{"dense", "settings", "rebound"};
  std::vector<Prepared> prepared;
  for (const auto& n : names) prepared.push_back(prepare(o, n));  // every matrix validated before any run
  const fs::path dir = o.out;
  std::vector<std::pair<std::string, json>> results;
  for (auto& p : prepared) results.emplace_back(p.name, run_matrix(o, made_by, report, p, dir / p.name));
  // The sticking scene first in the combined table, as in `both`.
  std::stable_sort(results.begin(), results.end(),
                   [&](const auto& x, const auto& y) { return (x.first == "settings") > (y.first == "settings"); });
  write_combined(o.matrix, results, dir, made_by, report);
}

}  // namespace adem::bench
