// The bench's statistics (docs/benchmarks.md, "The error of a setting"): the error of a setting against the
// converged reference as a difference of seed means, the error score in units of the accuracy goals, and the Pareto
// fronts over (cost, score) — one scene, the worst case over scenes, and per scene.
#pragma once

#include <cstddef>
#include <vector>

namespace adem::bench {

// Accuracy goals: the units of the error score (|Δφ| < 0.005, |ΔZ| < 0.05).
constexpr double phi_goal = 0.005;
constexpr double z_goal = 0.05;
// The collision's goal: the restitution of a head-on impact within 2 % (relative) of the converged one, the
// tolerance `adem validate` holds the restitution law to (docs/physics.md).
constexpr double restitution_goal = 0.02;

// Mean and sample standard deviation (n - 1); sd = 0 for fewer than two values, both 0 for none.
struct MeanSd {
  double mean = 0.0, sd = 0.0;
};
MeanSd mean_sd(const std::vector<double>& x);

// The error of a setting in one quantity q against the reference. A skip run and the reference of the same seed
// diverge chaotically after the first few contacts, so the error is the difference of the seed means,
//     delta = mean_s(q_setting) - mean_s(q_reference),   se = sqrt(sd_setting²/n_setting + sd_reference²/n_ref),
// and, over the seeds both have (seed k against seed k), the mean |q_setting - q_reference| and the standard error
// sd(d)/sqrt(n) of the paired differences d (their mean is delta when the seed sets are equal).
struct QuantityError {
  double mean = 0.0, sd = 0.0, reference_mean = 0.0;
  double delta = 0.0, delta_standard_error = 0.0;
  double mean_paired_abs_delta = 0.0, paired_standard_error = 0.0;
};
QuantityError quantity_error(const std::vector<double>& setting, const std::vector<double>& reference);

// The error score: max(|Δφ|/phi_goal, |ΔZ|/z_goal); below 1 is within both goals.
double error_score(double delta_phi, double delta_z);
// With the collision error: max(score, relative |Δe| / restitution_goal).
double error_score_with_collision(double score, double relative_delta_restitution);

// Pareto dominance in (cost, score): a is no slower and no less accurate than b, and strictly better in one.
bool dominates(double cost_a, double score_a, double cost_b, double score_b);
// Per scene: each scene's cost and score a separate objective; a dominates b if it is no worse in every one and
// strictly better in one. A setting cheaper everywhere but less accurate in one scene is a trade-off, not better.
bool dominates_per_scene(const std::vector<double>& cost_a, const std::vector<double>& score_a,
                         const std::vector<double>& cost_b, const std::vector<double>& score_b);

// The front: entry k is true when no other entry dominates entry k (entries equal in both stay on it together).
std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& score);
// The per-scene front: cost[k] and score[k] are entry k's values in every scene (same scene order for all).
std::vector<bool> pareto_front_per_scene(const std::vector<std::vector<double>>& cost,
                                         const std::vector<std::vector<double>>& score);

}  // namespace adem::bench
