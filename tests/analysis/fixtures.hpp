#pragma once
// Synthetic packings with known answers for the analysis tests: lattices, ideal gas, packing.h5 files written
// in exactly the layout of docs/formats.md.
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "analysis/packing.hpp"
#include "dem/io/h5.hpp"
#include "dem/io/packing_schema.hpp"

namespace fixtures {

using adem::Vec3;
using adem::analysis::Packing;
namespace schema = adem::io::packing_schema;

// Simple cubic, lattice constant d = 2r, nx × ny columns, nz layers on the floor (layer k at z = r + k d).
inline Packing simple_cubic(int nx, int ny, int nz, double r) {
  Packing p;
  const double d = 2.0 * r;
  p.box_x = nx * d;
  p.box_y = ny * d;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        p.position.emplace_back((i + 0.5) * d, (j + 0.5) * d, r + k * d);
        p.radius.push_back(r);
      }
  return p;
}

// The simple cubic lattice above (n layers, h = n d) under a loose top layer: one sphere on every other column
// in x and in y (occupancy 1/4; nx, ny even), each resting on the column below at z = r + n d, so h = (n + 1) d.
inline Packing simple_cubic_under_loose_layer(int nx, int ny, int nz, double r) {
  Packing p = simple_cubic(nx, ny, nz, r);
  const double d = 2.0 * r;
  for (int j = 0; j < ny; j += 2)
    for (int i = 0; i < nx; i += 2) {
      p.position.emplace_back((i + 0.5) * d, (j + 0.5) * d, r + nz * d);
      p.radius.push_back(r);
    }
  return p;
}

// FCC with (001) layers parallel to the floor: cubic cell a = √2·d, layer spacing a/2, two spheres per a × a
// cell and layer; even layers at (0, 0) and (a/2, a/2), odd ones at (a/2, 0) and (0, a/2), shifted by a/4.
inline Packing fcc(int nx, int ny, int layers, double r) {
  Packing p;
  const double a = std::sqrt(2.0) * 2.0 * r;
  p.box_x = nx * a;
  p.box_y = ny * a;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double z = r + k * a / 2.0;
        const double x0 = (i + 0.25) * a, y0 = (j + 0.25) * a;
        if (k % 2 == 0) {
          p.position.emplace_back(x0, y0, z);
          p.position.emplace_back(x0 + a / 2.0, y0 + a / 2.0, z);
        } else {
          p.position.emplace_back(x0 + a / 2.0, y0, z);
          p.position.emplace_back(x0, y0 + a / 2.0, z);
        }
        p.radius.push_back(r);
        p.radius.push_back(r);
      }
  return p;
}

// Uniform random centres (overlaps allowed): x, y in [0, L), z in [r, height].
inline Packing ideal_gas(std::size_t n, double L, double height, double r, unsigned seed) {
  Packing p;
  p.box_x = p.box_y = L;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, L), uz(r, height);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = ux(rng), y = ux(rng), z = uz(rng);
    p.position.emplace_back(x, y, z);
    p.radius.push_back(r);
  }
  return p;
}

// packing.h5 in the layout of docs/formats.md (what adem deposit writes).
inline void write_packing_h5(const std::filesystem::path& path, const Packing& p, const nlohmann::json& config) {
  adem::io::H5Writer w(path);
  const std::size_t n = p.size();
  std::vector<double> x, v(3 * n, 0.0);
  for (const auto& q : p.position) x.insert(x.end(), {q.x(), q.y(), q.z()});
  w.dataset(schema::position, x, {n, 3});
  w.dataset(schema::velocity, v, {n, 3});
  w.dataset(schema::angular_velocity, v, {n, 3});
  w.dataset(schema::radius, p.radius, {n});
  if (p.contacts) {
    const auto& cs = *p.contacts;
    const std::size_t m = cs.size();
    std::vector<std::int64_t> pairs;
    std::vector<double> fn, ft, ov, cr, nrm;
    for (const auto& c : cs) {
      pairs.insert(pairs.end(), {c.i, c.j});
      fn.push_back(c.normal_force);
      ft.insert(ft.end(), {c.tangential_force.x(), c.tangential_force.y(), c.tangential_force.z()});
      ov.push_back(c.overlap);
      cr.push_back(c.contact_radius);
      nrm.insert(nrm.end(), {0.0, 0.0, -1.0});
    }
    w.dataset(schema::pairs, pairs, {m, 2});
    w.dataset(schema::normal_force, fn, {m});
    w.dataset(schema::elastic_normal_force, fn, {m});
    w.dataset(schema::tangential_force, ft, {m, 3});
    w.dataset(schema::overlap, ov, {m});
    w.dataset(schema::contact_radius, cr, {m});
    w.dataset(schema::normal, nrm, {m, 3});
  }
  w.attribute("/", schema::attr::format, std::string(schema::format_name));
  w.attribute("/", schema::attr::version, std::string("test"));
  w.attribute("/", schema::attr::git_revision, std::string("test"));
  w.attribute("/", schema::attr::seed, std::int64_t{1});
  w.attribute("/", schema::attr::box_length_x, p.box_x);
  w.attribute("/", schema::attr::box_length_y, p.box_y);
  w.attribute("/", schema::attr::periodic_x, std::int64_t{p.periodic_x ? 1 : 0});
  w.attribute("/", schema::attr::periodic_y, std::int64_t{p.periodic_y ? 1 : 0});
  w.attribute("/", schema::attr::floor, std::string("z=0"));
  w.attribute("/", schema::attr::model, std::string("jkr"));
  w.attribute("/", schema::attr::config, config.dump());
  w.attribute("/", schema::attr::normal_force_sign, std::string("positive = repulsive"));
  w.commit();
}

// A fresh temporary directory for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("adem_test_analysis_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace fixtures
