#pragma once
// Shared pieces of the adem command line: the material/sphere options (same names everywhere, kebab case of
// the scene keys), error-key translation and output helpers.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "dem/twobody/experiments.hpp"

namespace adem::cli {

// Options that describe a contact pair; bound to a PairSetup.
struct PairOptions {
  twobody::PairSetup setup;
  std::string model = "jkr";
};

void add_pair_options(CLI::App& cmd, PairOptions& o);
// Resolves the model name and validates everything (InputError on bad input).
twobody::PairSetup resolve(const PairOptions& o);

// The sweep plans behind the figures: the source tree's validation/plans, or, for an installed adem whose source
// tree is gone, <prefix>/share/adem/plans beside <prefix>/bin/adem (cmake --install).
std::string default_plans_dir();

// Prints JSON to stdout (pretty) and, if path is not empty, writes it atomically to path.
void emit_json(const nlohmann::json& j, const std::string& path, bool to_stdout);

}  // namespace adem::cli
