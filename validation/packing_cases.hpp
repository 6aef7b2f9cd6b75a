#pragma once
// Validation cases on whole depositions: regimes, the Ad collapse, the paper's tables (packing_cases.cpp).
#include <vector>

#include "validation/cases.hpp"

namespace adem::validation {

std::vector<Check> regimes(bool quick);
std::vector<Check> equal_ad(bool quick);
std::vector<Check> equal_ad_elastic(bool quick);
std::vector<Check> equal_ad_similar(bool quick);
std::vector<Check> paper_tables(bool quick);

}  // namespace adem::validation
