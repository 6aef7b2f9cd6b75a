#include "analysis/report.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/common/format.hpp"

namespace adem::analysis {

namespace {

using nlohmann::json;

// JSON has no infinity: an open upper range end is written as null.
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

using common::printf_string;

json tail_json(const TailFits& t) {
  json j;
  j["small_f"] = {{"range", {t.small_range.lo, finite_or_null(t.small_range.hi)}},
                  {"automatic", t.small_automatic},
                  {"fit", to_json(t.small)},
                  {"pure_power_law", to_json(t.small_pure)}};
  j["large_f"] = {{"range", {t.large_range.lo, finite_or_null(t.large_range.hi)}},
                  {"automatic", t.large_automatic},
                  {"fit", to_json(t.large)},
                  {"pure_exponential", to_json(t.large_pure)}};
  j["theta"] = t.small.ok ? json(t.small.theta) : json(nullptr);
  j["theta_error"] = t.small.ok ? json(t.small.theta_error) : json(nullptr);
  j["beta"] = t.large.ok ? json(t.large.rate) : json(nullptr);
  j["beta_error"] = t.large.ok ? json(t.large.rate_error) : json(nullptr);
  return j;
}

json distribution_json(const ForceDistribution& d, bool with_fits) {
  json j;
  j["available"] = d.available;
  if (!d.available) {
    j["note"] = d.note;
    return j;
  }
  j["mean_magnitude"] = d.mean_magnitude;
  j["samples"] = d.values.size();
  if (with_fits) j["fits"] = tail_json(d.fits);
  return j;
}

// The definition of each reading, in the words of docs/analysis.md.
std::string reading_definition(Reading r, double lo, double hi) {
  const std::string slab = printf_string("slab [%.3g h, %.3g h]", lo, hi);
  switch (r) {
    case Reading::top: return "h = max(z_i + r_i), the top of the highest sphere; " + slab;
    case Reading::surface:
      return "h = mean of the height map H(x, y) = max_i (z_i + sqrt(r_i^2 - rho_i^2)), 0 where only the floor is "
             "below; " + slab;
    case Reading::equivalent:
      return "h = V / (Lx Ly phi_bulk), V the particle volume above the floor (the height of a uniform bulk block "
             "holding it); " + slab;
    case Reading::bulk: return "phi over the bulk plateau [z_a, z_b] of the profile";
  }
  return "";
}

// A length in m and in mean diameters, or null when it is not defined (no plateau).
void put_length(json& j, const std::string& key, double v, double d, bool defined = true) {
  j[key] = defined ? json(v) : json(nullptr);
  j[key + "_over_d"] = defined ? json(v / d) : json(nullptr);
}

}  // namespace

namespace {
double reading_or_top(const json& r, const std::string& reading, const char* top) {
  if (r.contains(reading) && r.at(reading).is_number()) return r.at(reading).get<double>();
  if (r.contains(top) && r.at(top).is_number()) return r.at(top).get<double>();
  return std::nan("");
}
}  // namespace

double figure_volume_fraction(const json& record) {
  return reading_or_top(record, volume_fraction_key(figure_reading), "volume_fraction");
}
double figure_coordination(const json& record) {
  return reading_or_top(record, coordination_key(figure_reading), "coordination_number");
}

json readings_json(const ProfileAnalysis& p) {
  const double d = p.profile.diameter;
  json j;
  for (const Reading r : all_readings) {
    const SlabReading& s = p.reading(r);
    json e;
    e["definition"] = reading_definition(r, p.slab_lo, p.slab_hi);
    e["available"] = s.available;
    if (!s.available) {
      e["note"] = s.note;
    } else {
      if (r != Reading::bulk) put_length(e, "height", s.height, d);
      e["slab"] = {s.slab.lo, s.slab.hi};
      e["slab_over_d"] = {s.slab.lo / d, s.slab.hi / d};
      e["volume_fraction"] = s.phi;
      if (r == Reading::bulk) e["volume_fraction_error"] = s.phi_error;
      e["coordination_number"] = s.coordination;
      e["slab_particles"] = s.particles;
    }
    j[to_string(r)] = e;
  }
  return j;
}

json profile_json(const ProfileAnalysis& p) {
  const double d = p.profile.diameter;
  const ProfileOptions& o = p.options;
  const Plateau& pl = p.plateau;
  json j;
  put_length(j, "height", p.profile.height, d);
  put_length(j, "bin_width", p.profile.bin_width, d);
  j["bins"] = p.profile.phi.size();
  json s;
  put_length(s, "mean_height", p.surface.mean, d);
  put_length(s, "roughness", p.surface.roughness, d);
  s["covered_fraction"] = p.surface.covered;
  s["grid"] = {p.surface.nx, p.surface.ny};
  s["grid_spacing_over_d"] = o.surface_grid_d;
  j["surface"] = s;
  json b;
  b["found"] = pl.found;
  if (!pl.found) b["note"] = pl.note;
  put_length(b, "start", pl.extent.lo, d);
  put_length(b, "end", pl.extent.hi, d);
  b["volume_fraction"] = pl.found ? json(pl.phi) : json(nullptr);
  b["volume_fraction_error"] = pl.found ? json(pl.phi_error) : json(nullptr);
  b["blocks"] = pl.blocks;
  put_length(b, "block_width", pl.block_width, d, pl.found);
  b["window_over_d"] = o.plateau_window_d;
  b["tolerance"] = o.plateau_tolerance;
  b["min_extent_over_d"] = o.plateau_min_extent_d;
  j["plateau"] = b;
  j["particle_volume"] = p.particle_volume;
  put_length(j, "equivalent_height", p.equivalent_height, d, pl.found);
  put_length(j, "half_density_height", p.half_density_height, d, pl.found);
  put_length(j, "top_zone", p.top_zone, d, pl.found);
  put_length(j, "top_zone_below_surface", p.top_zone_below_surface, d, pl.found);
  return j;
}

PackingAnalysis analyze(const Packing& p, const AnalysisOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  PackingAnalysis a;
  a.particles = p.size();
  a.box_x = p.box_x;
  a.box_y = p.box_y;
  a.periodic_x = p.periodic_x;
  a.periodic_y = p.periodic_y;
  a.diameter = mean_diameter(p);
  a.height = packing_height(p);
  a.slab = slab_bounds(p, o.slab_lo, o.slab_hi);
  a.coordination = coordination(p, {o.slab_lo, o.slab_hi, o.contact_tolerance});
  a.profile = analyse_profile(p, a.coordination.per_particle, o.slab_lo, o.slab_hi, o.profile);
  a.reading = o.reading;
  const SlabReading& chosen = a.profile.reading(o.reading);
  if (!chosen.available)
    throw InputError("phi_reading", std::string("the ") + to_string(o.reading) +
                                        " reading needs a bulk plateau and this packing has none: " +
                                        a.profile.plateau.note + " (choose top or surface)");
  a.volume_fraction = chosen.phi;
  a.coordination_number = chosen.coordination;
  a.rdf = radial_distribution(p, {o.slab_lo, o.slab_hi, o.rdf_bin_width_d, o.rdf_r_max_d});
  for (std::size_t b = 0; b < a.rdf.r.size(); ++b)
    if (a.rdf.r[b] >= 0.5 * a.diameter && a.rdf.r[b] <= 1.5 * a.diameter && a.rdf.g[b] > a.rdf_peak_g) {
      a.rdf_peak_g = a.rdf.g[b];
      a.rdf_peak_r = a.rdf.r[b];
    }
  a.forces = analyse_forces(p, o.forces);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

json to_json(const GammaFit& f) {
  json j;
  j["ok"] = f.ok;
  j["range"] = {f.lo, finite_or_null(f.hi)};
  j["samples"] = f.samples;
  if (!f.ok) {
    j["note"] = f.note;
    return j;
  }
  j["theta"] = f.theta;
  j["theta_error"] = f.theta_error;
  j["rate"] = f.rate;
  j["rate_error"] = f.rate_error;
  j["correlation"] = f.correlation;
  j["fraction"] = f.fraction;
  j["log_norm"] = f.log_norm;
  return j;
}

json to_json(const PhiFit& f) {
  json j;
  j["model"] = "phi_rcp - phi = alpha * Ad^lambda";
  j["ok"] = f.ok;
  j["points"] = f.points;
  if (!f.ok) {
    j["note"] = f.note;
    return j;
  }
  j["alpha"] = f.alpha;
  j["alpha_error"] = f.alpha_error;
  j["lambda"] = f.lambda;
  j["lambda_error"] = f.lambda_error;
  j["phi_rcp"] = f.phi_rcp;
  j["phi_rcp_free"] = f.phi_rcp_free;
  if (f.phi_rcp_free) j["phi_rcp_error"] = f.phi_rcp_error;
  j["rms_residual"] = f.rms;
  return j;
}

json to_json(const ZFit& f) {
  json j;
  j["model"] = "Z = a - b * log10(Ad)";
  j["ok"] = f.ok;
  j["points"] = f.points;
  if (!f.ok) {
    j["note"] = f.note;
    return j;
  }
  j["a"] = f.a;
  j["a_error"] = f.a_error;
  j["b"] = f.b;
  j["b_error"] = f.b_error;
  j["rms_residual"] = f.rms;
  return j;
}

json to_json(const PackingAnalysis& a) {
  json j;
  j["file"] = a.label;
  j["format"] = a.format;
  j["particles"] = a.particles;
  j["box"] = {a.box_x, a.box_y};
  j["periodic"] = {a.periodic_x, a.periodic_y};
  j["mean_diameter"] = a.diameter;
  j["height"] = a.height;
  j["slab"] = {a.slab.lo, a.slab.hi};
  j["phi_reading"] = to_string(a.reading);
  j["volume_fraction"] = a.volume_fraction;
  j["readings"] = readings_json(a.profile);
  j["profile"] = profile_json(a.profile);
  const CoordinationResult& c = a.coordination;
  json cj;
  cj["definition"] = "geometric: |x_i - x_j| < (r_i + r_j)(1 + tolerance), slab particles, floor excluded";
  cj["mean"] = c.mean;
  cj["variance"] = c.variance;
  cj["mean_all_particles"] = c.mean_all;
  cj["slab_particles"] = c.slab_particles;
  cj["contacts"] = c.contacts;
  cj["floor_contacts"] = c.floor_contacts;
  cj["distribution"] = c.distribution;
  json nf;
  nf["ok"] = c.normal_fit.ok;
  if (c.normal_fit.ok) {
    nf["mean"] = c.normal_fit.mean;
    nf["mean_error"] = c.normal_fit.mean_error;
    nf["variance"] = c.normal_fit.variance;
    nf["variance_error"] = c.normal_fit.variance_error;
    nf["amplitude"] = c.normal_fit.amplitude;
    nf["amplitude_error"] = c.normal_fit.amplitude_error;
    nf["points"] = c.normal_fit.points;
  } else {
    nf["note"] = c.normal_fit.note;
  }
  cj["normal_fit"] = nf;
  if (c.has_force_contacts) {
    const ForceBearing& fb = c.force_bearing;
    cj["force_bearing"] = {{"mean", fb.mean},           {"mean_all_particles", fb.mean_all},
                           {"contacts", fb.contacts},   {"necks", fb.necks},
                           {"floor_contacts", fb.floor_contacts}, {"distribution", fb.distribution}};
  } else {
    cj["force_bearing"] = nullptr;
  }
  j["coordination"] = cj;
  const NetworkStats& n = c.network;
  j["network"] = {{"fraction_z0", n.fraction_z0},
                  {"fraction_z1", n.fraction_z1},
                  {"fraction_z2", n.fraction_z2},
                  {"fraction_z3_plus", n.fraction_z3_plus},
                  {"edges", n.edges},
                  {"components", n.components},
                  {"largest_component", n.largest_component},
                  {"independent_loops", n.independent_loops},
                  {"floor_connected_fraction", n.floor_connected_fraction}};
  j["rdf"] = {{"bin_width", a.rdf.bin_width},
              {"bin_width_over_d", a.rdf.bin_width / a.diameter},
              {"r_max", a.rdf.r.empty() ? 0.0 : a.rdf.r.back() + 0.5 * a.rdf.bin_width},
              {"reference_particles", a.rdf.reference_particles},
              {"density", a.rdf.density},
              {"first_peak_r_over_d", a.rdf_peak_r / a.diameter},
              {"first_peak_g", a.rdf_peak_g}};
  json fj;
  fj["available"] = a.forces.available;
  if (a.forces.available) {
    fj["contacts"] = a.forces.contacts;
    fj["sign"] = "signed normal force: positive = attractive (the file's sign flipped)";
    fj["attractive_fraction"] = a.forces.attractive_fraction;
    fj["normal"] = distribution_json(a.forces.normal, true);
    fj["tangential"] = distribution_json(a.forces.tangential, true);
  } else {
    fj["note"] = a.forces.note;
  }
  j["forces"] = fj;
  if (a.adhesion_parameter) {
    j["adhesion_parameter"] = *a.adhesion_parameter;
    j["regime"] = to_string(regime(*a.adhesion_parameter));
  }
  // Names the deposition engine's summary.json uses, so summaries and analyses feed the same ensemble fit.
  j["coordination_number"] = a.coordination_number;
  j["analysis_seconds"] = a.seconds;
  return j;
}

std::string summary_table(const PackingAnalysis& a) {
  std::ostringstream s;
  const double d = a.diameter;
  const CoordinationResult& c = a.coordination;
  s << printf_string("%-22s %s (%s), %zu particles, box %.6g x %.6g m, periodic %s\n", "file", a.label.c_str(),
                     a.format.c_str(), a.particles, a.box_x, a.box_y,
                     a.periodic_x && a.periodic_y ? "x y" : a.periodic_x ? "x" : a.periodic_y ? "y" : "none");
  s << printf_string("%-22s %.6g m = %.4g d (top of the highest sphere)\n", "height h", a.height, a.height / d);
  s << printf_string("%-22s [%.4g, %.4g] m = [%.3g h, %.3g h], %zu particle centres\n", "slab", a.slab.lo, a.slab.hi,
                     a.slab.lo / a.height, a.slab.hi / a.height, c.slab_particles);
  s << printf_string("%-22s %.5f (%s reading; Z %.4f)\n", "volume fraction phi", a.volume_fraction,
                     to_string(a.reading), a.coordination_number);
  s << readings_table(a.profile);
  s << printf_string("%-22s %.4f (slab; variance %.4f); all particles %.4f; floor contacts %zu (not in Z)\n",
                     "coordination Z", c.mean, c.variance, c.mean_all, c.floor_contacts);
  if (c.normal_fit.ok)
    s << printf_string("%-22s mean %.4f +- %.4f, variance %.4f +- %.4f\n", "  normal fit of P(Z)", c.normal_fit.mean,
                       c.normal_fit.mean_error, c.normal_fit.variance, c.normal_fit.variance_error);
  else
    s << printf_string("%-22s %s\n", "  normal fit of P(Z)", c.normal_fit.note.c_str());
  std::string pz;
  const double ns = static_cast<double>(std::max<std::size_t>(c.slab_particles, 1));
  for (std::size_t k = 0; k < c.distribution.size(); ++k)
    if (c.distribution[k] > 0) pz += printf_string(" %zu:%.3f", k, static_cast<double>(c.distribution[k]) / ns);
  s << printf_string("%-22s%s\n", "  P(Z)", pz.c_str());
  if (c.has_force_contacts)
    s << printf_string("%-22s %.4f (slab); %zu contacts, %zu JKR necks (overlap < 0), %zu floor contacts\n",
                       "force-bearing Z", c.force_bearing.mean, c.force_bearing.contacts, c.force_bearing.necks,
                       c.force_bearing.floor_contacts);
  const NetworkStats& n = c.network;
  s << printf_string("%-22s Z=1 %.3f, Z=2 %.3f, Z>=3 %.3f; %zu loops (M-N+C), %zu clusters (largest %zu), %.3f "
                     "connected to the floor\n",
                     "network", n.fraction_z1, n.fraction_z2, n.fraction_z3_plus, n.independent_loops, n.components,
                     n.largest_component, n.floor_connected_fraction);
  s << printf_string("%-22s dr = %.3g d, r <= %.3g d, first peak g = %.3g at r = %.4g d\n", "g(r)",
                     a.rdf.bin_width / d, a.rdf.r.empty() ? 0.0 : (a.rdf.r.back() + 0.5 * a.rdf.bin_width) / d,
                     a.rdf_peak_g, a.rdf_peak_r / d);
  if (!a.forces.available) {
    s << printf_string("%-22s %s\n", "forces", a.forces.note.c_str());
  } else {
    s << printf_string("%-22s %zu contacts, %.3f attractive (paper sign)\n", "forces", a.forces.contacts,
                       a.forces.attractive_fraction);
    for (const auto* dist : {&a.forces.normal, &a.forces.tangential}) {
      const char* name = dist == &a.forces.normal ? "  normal |F_n|" : "  tangential |F_t|";
      if (!dist->available) {
        s << printf_string("%-22s %s\n", name, dist->note.c_str());
        continue;
      }
      const TailFits& t = dist->fits;
      std::string line = printf_string("mean %.4g N", dist->mean_magnitude);
      if (t.small.ok)
        line += printf_string("; theta = %.3f +- %.3f (f <= %.3g)", t.small.theta, t.small.theta_error, t.small_range.hi);
      else
        line += "; theta: " + t.small.note;
      if (t.large.ok)
        line += printf_string("; beta = %.3f +- %.3f (f >= %.3g)", t.large.rate, t.large.rate_error, t.large_range.lo);
      else
        line += "; beta: " + t.large.note;
      s << printf_string("%-22s %s\n", name, line.c_str());
      if (t.small_pure.ok && t.large_pure.ok)
        s << printf_string("%-22s theta = %.3f +- %.3f, beta = %.3f +- %.3f\n", "    (straight lines)",
                           t.small_pure.theta, t.small_pure.theta_error, t.large_pure.rate, t.large_pure.rate_error);
    }
  }
  if (a.adhesion_parameter)
    s << printf_string("%-22s %.4g (%s regime)\n", "adhesion parameter Ad", *a.adhesion_parameter,
                       to_string(regime(*a.adhesion_parameter)));
  s << printf_string("%-22s %.3g s\n", "analysis time", a.seconds);
  return s.str();
}

std::string readings_table(const ProfileAnalysis& p) {
  std::ostringstream s;
  const double d = p.profile.diameter;
  for (const Reading r : all_readings) {
    const SlabReading& x = p.reading(r);
    const char* label = r == all_readings.front() ? "phi readings" : "";
    if (!x.available) {
      s << printf_string("%-22s %-10s unavailable: %s\n", label, to_string(r), x.note.c_str());
      continue;
    }
    std::string phi = printf_string("%.4f", x.phi);
    if (r == Reading::bulk) phi += printf_string(" +- %.4f", x.phi_error);
    std::string where;
    switch (r) {
      case Reading::top: where = printf_string("h = %.4g d (top of the highest sphere)", x.height / d); break;
      case Reading::surface:
        where = printf_string("h = %.4g d (mean surface; roughness %.3g d", x.height / d, p.surface.roughness / d);
        if (p.surface.covered < 1.0)
          where += printf_string("; the floor shows at %.2g %% of it", 100.0 * (1.0 - p.surface.covered));
        where += ")";
        break;
      case Reading::equivalent: where = printf_string("h = %.4g d (V / (Lx Ly phi_bulk))", x.height / d); break;
      case Reading::bulk: where = "the bulk plateau"; break;
    }
    s << printf_string("%-22s %-10s %-16s Z %.3f  over [%.4g d, %.4g d], %s\n", label, to_string(r), phi.c_str(),
                       x.coordination, x.slab.lo / d, x.slab.hi / d, where.c_str());
  }
  if (p.plateau.found)
    s << printf_string("%-22s %.3g d = %.4g m above the plateau (h_top - z_b); the mean surface at z_b %+.3g d\n",
                       "top zone", p.top_zone / d, p.top_zone, p.top_zone_below_surface / d);
  else
    s << printf_string("%-22s unknown: no bulk plateau\n", "top zone");
  s << printf_string("%-22s %zu bins of %.3g d from the floor to h_top", "profile", p.profile.phi.size(),
                     p.profile.bin_width / d);
  if (p.plateau.found) s << printf_string("; half-density height %.4g d", p.half_density_height / d);
  s << "\n";
  return s.str();
}

std::string ensemble_table(const std::vector<EnsembleRun>& runs, const PhiFit& phi, const ZFit& z) {
  std::ostringstream s;
  s << printf_string("%-32s %10s %8s %8s  %s\n", "run", "Ad", "phi", "Z", "regime");
  for (const auto& r : runs)
    s << printf_string("%-32s %10.4g %8.4f %8.4f  %s\n", r.label.c_str(), r.adhesion, r.volume_fraction,
                       r.coordination, to_string(regime(r.adhesion)));
  if (phi.ok) {
    s << printf_string("phi_RCP - phi = alpha Ad^lambda: alpha = %.4f +- %.4f, lambda = %.4f +- %.4f, phi_RCP = %.4f",
                       phi.alpha, phi.alpha_error, phi.lambda, phi.lambda_error, phi.phi_rcp);
    s << (phi.phi_rcp_free ? printf_string(" +- %.4f", phi.phi_rcp_error) : std::string(" (fixed)"));
    s << printf_string(" (%zu runs, rms %.3g; paper 0.134 +- 0.005, 0.513 +- 0.016)\n", phi.points, phi.rms);
  } else {
    s << "phi(Ad) fit: " << phi.note << "\n";
  }
  if (z.ok)
    s << printf_string("Z = a - b log10(Ad): a = %.4f +- %.4f, b = %.4f +- %.4f (%zu runs, rms %.3g; paper 3.915, "
                       "1.113)\n",
                       z.a, z.a_error, z.b, z.b_error, z.points, z.rms);
  else
    s << "Z(Ad) fit: " << z.note << "\n";
  return s.str();
}

std::string pz_csv(const PackingAnalysis& a) {
  const CoordinationResult& c = a.coordination;
  const NormalFit& f = c.normal_fit;
  std::ostringstream s;
  s.precision(10);
  s << "z,count,probability,normal_fit,force_bearing_count,force_bearing_probability\n";
  const std::size_t kmax = std::max(c.distribution.size(), c.force_bearing.distribution.size()) + 1;
  const double ns = static_cast<double>(std::max<std::size_t>(c.slab_particles, 1));
  for (std::size_t k = 0; k < kmax; ++k) {
    const std::size_t n = k < c.distribution.size() ? c.distribution[k] : 0;
    const std::size_t m = k < c.force_bearing.distribution.size() ? c.force_bearing.distribution[k] : 0;
    double fit = 0.0;
    if (f.ok) {
      const double x = (static_cast<double>(k) - f.mean) / std::sqrt(f.variance);
      fit = f.amplitude * std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi * f.variance);
    }
    s << k << ',' << n << ',' << static_cast<double>(n) / ns << ',' << fit << ',' << m << ','
      << static_cast<double>(m) / ns << "\n";
  }
  return s.str();
}

std::string profile_csv(const PackingAnalysis& a) {
  const Profile& f = a.profile.profile;
  std::ostringstream s;
  s.precision(10);
  s << "z_m,z_over_d,z_over_h,z_lo_m,z_hi_m,phi,coordination,particles\n";
  for (std::size_t k = 0; k < f.phi.size(); ++k) {
    const double z = 0.5 * (f.lo[k] + f.hi[k]);
    s << z << ',' << z / f.diameter << ',' << z / f.height << ',' << f.lo[k] << ',' << f.hi[k] << ',' << f.phi[k]
      << ',' << f.coordination[k] << ',' << f.particles[k] << "\n";
  }
  return s.str();
}

std::string rdf_csv(const PackingAnalysis& a) {
  std::ostringstream s;
  s.precision(10);
  s << "r_m,r_over_d,g,error,pairs,expected_pairs\n";
  for (std::size_t b = 0; b < a.rdf.r.size(); ++b)
    s << a.rdf.r[b] << ',' << a.rdf.r[b] / a.diameter << ',' << a.rdf.g[b] << ',' << a.rdf.error[b] << ','
      << a.rdf.pairs[b] << ',' << a.rdf.expected_pairs[b] << "\n";
  return s.str();
}

std::string histogram_csv(const Histogram& h) {
  std::ostringstream s;
  s.precision(10);
  s << "lo,hi,centre,count,density,error\n";
  for (std::size_t b = 0; b < h.count.size(); ++b)
    s << h.lo[b] << ',' << h.hi[b] << ',' << h.centre[b] << ',' << h.count[b] << ',' << h.density[b] << ','
      << h.error[b] << "\n";
  return s.str();
}

std::string ensemble_csv(const std::vector<EnsembleRun>& runs) {
  std::ostringstream s;
  s.precision(10);
  s << "run,adhesion_parameter,volume_fraction,coordination_number,regime\n";
  for (const auto& r : runs)
    s << '"' << r.label << "\"," << r.adhesion << ',' << r.volume_fraction << ',' << r.coordination << ','
      << to_string(regime(r.adhesion)) << "\n";
  return s.str();
}

}  // namespace adem::analysis
