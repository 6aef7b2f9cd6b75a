#include "validation/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"
#include "validation/known_differences.hpp"
#include "workflow/costs.hpp"

namespace adem::validation {

bool CaseResult::pass() const {
  for (const auto& c : checks)
    if (!c.ok()) return false;
  return !checks.empty();
}

Tally tally(const std::vector<CaseResult>& results) {
  Tally t;
  for (const auto& r : results) {
    t.seconds += r.seconds;
    for (const auto& c : r.checks) {
      ++t.checks;
      const Status s = c.status();
      if (!c.ok()) ++t.failed;
      if (s == Status::differs) ++t.known;
      if (s == Status::unexpected) ++t.unexpected;
    }
  }
  return t;
}

std::vector<const Case*> select(bool quick, const std::string& only) {
  std::vector<const Case*> chosen;
  for (const auto& c : cases()) {
    if (!only.empty() && c.name != only) continue;
    if (only.empty() && quick && !c.quick) continue;
    chosen.push_back(&c);
  }
  if (!only.empty() && chosen.empty()) {
    std::string names;
    for (const auto& c : cases()) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError("case", "unknown case '" + only + "' (one of " + names + ")");
  }
  return chosen;
}

std::vector<CaseResult> run(bool quick, const std::string& only, const Progress& progress, const Deposited& deposited) {
  const std::vector<const Case*> chosen = select(quick, only);
  std::vector<CaseResult> out;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const Case& c = *chosen[k];
    if (progress) progress(c.name, nullptr, k + 1, chosen.size());
    CaseResult r{c.name, c.description, c.kind, {}, 0.0, {}};
    const Deposited collect = [&](const scene::SceneConfig& cfg, double wall_s) {
      r.depositions.push_back({workflow::case_key(cfg), wall_s});
      if (deposited) deposited(cfg, wall_s);
    };
    const auto t0 = std::chrono::steady_clock::now();
    r.checks = c.run(quick, collect);
    // The references are measured at the paper's sizes: a quick (reduced) run is judged against the paper alone.
    if (!quick) apply_known_differences(c.name, r.checks);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (progress) progress(c.name, &r, k + 1, chosen.size());
    out.push_back(std::move(r));
  }
  return out;
}

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
std::string tol(const Check& c) {
  if (c.kind == "bool") return "-";
  return (c.kind == "rel" ? "rel " : "abs ") + num(c.tolerance);
}
// The table's last column: yes / NO, and for a known difference "known" (within its reference), "NO: regressed"
// (off it) or "yes: known gone" (agrees with the paper now).
std::string verdict(const Check& c) {
  switch (c.status()) {
    case Status::agrees: return "yes";
    case Status::fails: return "NO";
    case Status::differs: return "known";
    case Status::regressed: return "NO: regressed";
    case Status::unexpected: return "yes: known gone";
  }
  return "?";
}
}  // namespace

// The quantity column is as wide as its longest entry: a quantity is never cut.
std::string table(const std::vector<CaseResult>& r) {
  std::size_t width = std::string("quantity").size();
  for (const auto& cr : r)
    for (const auto& c : cr.checks) width = std::max(width, c.quantity.size());
  std::ostringstream os;
  auto row = [&](const std::string& name, const std::string& quantity, const std::string& expected,
                 const std::string& measured, const std::string& tolerance, const std::string& pass) {
    char cells[256];
    std::snprintf(cells, sizeof cells, " %12s %12s %11s %s\n", expected.c_str(), measured.c_str(), tolerance.c_str(),
                  pass.c_str());
    os << name << std::string(name.size() < 26 ? 26 - name.size() : 1, ' ') << quantity
       << std::string(width - quantity.size(), ' ') << cells;
  };
  row("case", "quantity", "expected", "measured", "tolerance", "pass");
  for (const auto& cr : r)
    for (const auto& c : cr.checks)
      row(cr.name, c.quantity, num(c.expected), num(c.measured), tol(c), verdict(c));
  return os.str();
}

std::string known_list(const std::vector<CaseResult>& r) {
  std::ostringstream os;
  for (const auto& cr : r)
    for (const auto& c : cr.checks) {
      if (!c.known) continue;
      os << "  " << cr.name << ", " << c.quantity << ": " << to_string(c.status()) << "; expected " << num(c.expected)
         << ", ours " << num(c.measured) << " (reference " << num(c.reference) << " +- " << num(c.reference_tolerance)
         << "): " << c.known_reason << "\n";
    }
  return os.str();
}

void write_reports(const std::vector<CaseResult>& r, bool quick, const std::filesystem::path& dir) {
  nlohmann::json j;
  j["quick"] = quick;
  const Tally t = tally(r);
  std::ostringstream md;
  md << "# adem validate" << (quick ? " --quick" : "") << "\n\n| case | quantity | expected | measured | tolerance | "
     << "pass | why this tolerance |\n|---|---|---|---|---|---|---|\n";
  for (const auto& cr : r) {
    nlohmann::json jc;
    jc["name"] = cr.name;
    jc["description"] = cr.description;
    jc["seconds"] = cr.seconds;
    jc["pass"] = cr.pass();
    jc["kind"] = cr.kind == Kind::comparison ? "comparison" : "verification";
    for (const auto& c : cr.checks) {
      nlohmann::json jk = {{"quantity", c.quantity}, {"expected", c.expected}, {"measured", c.measured},
                           {"tolerance", c.tolerance}, {"kind", c.kind}, {"reason", c.reason}, {"pass", c.ok()},
                           {"agrees", c.pass}, {"status", to_string(c.status())}};
      if (c.known)
        jk["known_difference"] = {
            {"reference", c.reference}, {"tolerance", c.reference_tolerance}, {"reason", c.known_reason}};
      jc["checks"].push_back(jk);
      const std::string v = verdict(c);
      md << "| " << cr.name << " | " << c.quantity << " | " << num(c.expected) << " | " << num(c.measured) << " | "
         << tol(c) << " | " << (c.ok() ? v : "**" + v + "**") << " | "
         << (c.known ? c.reason + "; known difference (reference " + num(c.reference) + " ± " +
                           num(c.reference_tolerance) + "): " + c.known_reason
                     : c.reason)
         << " |\n";
    }
    j["cases"].push_back(jc);
  }
  j["checks"] = t.checks;
  j["failed"] = t.failed;
  j["known_differences"] = t.known;
  j["known_differences_gone"] = t.unexpected;
  md << "\n" << t.checks - t.failed << " of " << t.checks << " checks pass";
  if (t.known > 0) md << ", " << t.known << " of them known differences from the paper";
  md << ".\n";
  io::write_text_atomically(dir / "validation.json", j.dump(2) + "\n");
  io::write_text_atomically(dir / "validation.md", md.str());
}

}  // namespace adem::validation
