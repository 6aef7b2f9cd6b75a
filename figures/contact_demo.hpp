#pragma once
// adem demo: the contact laws at one pair's parameters (by default the paper's case a: r_p = 1 µm, ω = 30 mJ/m²,
// the defaults for the unstated E, σ, e) — the JKR and Hertz force–overlap curves, the restitution coefficient
// against impact speed, the pull-off — as CSV, JSON and PNG (docs/physics.md).
#include <filesystem>

#include "dem/twobody/experiments.hpp"

namespace adem::figures {

struct ContactDemo {
  contact::PairConstants constants;
  twobody::PulloffResult pulloff;
  double largest_sticking_speed = 0.0;  // [m/s], of the sampled sphere–sphere impacts (0.01–10 m/s)
  double undamped_sticking_speed = 0.0;  // sqrt(2W/m*) [m/s]
  bool figures_made = false;             // both PNGs (false: gnuplot missing or failed, the scripts stay)
};

// Writes dir/{contact_curve,restitution}.{csv,gp,png} and dir/pulloff.json.
ContactDemo contact_demo(const twobody::PairSetup& s, const std::filesystem::path& dir);

}  // namespace adem::figures
