#pragma once
// Validation cases on whole depositions: regimes, the Ad collapse, the paper's tables (packing_cases.cpp). Each
// case runs its depositions (their wall times told to `done`) and checks them; its _scenes function lists the
// resolved scenes it will deposit, for the estimate before a run (estimate.hpp).
#include <vector>

#include "validation/cases.hpp"

namespace adem::validation {

std::vector<Check> regimes(bool quick, const Deposited& done);
std::vector<Check> equal_ad(bool quick, const Deposited& done);
std::vector<Check> equal_ad_elastic(bool quick, const Deposited& done);
std::vector<Check> equal_ad_similar(bool quick, const Deposited& done);
std::vector<Check> paper_tables(bool quick, const Deposited& done);

std::vector<scene::SceneConfig> regimes_scenes(bool quick);
std::vector<scene::SceneConfig> equal_ad_scenes(bool quick);
std::vector<scene::SceneConfig> equal_ad_elastic_scenes(bool quick);
std::vector<scene::SceneConfig> equal_ad_similar_scenes(bool quick);
std::vector<scene::SceneConfig> paper_tables_scenes(bool quick);

}  // namespace adem::validation
