#include "analysis/structure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "analysis/least_squares.hpp"
#include "analysis/neighbours.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"

namespace adem::analysis {

namespace {
constexpr double pi = std::numbers::pi;

// Union–find with path halving and union by size, for the connected components of the contact network.
struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n), size(n, 1) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
  }
  std::vector<std::size_t> parent, size;
};

// ∫_0^r s·min(s, a) ds, a ≥ 0: r³/3 for r ≤ a, a³/3 + a(r² - a²)/2 beyond.
double shell_moment(double r, double a) {
  return r <= a ? r * r * r / 3.0 : a * a * a / 3.0 + 0.5 * a * (r * r - a * a);
}

void check_fractions(double lo_frac, double hi_frac) {
  check::in_range("slab", lo_frac, 0.0, 1.0);
  check::in_range("slab", hi_frac, 0.0, 1.0);
  if (!(lo_frac < hi_frac))
    throw InputError("slab", "lower fraction must be below the upper one, got " + check::format_value(lo_frac) +
                                 ", " + check::format_value(hi_frac));
}
}  // namespace

double packing_height(const Packing& p) {
  double h = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) h = std::max(h, p.position[k].z() + p.radius[k]);
  return h;
}

Slab slab_bounds(const Packing& p, double lo_frac, double hi_frac) {
  check_fractions(lo_frac, hi_frac);
  const double h = packing_height(p);
  return {lo_frac * h, hi_frac * h};
}

double sphere_slab_volume(double z, double r, double lo, double hi) {
  const double u1 = std::clamp(lo - z, -r, r);
  const double u2 = std::clamp(hi - z, -r, r);
  if (u2 <= u1) return 0.0;
  auto F = [r](double u) { return r * r * u - u * u * u / 3.0; };  // ∫ (r² - u²) du
  return pi * (F(u2) - F(u1));
}

double slab_volume_fraction(const Packing& p, double lo_frac, double hi_frac) {
  return volume_fraction(p, slab_bounds(p, lo_frac, hi_frac));
}

double volume_fraction(const Packing& p, const Slab& s) {
  double v = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) v += sphere_slab_volume(p.position[k].z(), p.radius[k], s.lo, s.hi);
  return v / (p.box_x * p.box_y * s.thickness());
}

std::vector<std::pair<std::size_t, std::size_t>> geometric_contacts(const Packing& p, double tolerance) {
  check::in_range("contact_tolerance", tolerance, 0.0, 0.5);
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  double cutoff = 2.0 * r_max * (1.0 + tolerance);
  if (p.periodic_x) cutoff = std::min(cutoff, 0.5 * p.box_x);
  if (p.periodic_y) cutoff = std::min(cutoff, 0.5 * p.box_y);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  out.reserve(4 * p.size());
  const CellList cells(p, cutoff);
  cells.for_each_pair([&](std::size_t i, std::size_t j, const Vec3&, double r2) {
    const double touch = (p.radius[i] + p.radius[j]) * (1.0 + tolerance);
    if (r2 < touch * touch) out.emplace_back(i, j);
  });
  return out;
}

std::vector<int> geometric_coordination_numbers(const Packing& p, double tolerance) {
  std::vector<int> z(p.size(), 0);
  for (const auto& [i, j] : geometric_contacts(p, tolerance)) {
    ++z[i];
    ++z[j];
  }
  return z;
}

SlabMean slab_mean(const Packing& p, const std::vector<int>& per_particle, const Slab& s) {
  SlabMean m;
  double sum = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (s.contains(p.position[k].z())) {
      sum += per_particle[k];
      ++m.particles;
    }
  if (m.particles > 0) m.mean = sum / static_cast<double>(m.particles);
  return m;
}

NormalFit fit_normal_to_histogram(const std::vector<double>& probability) {
  NormalFit f;
  // Points k = 0 .. kmax + 1: the empty bin above the largest Z pins the upper tail.
  std::vector<double> y = probability;
  while (!y.empty() && y.back() == 0.0) y.pop_back();
  const std::size_t distinct = static_cast<std::size_t>(std::count_if(y.begin(), y.end(), [](double v) { return v > 0; }));
  y.push_back(0.0);
  f.points = y.size();
  if (distinct < 3) {
    f.note = "fewer than 3 distinct values: no normal fit";
    return f;
  }
  // Start from the moments of the histogram.
  double m0 = 0, m1 = 0, m2 = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double kk = static_cast<double>(k);
    m0 += y[k];
    m1 += kk * y[k];
    m2 += kk * kk * y[k];
  }
  const double mu0 = m1 / m0, var0 = std::max(m2 / m0 - mu0 * mu0, 0.05);
  auto residual = [&y](const std::vector<double>& q, std::size_t k) {
    const double A = q[0], mu = q[1], s = q[2];
    const double x = (static_cast<double>(k) - mu) / s;
    return A * std::exp(-0.5 * x * x) / (std::abs(s) * std::sqrt(2.0 * pi)) - y[k];
  };
  if (y.size() <= 3) {
    f.note = "too few histogram points for a 3-parameter fit";
    return f;
  }
  const LeastSquaresResult r = least_squares(residual, y.size(), {m0, mu0, std::sqrt(var0)}, true);
  if (!r.converged || !std::isfinite(r.params[1]) || !std::isfinite(r.params[2])) {
    f.note = "normal fit did not converge";
    return f;
  }
  const double s = std::abs(r.params[2]);
  f.ok = true;
  f.amplitude = r.params[0];
  f.amplitude_error = r.errors[0];
  f.mean = r.params[1];
  f.mean_error = r.errors[1];
  f.variance = s * s;
  f.variance_error = 2.0 * s * r.errors[2];  // d(σ²) = 2σ dσ
  return f;
}

CoordinationResult coordination(const Packing& p, const CoordinationOptions& o) {
  CoordinationResult c;
  c.slab = slab_bounds(p, o.lo_frac, o.hi_frac);
  const std::size_t n = p.size();
  const auto edges = geometric_contacts(p, o.tolerance);
  c.contacts = edges.size();
  c.per_particle.assign(n, 0);
  for (const auto& [i, j] : edges) {
    ++c.per_particle[i];
    ++c.per_particle[j];
  }
  std::vector<bool> in_slab(n);
  std::vector<bool> on_floor(n);
  for (std::size_t k = 0; k < n; ++k) {
    in_slab[k] = c.slab.contains(p.position[k].z());
    on_floor[k] = p.position[k].z() < p.radius[k] * (1.0 + o.tolerance);
    if (on_floor[k]) ++c.floor_contacts;
  }

  // Z over the slab particles: mean, variance, histogram.
  double sum = 0.0, sum2 = 0.0, sum_all = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const int z = c.per_particle[k];
    sum_all += z;
    if (!in_slab[k]) continue;
    ++c.slab_particles;
    sum += z;
    sum2 += static_cast<double>(z) * z;
    const auto zi = static_cast<std::size_t>(z);
    if (c.distribution.size() <= zi) c.distribution.resize(zi + 1, 0);
    ++c.distribution[zi];
  }
  c.mean_all = sum_all / static_cast<double>(n);
  if (c.slab_particles > 0) {
    const double ns = static_cast<double>(c.slab_particles);
    c.mean = sum / ns;
    c.variance = c.slab_particles > 1 ? (sum2 - sum * sum / ns) / (ns - 1.0) : 0.0;
    std::vector<double> prob(c.distribution.size());
    for (std::size_t k = 0; k < prob.size(); ++k) prob[k] = static_cast<double>(c.distribution[k]) / ns;
    c.normal_fit = fit_normal_to_histogram(prob);
  } else {
    c.normal_fit.note = "no particle centre in the slab";
  }

  // Network: components by union–find (node n = the floor, for the floor-connected fraction).
  NetworkStats& net = c.network;
  net.edges = edges.size();
  DisjointSets particles(n);
  DisjointSets with_floor(n + 1);
  for (const auto& [i, j] : edges) {
    particles.join(i, j);
    with_floor.join(i, j);
  }
  for (std::size_t k = 0; k < n; ++k)
    if (on_floor[k]) with_floor.join(k, n);
  std::size_t floor_connected = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (particles.find(k) == k) {
      ++net.components;
      net.largest_component = std::max(net.largest_component, particles.size[k]);
    }
    if (with_floor.find(k) == with_floor.find(n)) ++floor_connected;
  }
  net.independent_loops = net.edges + net.components - n;  // M - N + C ≥ 0 for any graph
  net.floor_connected_fraction = static_cast<double>(floor_connected) / static_cast<double>(n);
  if (c.slab_particles > 0) {
    const double ns = static_cast<double>(c.slab_particles);
    auto frac = [&](std::size_t z) { return z < c.distribution.size() ? static_cast<double>(c.distribution[z]) / ns : 0.0; };
    net.fraction_z0 = frac(0);
    net.fraction_z1 = frac(1);
    net.fraction_z2 = frac(2);
    net.fraction_z3_plus = 1.0 - net.fraction_z0 - net.fraction_z1 - net.fraction_z2;
  }

  // Force-bearing contacts from the file's contact list.
  if (p.contacts) {
    c.has_force_contacts = true;
    ForceBearing& fb = c.force_bearing;
    std::vector<std::size_t> count(n, 0);
    for (const Contact& k : *p.contacts) {
      if (k.j < 0) {
        ++fb.floor_contacts;
        continue;
      }
      ++fb.contacts;
      if (k.overlap < 0.0) ++fb.necks;
      ++count[static_cast<std::size_t>(k.i)];
      ++count[static_cast<std::size_t>(k.j)];
    }
    double s = 0.0, s_all = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      s_all += static_cast<double>(count[k]);
      if (!in_slab[k]) continue;
      s += static_cast<double>(count[k]);
      if (fb.distribution.size() <= count[k]) fb.distribution.resize(count[k] + 1, 0);
      ++fb.distribution[count[k]];
    }
    fb.mean_all = s_all / static_cast<double>(n);
    fb.mean = c.slab_particles > 0 ? s / static_cast<double>(c.slab_particles) : 0.0;
  }
  return c;
}

Rdf radial_distribution(const Packing& p, const RdfOptions& o) {
  const Slab slab = slab_bounds(p, o.lo_frac, o.hi_frac);
  if (o.bin_width_d != 0.0) check::in_range("dr", o.bin_width_d, 0.0, 1.0, true);
  if (o.r_max_d != 0.0) check::positive("r_max", o.r_max_d);
  Rdf g;
  g.diameter = mean_diameter(p);
  const double d = g.diameter;
  const double phi = slab_volume_fraction(p, o.lo_frac, o.hi_frac);
  // The paper's bin widths: coarse for loose packings (few pairs per shell), fine for dense ones.
  g.bin_width = (o.bin_width_d > 0.0 ? o.bin_width_d : (phi < 0.4 ? 0.05 : 0.02)) * d;
  double r_max = (o.r_max_d > 0.0 ? o.r_max_d : 5.0) * d;
  if (p.periodic_x) r_max = std::min(r_max, 0.5 * p.box_x);
  if (p.periodic_y) r_max = std::min(r_max, 0.5 * p.box_y);
  const auto bins = static_cast<std::size_t>(std::floor(r_max / g.bin_width + 1e-9));
  if (bins == 0) throw InputError("r_max", "g(r) range " + check::format_value(r_max) + " m is below one bin");
  r_max = std::min(static_cast<double>(bins) * g.bin_width, r_max);  // never above L/2 through rounding

  // Partners: the slab particles. References: slab particles away from non-periodic side walls.
  Packing sub;
  sub.box_x = p.box_x;
  sub.box_y = p.box_y;
  sub.periodic_x = p.periodic_x;
  sub.periodic_y = p.periodic_y;
  std::vector<bool> ref;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& x = p.position[k];
    if (!slab.contains(x.z())) continue;
    sub.position.push_back(x);
    sub.radius.push_back(p.radius[k]);
    const bool inside_x = p.periodic_x || (x.x() >= r_max && x.x() <= p.box_x - r_max);
    const bool inside_y = p.periodic_y || (x.y() >= r_max && x.y() <= p.box_y - r_max);
    ref.push_back(inside_x && inside_y);
  }
  const std::size_t ns = sub.size();
  g.density = static_cast<double>(ns) / (p.box_x * p.box_y * slab.thickness());
  g.r.resize(bins);
  g.g.assign(bins, 0.0);
  g.error.assign(bins, 0.0);
  g.pairs.assign(bins, 0.0);
  g.expected_pairs.assign(bins, 0.0);
  for (std::size_t b = 0; b < bins; ++b) g.r[b] = (static_cast<double>(b) + 0.5) * g.bin_width;
  if (ns < 2) return g;

  const CellList cells(sub, r_max);
  cells.for_each_pair([&](std::size_t i, std::size_t j, const Vec3&, double r2) {
    const auto b = static_cast<std::size_t>(std::sqrt(r2) / g.bin_width);
    if (b >= bins) return;
    if (ref[i]) g.pairs[b] += 1.0;
    if (ref[j]) g.pairs[b] += 1.0;
  });
  // Expected ordered-pair counts of an ideal gas confined to the slab: a reference particle sees the other
  // N_slab - 1 particles spread uniformly over the slab, density (N_slab - 1)/V_slab (no 1/N bias in g).
  const double partner_density = static_cast<double>(ns - 1) / (p.box_x * p.box_y * slab.thickness());
  for (std::size_t k = 0; k < ns; ++k) {
    if (!ref[k]) continue;
    ++g.reference_particles;
    const double a = sub.position[k].z() - slab.lo, c = slab.hi - sub.position[k].z();
    for (std::size_t b = 0; b < bins; ++b) {
      const double r1 = static_cast<double>(b) * g.bin_width, r2 = r1 + g.bin_width;
      const double v = 2.0 * pi * (shell_moment(r2, a) - shell_moment(r1, a) + shell_moment(r2, c) - shell_moment(r1, c));
      g.expected_pairs[b] += partner_density * v;
    }
  }
  for (std::size_t b = 0; b < bins; ++b) {
    const double e = g.expected_pairs[b];
    if (!(e > 0.0)) continue;
    g.g[b] = g.pairs[b] / e;
    g.error[b] = std::sqrt(2.0 * std::max(g.pairs[b], 1.0)) / e;
  }
  return g;
}

}  // namespace adem::analysis
