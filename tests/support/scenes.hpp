#pragma once
// Scenes for the tests: the defaults (the paper's case a) with "key=value" overrides, resolved, the energy budget
// on (the tests that use it read the budget whatever the default is).
#include <string>
#include <vector>

#include "dem/scene/config.hpp"

namespace adem::test {

inline scene::SceneConfig make_scene(const std::vector<std::string>& sets) {
  scene::SceneConfig cfg;
  cfg.run.energy_budget = true;
  for (const auto& s : sets) scene::apply_override(cfg, s);
  scene::resolve(cfg);
  return cfg;
}

}  // namespace adem::test
