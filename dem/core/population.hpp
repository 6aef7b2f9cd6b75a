#pragma once
// The particles of a scene and which of them are integrated: the store, the list of active particles (sorted at
// every neighbour-list build), the cell grid in which every landed particle (active or asleep) is binned, and the
// highest top of a sleeper. The rooms of the engine (force pass, sleep and wake, flights, the protocol) each move
// particles between the states of particles.hpp; a change of the active set marks the pair list stale.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "dem/core/cell_grid.hpp"
#include "dem/core/particles.hpp"

namespace adem::core {

struct Population {
  ParticleStore p;
  std::vector<std::uint32_t> active;
  CellGrid grid;
  bool lists_stale = true;
  double top_sleeping = 0.0;  // highest top (z + r) of a sleeping particle [m]

  // The highest top (z + r) of a landed particle, leaving out `except` (-1: none).
  double packing_top(std::int64_t except) const {
    double top = top_sleeping;
    for (std::uint32_t i : active)
      if (static_cast<std::int64_t>(i) != except) top = std::max(top, p.x[i].z() + p.radius[i]);
    return top;
  }
  // i becomes active: integrated from the next step, binned in the grid.
  void activate(std::uint32_t i) {
    p.state[i] = State::active;
    active.push_back(i);
    lists_stale = true;
  }
  // Drops the particles that are no longer active from the list.
  void prune_active() {
    std::erase_if(active, [&](std::uint32_t i) { return p.state[i] != State::active; });
    lists_stale = true;
  }
};

}  // namespace adem::core
