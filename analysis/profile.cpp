#include "analysis/profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dem/common/check.hpp"
#include "dem/common/error.hpp"

namespace adem::analysis {

namespace {

using check::format_value;

// Bin and window edges are computed as multiples of the step, not accumulated; a relative slack of 1e-9 keeps
// an edge that lands on h_top (a lattice of whole periods) from being lost to rounding.
constexpr double edge_slack = 1e-9;
// Blocks wider than 1 d enter the standard error of φ_bulk only while at least this many remain.
constexpr std::size_t min_blocks = 8;

// "2.5 d" with the diameter as the unit, for the notes.
std::string in_d(double z, double d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g d", z / d);
  return b;
}

}  // namespace

void validate(const ProfileOptions& o) {
  check::in_range("profile_bin", o.bin_width_d, 0.0, 1.0, true);
  check::in_range("surface_grid", o.surface_grid_d, 0.0, 1.0, true);
  check::in_range("plateau_start", o.plateau_start_d, 0.0, 1e3);
  check::in_range("plateau_window", o.plateau_window_d, 0.0, 10.0, true);
  check::in_range("plateau_tolerance", o.plateau_tolerance, 0.0, 1.0, true, true);
  check::in_range("plateau_min_extent", o.plateau_min_extent_d, o.plateau_window_d, 1e3);
}

const char* to_string(Reading r) {
  switch (r) {
    case Reading::top: return "top";
    case Reading::surface: return "surface";
    case Reading::equivalent: return "equivalent";
    case Reading::bulk: return "bulk";
  }
  return "?";
}

Reading parse_reading(const std::string& key, const std::string& text) {
  std::string allowed;
  for (const Reading r : all_readings) {
    if (text == to_string(r)) return r;
    allowed += std::string(allowed.empty() ? "" : ", ") + to_string(r);
  }
  throw InputError(key, "must be one of " + allowed + ", got '" + text + "'");
}

Profile volume_fraction_profile(const Packing& p, const std::vector<int>& per_particle_z, double bin_width_d) {
  check::in_range("profile_bin", bin_width_d, 0.0, 1.0, true);
  Profile f;
  f.diameter = mean_diameter(p);
  f.height = packing_height(p);
  f.bin_width = bin_width_d * f.diameter;
  const double dz = f.bin_width;
  const auto bins = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(f.height / dz - edge_slack)));
  f.lo.resize(bins);
  f.hi.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    f.lo[k] = static_cast<double>(k) * dz;
    f.hi[k] = k + 1 == bins ? f.height : static_cast<double>(k + 1) * dz;
  }
  std::vector<double> volume(bins, 0.0), z_sum(bins, 0.0);
  f.particles.assign(bins, 0);
  auto bin_of = [&](double z) {
    return std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, std::floor(z / dz))));
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.position[i].z(), r = p.radius[i];
    // Only the bins the sphere reaches; the part below the floor (an overlap with it) lies in none.
    for (std::size_t k = bin_of(z - r), last = bin_of(z + r); k <= last; ++k)
      volume[k] += sphere_slab_volume(z, r, f.lo[k], f.hi[k]);
    const std::size_t c = bin_of(z);
    ++f.particles[c];
    z_sum[c] += per_particle_z[i];
  }
  const double area = p.box_x * p.box_y;
  f.phi.resize(bins);
  f.coordination.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    f.phi[k] = volume[k] / (area * (f.hi[k] - f.lo[k]));
    f.coordination[k] = f.particles[k] > 0 ? z_sum[k] / static_cast<double>(f.particles[k]) : 0.0;
  }
  return f;
}

SurfaceMap surface_height(const Packing& p, double grid_d) {
  check::in_range("surface_grid", grid_d, 0.0, 1.0, true);
  const double spacing = grid_d * mean_diameter(p);
  SurfaceMap m;
  m.nx = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(p.box_x / spacing - edge_slack)));
  m.ny = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(p.box_y / spacing - edge_slack)));
  const double sx = p.box_x / static_cast<double>(m.nx), sy = p.box_y / static_cast<double>(m.ny);
  const auto nx = static_cast<long>(m.nx), ny = static_cast<long>(m.ny);
  std::vector<double> map(m.nx * m.ny, 0.0);  // 0: the floor
  std::vector<bool> covered(map.size(), false);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& c = p.position[k];
    const double r = p.radius[k];
    // Grid points (i + 1/2)·sx within r of the centre in x; wrapped (periodic) or dropped (walls). The box is at
    // least 4 r_max wide, so a sphere never reaches the same grid point through two images.
    const auto i0 = static_cast<long>(std::ceil((c.x() - r) / sx - 0.5));
    const auto i1 = static_cast<long>(std::floor((c.x() + r) / sx - 0.5));
    const auto j0 = static_cast<long>(std::ceil((c.y() - r) / sy - 0.5));
    const auto j1 = static_cast<long>(std::floor((c.y() + r) / sy - 0.5));
    for (long i = i0; i <= i1; ++i) {
      const double dx = (static_cast<double>(i) + 0.5) * sx - c.x();
      long iw = i;
      if (p.periodic_x) iw = ((i % nx) + nx) % nx;
      else if (i < 0 || i >= nx) continue;
      for (long j = j0; j <= j1; ++j) {
        const double dy = (static_cast<double>(j) + 0.5) * sy - c.y();
        const double rho2 = dx * dx + dy * dy;
        if (rho2 > r * r) continue;
        long jw = j;
        if (p.periodic_y) jw = ((j % ny) + ny) % ny;
        else if (j < 0 || j >= ny) continue;
        const auto cell = static_cast<std::size_t>(jw * nx + iw);
        map[cell] = std::max(map[cell], c.z() + std::sqrt(r * r - rho2));  // the top of sphere k above the point
        covered[cell] = true;
      }
    }
  }
  const double n = static_cast<double>(map.size());
  double sum = 0.0, cov = 0.0;
  for (std::size_t k = 0; k < map.size(); ++k) {
    sum += map[k];
    cov += covered[k] ? 1.0 : 0.0;
  }
  m.mean = sum / n;
  double ss = 0.0;
  for (const double v : map) ss += (v - m.mean) * (v - m.mean);
  m.roughness = std::sqrt(ss / n);  // the whole map, not a sample of it: divide by n
  m.covered = cov / n;
  return m;
}

Plateau bulk_plateau(const Packing& p, const ProfileOptions& o) {
  validate(o);
  const double d = mean_diameter(p), h = packing_height(p);
  const double w = o.plateau_window_d * d, step = o.bin_width_d * d, za = o.plateau_start_d * d;
  const double tol = o.plateau_tolerance;
  Plateau pl;
  pl.extent = {za, za};
  if (za + w > h + edge_slack * d) {
    pl.note = "the packing (h = " + in_d(h, d) + ") is thinner than the floor zone plus one window (" +
              in_d(za + w, d) + ")";
    return pl;
  }
  // Windows [t_k - w, t_k], t_k = z_a + w + k·Δz <= h_top, scanned from the top (definition: profile.hpp).
  const auto steps = static_cast<std::size_t>(std::floor((h - za - w) / step + edge_slack));
  std::vector<double> below(steps + 2, 0.0);  // below[k] = Σ φ of the windows 0 .. k-1
  for (std::size_t k = 0; k <= steps; ++k) {
    const double top = za + w + static_cast<double>(k) * step;
    below[k + 1] = below[k] + volume_fraction(p, {top - w, top});
  }
  for (std::size_t k = steps + 1; k-- > 0;) {
    const double phi_w = below[k + 1] - below[k];
    if (k == 0 || phi_w >= (1.0 - tol) * below[k] / static_cast<double>(k)) {
      pl.extent.hi = za + w + static_cast<double>(k) * step;
      break;
    }
  }
  const double extent = pl.extent.thickness();
  pl.phi = volume_fraction(p, pl.extent);
  if (extent < o.plateau_min_extent_d * d * (1.0 - edge_slack)) {
    pl.note = "phi holds its level within " + format_value(100.0 * tol) + " % only over [" + in_d(pl.extent.lo, d) +
              ", " + in_d(pl.extent.hi, d) + "] (" + in_d(extent, d) + " thick, less than " +
              in_d(o.plateau_min_extent_d * d, d) + ")";
    return pl;
  }
  if (!(pl.phi > 0.0)) {
    pl.note = "no particle volume in [" + in_d(pl.extent.lo, d) + ", " + in_d(pl.extent.hi, d) + "]";
    return pl;
  }
  pl.found = true;
  // Blocking (profile.hpp): widths b = 1 d, 2 d, 4 d, …; the plateau's 2 d give at least 2 blocks of 1 d.
  for (int level = 0;; ++level) {
    const double b = std::ldexp(d, level);  // 2^level d
    const auto n = static_cast<std::size_t>(std::floor(extent / b + edge_slack));
    if (n < 2 || (level > 0 && n < min_blocks)) break;
    const double bw = extent / static_cast<double>(n);
    std::vector<double> phi_b(n);
    double mean = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double lo = pl.extent.lo + static_cast<double>(k) * bw;
      phi_b[k] = volume_fraction(p, {lo, k + 1 == n ? pl.extent.hi : lo + bw});
      mean += phi_b[k] / static_cast<double>(n);
    }
    double ss = 0.0;
    for (const double v : phi_b) ss += (v - mean) * (v - mean);
    const double nb = static_cast<double>(n);
    const double se = std::sqrt(ss / (nb - 1.0) / nb);
    if (level == 0 || se > pl.phi_error) {
      pl.phi_error = se;
      pl.blocks = n;
      pl.block_width = bw;
    }
  }
  return pl;
}

ProfileAnalysis analyse_profile(const Packing& p, const CoordinationOptions& slab, const ProfileOptions& o) {
  return analyse_profile(p, geometric_coordination_numbers(p, slab.tolerance), slab.lo_frac, slab.hi_frac, o);
}

ProfileAnalysis analyse_profile(const Packing& p, const std::vector<int>& per_particle_z, double slab_lo,
                                double slab_hi, const ProfileOptions& o) {
  validate(o);
  ProfileAnalysis a;
  a.options = o;
  a.slab_lo = slab_lo;
  a.slab_hi = slab_hi;
  const Slab top_slab = slab_bounds(p, slab_lo, slab_hi);  // checks the fractions
  const double d = mean_diameter(p), h_top = packing_height(p);
  a.profile = volume_fraction_profile(p, per_particle_z, o.bin_width_d);
  a.surface = surface_height(p, o.surface_grid_d);
  a.plateau = bulk_plateau(p, o);
  for (std::size_t k = 0; k < p.size(); ++k)
    a.particle_volume +=
        sphere_slab_volume(p.position[k].z(), p.radius[k], 0.0, std::numeric_limits<double>::infinity());
  const Plateau& pl = a.plateau;
  if (pl.found) {
    a.equivalent_height = a.particle_volume / (p.box_x * p.box_y) / pl.phi;
    a.top_zone = h_top - pl.extent.hi;
    a.top_zone_below_surface = a.surface.mean - pl.extent.hi;
    // Half-density height: 1-d windows centred from the plateau's last window upward (they reach φ = 0 once
    // the window lies above h_top, so the search ends).
    const double w = o.plateau_window_d * d, step = o.bin_width_d * d, half = 0.5 * pl.phi;
    double c_prev = pl.extent.hi - 0.5 * w, phi_prev = volume_fraction(p, {c_prev - 0.5 * w, c_prev + 0.5 * w});
    for (std::size_t k = 1; phi_prev >= half; ++k) {
      const double c = pl.extent.hi - 0.5 * w + static_cast<double>(k) * step;
      const double phi_c = volume_fraction(p, {c - 0.5 * w, c + 0.5 * w});
      if (phi_c < half) a.half_density_height = c_prev + (phi_prev - half) / (phi_prev - phi_c) * (c - c_prev);
      c_prev = c;
      phi_prev = phi_c;
    }
  }

  auto fill = [&](Reading r, double height, const Slab& s) {
    SlabReading& out = a.readings[static_cast<std::size_t>(r)];
    out.available = true;
    out.height = height;
    out.slab = s;
    out.phi = volume_fraction(p, s);
    const SlabMean z = slab_mean(p, per_particle_z, s);
    out.coordination = z.mean;
    out.particles = z.particles;
  };
  for (const Reading r : all_readings) a.readings[static_cast<std::size_t>(r)].reading = r;
  fill(Reading::top, h_top, top_slab);
  fill(Reading::surface, a.surface.mean, {slab_lo * a.surface.mean, slab_hi * a.surface.mean});
  if (pl.found) {
    fill(Reading::equivalent, a.equivalent_height, {slab_lo * a.equivalent_height, slab_hi * a.equivalent_height});
    fill(Reading::bulk, pl.extent.hi, pl.extent);
    a.readings[static_cast<std::size_t>(Reading::bulk)].phi_error = pl.phi_error;
  } else {
    for (const Reading r : {Reading::equivalent, Reading::bulk})
      a.readings[static_cast<std::size_t>(r)].note = "no bulk plateau: " + pl.note;
  }
  return a;
}

}  // namespace adem::analysis
