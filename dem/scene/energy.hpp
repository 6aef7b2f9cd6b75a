#pragma once
// summary.json's view of the energy budget (dem/core/energy.hpp defines the terms).
#include <nlohmann/json.hpp>

#include "dem/core/energy.hpp"

namespace adem::scene {

using core::EnergyBudget;
using core::EnergyCounters;
using core::EnergyState;

// summary.json's "energy" object: every term in J and the relative residual.
inline nlohmann::json to_json(const EnergyBudget& b) {
  const EnergyState& s = b.now;
  const EnergyCounters& c = b.counters;
  nlohmann::json j;
  j["kinetic_translational"] = s.kinetic_translational;
  j["kinetic_rotational"] = s.kinetic_rotational;
  j["potential"] = s.potential;
  j["stored"] = {{"normal", s.stored_normal},
                 {"sliding", s.stored_sliding},
                 {"rolling", s.stored_rolling},
                 {"twisting", s.stored_twisting},
                 {"total", s.stored()}};
  j["total_now"] = s.total();
  j["injected"] = c.injected;
  j["dissipated"] = {{"normal_damping", c.normal_damping},
                     {"sliding_damping", c.sliding_damping},
                     {"sliding_slip", c.sliding_slip},
                     {"sliding_break", c.sliding_break},
                     {"sliding_stiffening", c.sliding_stiffening},
                     {"rolling_damping", c.rolling_damping},
                     {"rolling_plastic", c.rolling_plastic},
                     {"rolling_break", c.rolling_break},
                     {"rolling_stiffening", c.rolling_stiffening},
                     {"twisting_damping", c.twisting_damping},
                     {"twisting_slip", c.twisting_slip},
                     {"twisting_break", c.twisting_break},
                     {"twisting_stiffening", c.twisting_stiffening},
                     {"jkr_hysteresis", c.jkr_hysteresis},
                     {"sleep", c.sleep},
                     {"total", c.dissipated()}};
  j["residual"] = b.residual();
  j["relative_residual"] = b.relative_residual();
  j["reference"] = "injected";
  j["turnover"] = b.turnover();
  j["relative_residual_turnover"] = b.relative_to_turnover();
  return j;
}

}  // namespace adem::scene
