#pragma once
// Runs validation cases and reports them: a table for people, JSON for machines, Markdown for the docs.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "validation/cases.hpp"

namespace adem::validation {

struct CaseResult {
  std::string name, description;
  std::vector<Check> checks;
  double seconds = 0.0;
  bool pass() const;
};

// only: run just this case (empty = all of the mode). Throws InputError for an unknown case name. `progress` is
// told of each case as it starts (result null) and as it ends, with its position k of n.
using Progress = std::function<void(const std::string& name, const CaseResult* result, std::size_t k, std::size_t n)>;
std::vector<CaseResult> run(bool quick, const std::string& only, const Progress& progress = {});

std::string table(const std::vector<CaseResult>& r);
void write_reports(const std::vector<CaseResult>& r, bool quick, const std::filesystem::path& dir);

}  // namespace adem::validation
