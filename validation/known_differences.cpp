#include "validation/known_differences.hpp"

namespace adem::validation {

namespace {

// The regression tolerances: about two seed standard deviations of one N = 1000 packing (docs/reproduction.md,
// Table 3 at the paper's sizes: sd φ 0.004–0.010, Z 0.03–0.04), so that a rerun by a changed engine stays inside
// and a change of the physics does not.
constexpr double phi_tolerance = 0.02;
constexpr double z_tolerance = 0.1;

const std::string dense_where_sticking =
    "where every impact sticks our packings are denser than the paper's, and its asymptote lies below our "
    "hit-and-stick limit: a difference of the phi measure or the deposit, not of the rolling yield "
    "(docs/reproduction.md, \"Differences from the paper\")";
const std::string too_many_contacts =
    "our Z is 0.2-0.7 above the paper's in the adhesion regime at the literal rolling yield theta_crit R; the "
    "readings of the rolling yield move it (docs/reproduction.md, \"Readings of the rolling yield\")";
const std::string not_ad_alone =
    "phi depends on w/(E R) as well as on Ad: at fixed E the 1 um spheres have 10x the w/(E R) of the others, 4.6x "
    "the hysteresis per impact energy, and pack looser; at equal w/(E R) the three agree (equal-ad-elastic). A "
    "finding, docs/validation.md";
const std::string pulled_by_the_outlier =
    "agrees with the 10 um row at the same w/(E R) (equal-ad-elastic); here the looser 1 um row pulls the grand "
    "mean below both (docs/validation.md)";

}  // namespace

const std::vector<KnownDifference>& known_differences() {
  // The references: adem validate --case NAME at the paper's sizes (docs/validation.md, "Verification and
  // comparison", with the date and the command).
  static const std::vector<KnownDifference> all = {
      {"regimes", "asymptotic Ad = 100: phi", 0.1715, phi_tolerance, dense_where_sticking},
      {"regimes", "adhesion Ad = 4.8: Z", 3.754, z_tolerance, too_many_contacts},
      {"equal-ad", "Ad 4.8, r_p 1 um, w 30 mJ/m2: phi (mean of 2 seeds)", 0.3538, phi_tolerance, not_ad_alone},
      {"equal-ad", "Ad 4.8, r_p 5 um, w 15 mJ/m2: phi (mean of 2 seeds)", 0.3983, phi_tolerance,
       pulled_by_the_outlier},
  };
  return all;
}

void apply_known_differences(const std::string& case_name, std::vector<Check>& checks,
                             const std::vector<KnownDifference>& known) {
  for (const KnownDifference& k : known) {
    if (k.case_name != case_name) continue;
    bool found = false;
    for (Check& c : checks) {
      if (c.quantity != k.quantity) continue;
      found = true;
      c.known = true;
      c.reference = k.reference;
      c.reference_tolerance = k.tolerance;
      c.known_reason = k.reason;
    }
    if (!found)
      checks.push_back(boolean("known difference '" + k.quantity + "' names a check of this case", true, false,
                               "validation/known_differences.cpp: an entry for a quantity the case does not report"));
  }
}

}  // namespace adem::validation
