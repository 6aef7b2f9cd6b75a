#pragma once
// Structure-of-arrays particle store. Each particle is in one of four states:
//   pending   not released yet
//   flying    in free flight, moved on its exact path (flights.hpp), not stepped
//   active    integrated every step
//   sleeping  settled and frozen: not integrated; its contacts with other sleepers are not evaluated (sleep.hpp)
// What only one room needs lives in that room: the flights' start states and schedules in flights.hpp, the pair
// list's reference positions in force_pass.hpp.
#include <cstdint>
#include <vector>

#include "dem/common/vec3.hpp"

namespace adem::core {

enum class State : std::uint8_t { pending, flying, active, sleeping };

struct ParticleStore {
  // dynamics
  std::vector<Vec3> x, v, w;  // position [m], velocity [m/s], angular velocity [rad/s]
  std::vector<Vec3> f, t;     // force [N], torque [N·m] of the current step
  std::vector<double> radius, mass, inv_mass, inv_inertia;  // 1/m = 0 (1/I = 0): not kicked (integrator.hpp)
  std::vector<State> state;
  // sleeping: how long the particle has been quiet [s]; how often it fell asleep (contact reference epochs)
  std::vector<double> quiet_time;
  std::vector<std::uint32_t> sleep_epoch;

  std::size_t size() const { return x.size(); }

  void resize(std::size_t n) {
    x.assign(n, Vec3::Zero());
    v = w = f = t = x;
    radius.assign(n, 0.0);
    mass = inv_mass = inv_inertia = quiet_time = radius;
    state.assign(n, State::pending);
    sleep_epoch.assign(n, 0);
  }
};

}  // namespace adem::core
