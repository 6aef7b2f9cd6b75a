#pragma once
// Uniform cell grid over the periodic box [0, Lx) × [0, Ly) × [0, Lz) for O(N) neighbour search. Cells are at
// least `cell_size` wide so that all neighbours within that distance lie in the 27 surrounding cells (periodic
// in x and y; z is clamped at the floor and the top). Particles can be inserted, removed and moved one at a time
// (sleeping particles stay put; only active ones are re-binned).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "dem/common/vec3.hpp"

namespace adem::core {

class CellGrid {
 public:
  void reset(double lx, double ly, double lz, double cell_size, std::size_t particles);

  void insert(std::uint32_t i, const Vec3& x);
  void remove(std::uint32_t i);
  void move(std::uint32_t i, const Vec3& x);  // re-bin if the cell changed
  bool contains(std::uint32_t i) const { return cell_of_[i] >= 0; }
  double height() const { return lz_; }
  // Smallest cell side: every particle outside the (2k+1)³ block around x is farther than k·min_cell().
  double min_cell() const { return std::min({hx_, hy_, hz_}); }

  // Calls fn(j) for every particle in the 3 × 3 columns of cells around x's column, all heights (each once).
  template <class Fn>
  void for_each_in_column(const Vec3& x, Fn&& fn) const {
    const int cx = index(x.x(), nx_, hx_, true), cy = index(x.y(), ny_, hy_, true);
    for (int ox : offsets(cx, nx_))
      for (int oy : offsets(cy, ny_))
        for (int z = 0; z < nz_; ++z)
          for (std::uint32_t j : cells_[static_cast<std::size_t>((z * ny_ + oy) * nx_ + ox)]) fn(j);
  }

  // Calls fn(j) for every particle in the (2k+1)³ cells around x (periodic cells may repeat when the grid has
  // fewer than 2k+1 cells along x or y; fn must tolerate repeats).
  template <class Fn>
  void for_each_within(const Vec3& x, int k, Fn&& fn) const {
    const int cx = index(x.x(), nx_, hx_, true), cy = index(x.y(), ny_, hy_, true), cz = index(x.z(), nz_, hz_, false);
    for (int dz = -k; dz <= k; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= nz_) continue;
      for (int dy = -k; dy <= k; ++dy) {
        const int y = ((cy + dy) % ny_ + ny_) % ny_;
        for (int dx = -k; dx <= k; ++dx) {
          const int xc = ((cx + dx) % nx_ + nx_) % nx_;
          for (std::uint32_t j : cells_[static_cast<std::size_t>((z * ny_ + y) * nx_ + xc)]) fn(j);
        }
      }
    }
  }

  // Whether for_each_within(x, k, ·) visits particle j (in the grid): its cell lies in the block around x's cell.
  bool within(const Vec3& x, int k, std::uint32_t j) const;

  // Calls fn(j) for every particle in the cells around x (each particle once).
  template <class Fn>
  void for_each_near(const Vec3& x, Fn&& fn) const {
    const int cx = index(x.x(), nx_, hx_, true), cy = index(x.y(), ny_, hy_, true), cz = index(x.z(), nz_, hz_, false);
    for (int ox : offsets(cx, nx_))
      for (int oy : offsets(cy, ny_))
        for (int dz = -1; dz <= 1; ++dz) {
          const int z = cz + dz;
          if (z < 0 || z >= nz_) continue;
          for (std::uint32_t j : cells_[static_cast<std::size_t>((z * ny_ + oy) * nx_ + ox)]) fn(j);
        }
  }

 private:
  struct Offsets {
    int v[3];
    int n;
    const int* begin() const { return v; }
    const int* end() const { return v + n; }
  };
  static Offsets offsets(int c, int n) {
    if (n >= 3) return {{(c + n - 1) % n, c, (c + 1) % n}, 3};
    if (n == 2) return {{0, 1, 0}, 2};
    return {{0, 0, 0}, 1};
  }
  static int index(double coord, int n, double h, bool periodic);
  int cell_index(const Vec3& x) const;

  int nx_ = 1, ny_ = 1, nz_ = 1;
  double hx_ = 1, hy_ = 1, hz_ = 1, lz_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::int64_t> cell_of_;
  std::vector<std::uint32_t> slot_;
};

}  // namespace adem::core
