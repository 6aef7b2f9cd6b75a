#pragma once
// summary.json of a deposition: the structure (φ, Z), the counts, the time step and the work skipped.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "dem/io/provenance.hpp"
#include "dem/scene/deposition.hpp"

namespace adem::workflow {

nlohmann::json run_summary(const scene::Deposition& dep, double wall_time_s, const io::Provenance& prov);
void print_run_summary(const nlohmann::json& s, const std::filesystem::path& dir);

}  // namespace adem::workflow
