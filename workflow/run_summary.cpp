#include "workflow/run_summary.hpp"

#include <cmath>
#include <cstdio>

#include "analysis/packing.hpp"
#include "analysis/scene_packing.hpp"
#include "analysis/profile.hpp"
#include "analysis/structure.hpp"
#include "dem/common/check.hpp"
#include "dem/scene/energy.hpp"

namespace adem::workflow {

namespace {

// FNV-1a over the bytes of every landed particle's position, velocity and spin: equal digests mean
// bit-identical final states (determinism and resume checks).
std::string state_digest(const scene::Deposition& dep) {
  const auto& p = dep.particles();
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const Vec3& v) {
    const auto* b = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t k = 0; k < 3 * sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.state[i] == core::State::active || p.state[i] == core::State::sleeping) {
      mix(p.x[i]);
      mix(p.v[i]);
      mix(p.w[i]);
    }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

nlohmann::json run_summary(const scene::Deposition& dep, double wall_time_s, const io::Provenance& prov) {
  const auto& cfg = dep.config();
  const auto& st = dep.stats();
  const auto contacts = dep.contacts();
  std::int64_t floor_contacts = 0, necks = 0;
  for (const auto& c : contacts) {
    if (c.j < 0) ++floor_contacts;
    if (c.overlap < 0) ++necks;
  }
  nlohmann::json s;
  s["version"] = prov.version;
  s["git_revision"] = prov.git_revision;
  s["seed"] = cfg.run.seed;
  s["converged"] = dep.converged();
  s["particles"] = dep.released();
  s["contacts"] = contacts.size();
  s["floor_contacts"] = floor_contacts;
  s["tensile_necks"] = necks;
  // Structure, with the analysis's definitions (docs/analysis.md): φ in the slab 0.3h–0.8h, geometric Z of the
  // slab particles (the paper's), and the force-bearing Z from the contact list.
  const analysis::Packing packing = analysis::packing_of(dep);
  if (packing.size() > 0) {
    const auto co = analysis::coordination(packing);
    s["packing_height"] = analysis::packing_height(packing);
    s["volume_fraction"] = analysis::slab_volume_fraction(packing);
    s["coordination_number"] = co.mean;
    s["coordination_variance"] = co.variance;
    s["coordination_force_bearing"] = co.force_bearing.mean;
    // φ and Z by every reading of the slab (docs/analysis.md, "Profiles and the readings of the slab"), flat so
    // that sweeps merge them as columns: volume_fraction_<reading>, coordination_number_<reading>; a reading a
    // thin packing does not have is null.
    const analysis::ProfileAnalysis pa = analysis::analyse_profile(packing, co.per_particle, analysis::default_slab_lo,
                                                                   analysis::default_slab_hi);
    for (analysis::Reading r : analysis::all_readings) {
      const analysis::SlabReading& sr = pa.reading(r);
      s[analysis::volume_fraction_key(r)] = sr.available ? nlohmann::json(sr.phi) : nlohmann::json(nullptr);
      s[analysis::coordination_key(r)] = sr.available ? nlohmann::json(sr.coordination) : nlohmann::json(nullptr);
    }
    const analysis::SlabReading& bulk = pa.reading(analysis::Reading::bulk);
    s["volume_fraction_bulk_error"] = bulk.available ? nlohmann::json(bulk.phi_error) : nlohmann::json(nullptr);
    const double d = pa.profile.diameter;
    s["top_zone_over_d"] = pa.plateau.found ? nlohmann::json(pa.top_zone / d) : nlohmann::json(nullptr);
    s["surface_height"] = pa.surface.mean;
  }
  s["adhesion_parameter"] = scene::adhesion_parameter(cfg);
  // The paper's ΔU (Sec. 2.2) over the release height H: below 4 % the impact speed is U0 and Ad is the impact's.
  s["gravity_velocity_increment"] = scene::gravity_velocity_increment(cfg.deposition);
  // The other two groups that, with Ad, fix the packing (docs/deposition.md, "Gravity and the 50 µm packings").
  s["elastic_group"] = scene::elastic_group(cfg);
  if (const double b = scene::weight_number(cfg); std::isfinite(b)) s["weight_number"] = b;
  s["simulated_time_s"] = dep.time();
  s["time_step_s"] = dep.time_step();
  const core::SleepRule& sr = dep.sleep_rule();
  s["sleep_rule"] = {{"speed_m_s", sr.speed}, {"quiet_time_s", sr.quiet_time}, {"wake_force_n", sr.wake_force}};
  s["wall_time_s"] = wall_time_s;
  s["steps"] = st.steps;
  s["kinetic_energy_j"] = dep.kinetic_energy();
  // The energy budget (docs/deposition.md): every term in J, the residual relative to the injected energy.
  if (cfg.run.energy_budget) s["energy"] = scene::to_json(dep.energy());
  s["state_digest"] = state_digest(dep);
  const auto& ts = dep.time_scales();
  s["time_scales_s"] = {{"collision", ts.collision}, {"normal", ts.normal}, {"jkr", ts.jkr},
                        {"sliding", ts.sliding},     {"rolling", ts.rolling}, {"twisting", ts.twisting},
                        {"stability_limit", ts.stability_limit}};
  const scene::WakeStats& ws = dep.wake_stats();
  static_assert(scene::WakeStats::bins == 8, "the decades below");
  const double full = static_cast<double>(st.particle_steps) + st.flight_steps_skipped + st.sleeping_steps_skipped;
  s["work"] = {{"particle_steps_integrated", st.particle_steps},
               {"particle_steps_skipped_flight", st.flight_steps_skipped},
               {"particle_steps_skipped_sleeping", st.sleeping_steps_skipped},
               {"particle_steps_full_equivalent", full},
               {"skip_factor", st.particle_steps > 0 ? full / static_cast<double>(st.particle_steps) : 0.0},
               {"contact_evaluations", st.contact_evaluations},
               {"pair_checks", st.pair_checks},
               {"list_builds", st.list_builds},
               {"list_patches", dep.list_patches()},  // (run.patch_lists; counted from the resume)
               {"sleeps", st.sleeps},
               {"wake_ups", st.wake_ups},
               {"wake_ups_by", {{"contact_made", ws.by_contact_made},
                                {"contact_broken", ws.by_contact_broken},
                                {"force_change", ws.by_force}}},
               {"wake_displacement_r_p",
                {{"decades", {"<1e-6", "1e-6..1e-5", "1e-5..1e-4", "1e-4..1e-3", "1e-3..1e-2", "1e-2..0.1", "0.1..1", ">=1"}},
                 {"counts", std::vector<std::int64_t>(std::begin(ws.displacement), std::end(ws.displacement))}}},
               {"rigid_flights", st.rigid_flights},
               {"steps_jumped", st.time_jumps},
               {"threaded_passes", dep.threaded_passes()},
               // simulated time integrated per step in units of time_step_s (> 1: the adaptive step)
               {"mean_step_ratio", dep.mean_step_ratio()}};
  s["config"] = scene::to_json(cfg);
  return s;
}

void print_run_summary(const nlohmann::json& s, const std::filesystem::path& dir) {
  std::printf("deposited %lld particles (%s), %lld contacts\n", s["particles"].get<long long>(),
              s["converged"].get<bool>() ? "at rest" : "NOT at rest: time limit", s["contacts"].get<long long>());
  if (s.contains("volume_fraction"))
    std::printf("  volume fraction %.4f   coordination number %.3f   (Ad = %.3g)\n", s["volume_fraction"].get<double>(),
                s["coordination_number"].get<double>(), s["adhesion_parameter"].get<double>());
  if (s.contains("volume_fraction_surface")) {
    auto val = [&](const char* k) { return s[k].is_number() ? s[k].get<double>() : std::nan(""); };
    std::printf("  phi by reading: top %.4f  surface %.4f  equivalent %.4f  bulk %.4f +- %.4f  (top zone %.1f d)\n",
                val("volume_fraction_top"), val("volume_fraction_surface"), val("volume_fraction_equivalent"),
                val("volume_fraction_bulk"), val("volume_fraction_bulk_error"), val("top_zone_over_d"));
  }
  const auto& w = s["work"];
  const double ratio = w.contains("mean_step_ratio") ? w["mean_step_ratio"].get<double>() : 1.0;
  std::string adaptive;
  if (s["config"]["run"].value("max_step_ratio", 1.0) > 1.0)
    adaptive.append(" (adaptive: ").append(check::format_value(ratio)).append(" x on average)");
  std::printf("  %lld steps of %.3g s%s, %.3g s simulated, wall %.2f s\n", s["steps"].get<long long>(),
              s["time_step_s"].get<double>(), adaptive.c_str(), s["simulated_time_s"].get<double>(),
              s["wall_time_s"].get<double>());
  std::printf("  particle-steps integrated %.3g, skipped: flight %.3g, sleeping %.3g (x%.0f fewer)\n",
              w["particle_steps_integrated"].get<double>(), w["particle_steps_skipped_flight"].get<double>(),
              w["particle_steps_skipped_sleeping"].get<double>(), w["skip_factor"].get<double>());
  if (s.contains("energy")) {
    const auto& e = s["energy"];
    std::printf("  energy injected %.4g J, dissipated %.4g J, now %.4g J: budget residual %.2e of injected\n",
                e["injected"].get<double>(), e["dissipated"]["total"].get<double>(), e["total_now"].get<double>(),
                e["relative_residual"].get<double>());
  }
  std::printf("  wrote %s/{packing.h5,packing.xdmf,summary.json}\n", dir.c_str());
}

}  // namespace adem::workflow
