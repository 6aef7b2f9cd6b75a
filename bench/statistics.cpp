#include "bench/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adem::bench {

MeanSd mean_sd(const std::vector<double>& x) {
  MeanSd s;
  if (x.empty()) return s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  if (x.size() > 1) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  }
  return s;
}

QuantityError quantity_error(const std::vector<double>& setting, const std::vector<double>& reference) {
  if (setting.empty() || reference.empty())
    throw std::invalid_argument("quantity_error: a setting and its reference need one seed each at least");
  const MeanSd a = mean_sd(setting), b = mean_sd(reference);
  const double n_a = static_cast<double>(setting.size()), n_b = static_cast<double>(reference.size());
  const std::size_t n = std::min(setting.size(), reference.size());
  std::vector<double> diff;
  double paired = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    diff.push_back(setting[k] - reference[k]);
    paired += std::abs(diff.back());
  }
  QuantityError e;
  e.mean = a.mean;
  e.sd = a.sd;
  e.reference_mean = b.mean;
  e.delta = a.mean - b.mean;
  e.delta_standard_error = std::sqrt(a.sd * a.sd / n_a + b.sd * b.sd / n_b);
  e.mean_paired_abs_delta = paired / static_cast<double>(n);
  e.paired_standard_error = mean_sd(diff).sd / std::sqrt(static_cast<double>(n));
  return e;
}

double error_score(double delta_phi, double delta_z) {
  return std::max(std::abs(delta_phi) / phi_goal, std::abs(delta_z) / z_goal);
}

double error_score_with_collision(double score, double relative_delta_restitution) {
  return std::max(score, std::abs(relative_delta_restitution) / restitution_goal);
}

bool dominates(double cost_a, double score_a, double cost_b, double score_b) {
  return cost_a <= cost_b && score_a <= score_b && (cost_a < cost_b || score_a < score_b);
}

bool dominates_per_scene(const std::vector<double>& cost_a, const std::vector<double>& score_a,
                         const std::vector<double>& cost_b, const std::vector<double>& score_b) {
  const std::size_t n = cost_a.size();
  if (score_a.size() != n || cost_b.size() != n || score_b.size() != n)
    throw std::invalid_argument("dominates_per_scene: every entry needs a cost and a score in every scene");
  bool strictly = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (cost_a[i] > cost_b[i] || score_a[i] > score_b[i]) return false;
    strictly = strictly || cost_a[i] < cost_b[i] || score_a[i] < score_b[i];
  }
  return strictly;
}

std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& score) {
  if (cost.size() != score.size()) throw std::invalid_argument("pareto_front: one cost and one score per entry");
  std::vector<bool> front(cost.size(), true);
  for (std::size_t k = 0; k < cost.size(); ++k)
    for (std::size_t j = 0; j < cost.size() && front[k]; ++j)
      if (j != k && dominates(cost[j], score[j], cost[k], score[k])) front[k] = false;
  return front;
}

std::vector<bool> pareto_front_per_scene(const std::vector<std::vector<double>>& cost,
                                         const std::vector<std::vector<double>>& score) {
  if (cost.size() != score.size())
    throw std::invalid_argument("pareto_front_per_scene: one cost and one score list per entry");
  std::vector<bool> front(cost.size(), true);
  for (std::size_t k = 0; k < cost.size(); ++k)
    for (std::size_t j = 0; j < cost.size() && front[k]; ++j)
      if (j != k && dominates_per_scene(cost[j], score[j], cost[k], score[k])) front[k] = false;
  return front;
}

}  // namespace adem::bench
