#include "dem/core/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace adem::core {

void CellGrid::reset(double lx, double ly, double lz, double cell_size, std::size_t particles) {
  nx_ = std::max(1, static_cast<int>(std::floor(lx / cell_size)));
  ny_ = std::max(1, static_cast<int>(std::floor(ly / cell_size)));
  nz_ = std::max(1, static_cast<int>(std::ceil(lz / cell_size)));
  hx_ = lx / nx_;
  hy_ = ly / ny_;
  hz_ = cell_size;
  lz_ = nz_ * cell_size;
  cells_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) * static_cast<std::size_t>(nz_), {});
  cell_of_.assign(particles, -1);
  slot_.assign(particles, 0);
}

int CellGrid::index(double coord, int n, double h, bool periodic) {
  int c = static_cast<int>(std::floor(coord / h));
  if (periodic) {
    c %= n;
    if (c < 0) c += n;
    return c;
  }
  return std::clamp(c, 0, n - 1);
}

int CellGrid::cell_index(const Vec3& x) const {
  return (index(x.z(), nz_, hz_, false) * ny_ + index(x.y(), ny_, hy_, true)) * nx_ + index(x.x(), nx_, hx_, true);
}

void CellGrid::insert(std::uint32_t i, const Vec3& x) {
  const int c = cell_index(x);
  auto& cell = cells_[static_cast<std::size_t>(c)];
  cell_of_[i] = c;
  slot_[i] = static_cast<std::uint32_t>(cell.size());
  cell.push_back(i);
}

void CellGrid::remove(std::uint32_t i) {
  const std::int64_t c = cell_of_[i];
  if (c < 0) return;
  auto& cell = cells_[static_cast<std::size_t>(c)];
  const std::uint32_t s = slot_[i];
  const std::uint32_t last = cell.back();
  cell[s] = last;
  slot_[last] = s;
  cell.pop_back();
  cell_of_[i] = -1;
}

bool CellGrid::within(const Vec3& x, int k, std::uint32_t j) const {
  const std::int64_t c = cell_of_[j];
  if (c < 0) return false;
  const int jx = static_cast<int>(c % nx_), jy = static_cast<int>((c / nx_) % ny_), jz = static_cast<int>(c / (nx_ * ny_));
  const int cx = index(x.x(), nx_, hx_, true), cy = index(x.y(), ny_, hy_, true), cz = index(x.z(), nz_, hz_, false);
  // The block's periodic columns: offsets -k..k wrapped (all of them when the axis has fewer than 2k + 1 cells).
  auto near = [k](int a, int b, int n) {
    const int d = ((a - b) % n + n) % n;
    return d <= k || n - d <= k;
  };
  return std::abs(jz - cz) <= k && near(jx, cx, nx_) && near(jy, cy, ny_);
}

void CellGrid::move(std::uint32_t i, const Vec3& x) {
  if (cell_of_[i] == cell_index(x)) return;
  remove(i);
  insert(i, x);
}

}  // namespace adem::core
