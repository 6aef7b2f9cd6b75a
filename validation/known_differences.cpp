#include "validation/known_differences.hpp"

namespace adem::validation {

namespace {

// The regression tolerances: about two seed standard deviations of one N = 1000 packing (docs/reproduction.md,
// Table 3 at the paper's sizes: sd φ 0.004–0.010, Z 0.03–0.04), so that a rerun by a changed engine stays inside
// and a change of the physics does not.
constexpr double phi_tolerance = 0.02;
constexpr double z_tolerance = 0.1;
// A difference of two packings (Table 1's L = 40 r_p against 20 r_p) scatters by about √2 seed sd.
constexpr double difference_tolerance = 0.03;

const std::string dense_where_sticking =
    "where every impact sticks our packings are denser than the paper's, and its asymptote lies below our "
    "hit-and-stick limit: a difference of the phi measure or the deposit, not of the rolling yield "
    "(docs/reproduction.md, \"Differences from the paper\")";
const std::string too_many_contacts =
    "our Z is 0.2-0.7 above the paper's in the adhesion regime at the literal rolling yield theta_crit R; the "
    "readings of the rolling yield move it (docs/reproduction.md, \"Readings of the rolling yield\")";
const std::string denser_at_large_ad =
    "at Ad >= 5 our packings are 0.05-0.07 denser than the paper's at the literal rolling yield theta_crit R; a "
    "rolling yield about twice as strong (theta_crit against r_p, or a fixed 50 nm length) brings them to the "
    "paper's phi (docs/reproduction.md, \"Differences from the paper\", \"Readings of the rolling yield\")";
const std::string box_sensitivity =
    "our phi(L 40) - phi(L 20) is +0.02-0.025 where the paper's is <= 0.005: one seed each, about two standard "
    "deviations of a difference (seed sd of phi about 0.01 at L 20; docs/reproduction.md, Table 1)";
const std::string corner_contacts =
    "in the random-close corner our Z counts touching spheres only (4.2-4.8 at phi 0.61-0.63); counting near "
    "contacts within 0.2-0.5 % of d gives 5.3-5.7 there and changes Z by < 0.01 in the adhesion regime: the "
    "paper's contact criterion is not stated (docs/reproduction.md, \"Readings of Z\")";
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
      {"paper-tables", "Table 1 r_p 1 um: phi(L 40) - phi(L 20)", 0.0254, difference_tolerance, box_sensitivity},
      {"paper-tables", "Table 1 r_p 5 um: phi(L 40) - phi(L 20)", 0.0207, difference_tolerance, box_sensitivity},
      {"paper-tables", "Table 1 r_p 1 um, L 20: phi", 0.2009, phi_tolerance, denser_at_large_ad},
      {"paper-tables", "Table 1 r_p 1 um, L 40: phi", 0.2262, phi_tolerance, denser_at_large_ad},
      {"paper-tables", "Table 1 r_p 5 um, L 20: phi", 0.3169, phi_tolerance, denser_at_large_ad},
      {"paper-tables", "Table 1 r_p 5 um, L 40: phi", 0.3376, phi_tolerance, denser_at_large_ad},
      {"paper-tables", "Table 3 case a: phi", 0.2009, phi_tolerance, denser_at_large_ad},
      {"paper-tables", "Table 3 case b: phi", 0.3169, phi_tolerance, denser_at_large_ad},
      {"paper-tables", "Table 1 r_p 1 um, L 40: Z", 2.4902, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 1 r_p 5 um, L 20: Z", 3.4547, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 1 r_p 5 um, L 40: Z", 3.4851, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 1 r_p 10 um, L 20: Z", 3.7543, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 1 r_p 10 um, L 40: Z", 3.7994, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 3 case b: Z", 3.4547, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 3 case c: Z", 3.7543, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 3 case d: Z", 4.0374, z_tolerance, too_many_contacts},
      {"paper-tables", "Table 3 case f: Z", 4.2720, z_tolerance, corner_contacts},
      {"paper-tables", "Table 3 case g: Z", 4.3429, z_tolerance, corner_contacts},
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
