#include "workflow/costs.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"

namespace adem::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* format_name = "adem case costs 1";

void keep_longest(Estimate& e) {
  std::stable_sort(e.longest.begin(), e.longest.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (e.longest.size() > 3) e.longest.resize(3);
}

}  // namespace

std::string duration_text(double s) {
  char buf[32];
  if (s < 90.0)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400.0)
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60.0);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600.0);
  return buf;
}

std::string case_key(const scene::SceneConfig& resolved) {
  // FNV-1a, 64 bit: offset basis 14695981039346656037, prime 1099511628211.
  std::uint64_t h = 14695981039346656037ULL;
  for (const char ch : scene::scene_identity(resolved)) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

const CaseCost* CostRecord::find(const SweepCase& c) const {
  const auto it = cases.find(case_key(c.config));
  return it == cases.end() ? nullptr : &it->second;
}

CostRecord read_costs(const fs::path& file) {
  CostRecord r;
  if (!fs::exists(file)) return r;
  std::ifstream in(file);
  const json j = json::parse(in, nullptr, false);
  auto bad = [&](const std::string& why) {
    std::string msg = file.string();
    msg += " is not a cost record (";
    msg += why + ")";
    return InputError("", msg);
  };
  if (j.is_discarded() || !j.is_object()) throw bad("not JSON");
  if (j.value("format", std::string()) != format_name) {
    std::string why = "format is not \"";
    why += format_name;
    why += "\"";
    throw bad(why);
  }
  if (!j.contains("cases") || !j["cases"].is_object()) throw bad("no \"cases\" object");
  for (const auto& [key, v] : j["cases"].items()) {
    if (!v.is_object() || !v.contains("wall_time_s") || !v["wall_time_s"].is_number() ||
        !(v["wall_time_s"].get<double>() >= 0.0))
    {
      std::string why = "case ";
      why += key;
      why += " has no wall_time_s >= 0";
      throw bad(why);
    }
    r.cases[key] = {v["wall_time_s"].get<double>(), v.value("plan", std::string()), v.value("case", std::string()),
                    v.value("label", std::string())};
  }
  return r;
}

void add_finished(CostRecord& record, const SweepPlan& plan, const fs::path& out) {
  for (const auto& c : plan.cases) {
    if (!case_finished(out, c)) continue;
    std::ifstream in(case_dir(out, c.index) / "summary.json");
    const json s = json::parse(in, nullptr, false);
    if (s.is_discarded() || !s.contains("wall_time_s") || !s["wall_time_s"].is_number()) continue;
    record.cases[case_key(c.config)] = {s["wall_time_s"].get<double>(), plan.name, case_folder(c.index), c.label};
  }
}

void write_costs(const CostRecord& record, const fs::path& file) {
  json cases = json::object();
  for (const auto& [key, c] : record.cases)
    cases[key] = {{"wall_time_s", c.wall_time_s}, {"plan", c.plan}, {"case", c.case_folder}, {"label", c.label}};
  const json j = {{"format", format_name},
                  {"about", "wall time of each finished sweep case, keyed by the digest of its scene identity "
                            "(docs/sweeps.md, \"Estimates\")"},
                  {"cases", cases}};
  io::write_text_atomically(file, j.dump(1) + "\n");
}

void record_finished(const SweepPlan& plan, const fs::path& out, const fs::path& file) {
  CostRecord r = read_costs(file);
  add_finished(r, plan, out);
  write_costs(r, file);
}

Estimate estimate(const std::vector<const SweepCase*>& todo, const CostRecord& record, int jobs) {
  Estimate e;
  e.cases = todo.size();
  std::vector<double> free_at(static_cast<std::size_t>(std::max(1, jobs)), 0.0);
  for (const SweepCase* c : todo) {
    const CaseCost* cost = record.find(*c);
    if (cost == nullptr) continue;
    ++e.recorded;
    e.summed_s += cost->wall_time_s;
    auto slot = std::min_element(free_at.begin(), free_at.end());  // the first process to become free
    *slot += cost->wall_time_s;
    e.longest.emplace_back(c, cost->wall_time_s);
  }
  e.wall_s = *std::max_element(free_at.begin(), free_at.end());
  keep_longest(e);
  return e;
}

Estimate one_after_another(const std::vector<Estimate>& parts) {
  Estimate total;
  for (const auto& e : parts) {
    total.cases += e.cases;
    total.recorded += e.recorded;
    total.summed_s += e.summed_s;
    total.wall_s += e.wall_s;
    total.longest.insert(total.longest.end(), e.longest.begin(), e.longest.end());
  }
  keep_longest(total);
  return total;
}

bool worth_saying(const Estimate& e) {
  return e.cases > 0 && (e.wall_s > estimate_worth_saying_s || e.recorded < e.cases);
}

std::string describe(const Estimate& e, int jobs) {
  std::string s;
  if (e.recorded > 0) {
    s = "estimate from recorded costs: ";
    s += duration_text(e.wall_s);
    s += " on ";
    s += std::to_string(jobs);
    s += jobs == 1 ? " job (" : " jobs (";
    s += duration_text(e.summed_s);
    s += " summed over ";
    s += std::to_string(e.recorded);
    s += " of ";
    s += std::to_string(e.cases);
    s += " cases; the longest";
    for (std::size_t k = 0; k < e.longest.size(); ++k) {
      const SweepCase& c = *e.longest[k].first;
      s += k == 0 ? " " : ", ";
      s += case_folder(c.index);
      if (!c.label.empty()) {
        s += " ";
        s += c.label;
      }
      s += " (";
      s += duration_text(e.longest[k].second);
      s += ")";
    }
    s += ")";
  }
  const std::size_t unknown = e.cases - e.recorded;
  if (unknown > 0) {
    if (!s.empty()) s += "; ";
    s += std::to_string(unknown);
    s += " of ";
    s += std::to_string(e.cases);
    s += " cases without a recorded cost";
    s += e.recorded > 0 ? ", not counted" : " (no estimate)";
  }
  return s;
}

}  // namespace adem::workflow
