#include "validation/estimate.hpp"

#include <algorithm>

namespace adem::validation {

RunEstimate estimate(const std::vector<const Case*>& chosen, bool quick, const workflow::CostRecord& record) {
  RunEstimate e;
  for (const Case* c : chosen) {
    const auto scenes = distinct_scenes(c->scenes(quick));
    if (scenes.empty()) continue;
    CaseEstimate ce{c, scenes.size(), 0, 0.0};
    std::vector<double> cost;
    for (const auto& cfg : scenes) {
      const auto it = record.cases.find(workflow::case_key(cfg));
      cost.push_back(it == record.cases.end() ? 0.0 : it->second.wall_time_s);
      if (it != record.cases.end()) ++ce.recorded;
    }
    for (std::size_t k = 0; k < cost.size(); k += 2)  // two at a time, as the packing cases run them
      ce.wall_s += k + 1 < cost.size() ? std::max(cost[k], cost[k + 1]) : cost[k];
    e.depositions += ce.depositions;
    e.recorded += ce.recorded;
    e.wall_s += ce.wall_s;
    e.cases.push_back(ce);
  }
  return e;
}

bool worth_saying(const RunEstimate& e) {
  return e.wall_s > workflow::estimate_worth_saying_s || e.recorded < e.depositions;
}

std::string describe(const RunEstimate& e) {
  if (e.recorded == 0)
    return "no recorded costs for its " + std::to_string(e.depositions) + " depositions (no estimate)";
  std::vector<CaseEstimate> longest = e.cases;
  std::stable_sort(longest.begin(), longest.end(),
                   [](const CaseEstimate& a, const CaseEstimate& b) { return a.wall_s > b.wall_s; });
  std::string s = "estimate from recorded costs: " + workflow::duration_text(e.wall_s) + " (" +
                  std::to_string(e.recorded) + " of " + std::to_string(e.depositions) + " depositions recorded";
  if (!longest.empty() && longest.front().wall_s > 0.0) {
    s += "; the longest";
    for (std::size_t k = 0; k < longest.size() && k < 3 && longest[k].wall_s > 0.0; ++k)
      s += std::string(k ? ", " : " ") + longest[k].c->name + " (" + workflow::duration_text(longest[k].wall_s) + ")";
  }
  s += ")";
  if (e.recorded < e.depositions)
    s += "; " + std::to_string(e.depositions - e.recorded) + " depositions without a recorded cost, not counted";
  return s;
}

void record_deposition(const std::string& case_name, const scene::SceneConfig& resolved, double wall_time_s,
                       const std::filesystem::path& file) {
  workflow::CostRecord r = workflow::read_costs(file);
  r.cases[workflow::case_key(resolved)] = {wall_time_s, "validate", case_name, ""};
  workflow::write_costs(r, file);
}

}  // namespace adem::validation
