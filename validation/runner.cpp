#include "validation/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"

namespace adem::validation {

bool CaseResult::pass() const {
  for (const auto& c : checks)
    if (!c.pass) return false;
  return !checks.empty();
}

std::vector<CaseResult> run(bool quick, const std::string& only, const Progress& progress) {
  std::vector<CaseResult> out;
  std::vector<const Case*> chosen;
  for (const auto& c : cases()) {
    if (!only.empty() && c.name != only) continue;
    if (only.empty() && quick && !c.quick) continue;
    chosen.push_back(&c);
  }
  const bool found = only.empty() || !chosen.empty();
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const Case& c = *chosen[k];
    if (progress) progress(c.name, nullptr, k + 1, chosen.size());
    const auto t0 = std::chrono::steady_clock::now();
    CaseResult r{c.name, c.description, c.run(quick), 0.0};
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (progress) progress(c.name, &r, k + 1, chosen.size());
    out.push_back(std::move(r));
  }
  if (!found) {
    std::string names;
    for (const auto& c : cases()) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError("case", "unknown case '" + only + "' (one of " + names + ")");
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
      row(cr.name, c.quantity, num(c.expected), num(c.measured), tol(c), c.pass ? "yes" : "NO");
  return os.str();
}

void write_reports(const std::vector<CaseResult>& r, bool quick, const std::filesystem::path& dir) {
  nlohmann::json j;
  j["quick"] = quick;
  std::size_t checks = 0, failed = 0;
  std::ostringstream md;
  md << "# adem validate" << (quick ? " --quick" : "") << "\n\n| case | quantity | expected | measured | tolerance | "
     << "pass | why this tolerance |\n|---|---|---|---|---|---|---|\n";
  for (const auto& cr : r) {
    nlohmann::json jc;
    jc["name"] = cr.name;
    jc["description"] = cr.description;
    jc["seconds"] = cr.seconds;
    jc["pass"] = cr.pass();
    for (const auto& c : cr.checks) {
      ++checks;
      if (!c.pass) ++failed;
      jc["checks"].push_back({{"quantity", c.quantity}, {"expected", c.expected}, {"measured", c.measured},
                              {"tolerance", c.tolerance}, {"kind", c.kind}, {"reason", c.reason}, {"pass", c.pass}});
      md << "| " << cr.name << " | " << c.quantity << " | " << num(c.expected) << " | " << num(c.measured) << " | "
         << tol(c) << " | " << (c.pass ? "yes" : "**NO**") << " | " << c.reason << " |\n";
    }
    j["cases"].push_back(jc);
  }
  j["checks"] = checks;
  j["failed"] = failed;
  md << "\n" << checks - failed << " of " << checks << " checks pass.\n";
  io::write_text_atomically(dir / "validation.json", j.dump(2) + "\n");
  io::write_text_atomically(dir / "validation.md", md.str());
}

}  // namespace adem::validation
