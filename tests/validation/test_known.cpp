// Verification and comparison apart (validation/known_differences.hpp): a comparison check that disagrees with the
// paper for a known reason passes while it stays on our reference, fails when it moves off it, and is reported when
// it comes to agree with the paper; verification cases have no such excuse.
#include <catch2/catch.hpp>
#include <string>

#include "validation/known_differences.hpp"
#include "validation/runner.hpp"

using namespace adem::validation;
using Catch::Matchers::Contains;

namespace {
const std::vector<KnownDifference> list = {{"demo", "phi", 0.20, 0.02, "denser where impacts stick"}};

CaseResult run_of(double measured) {
  CaseResult r;
  r.name = "demo";
  r.kind = Kind::comparison;
  r.checks = {absolute("phi", 0.155, measured, 0.03, "paper value +- 0.03"),
              absolute("Z", 2.24, 2.30, 0.2, "paper value +- 0.2")};
  apply_known_differences(r.name, r.checks, list);
  return r;
}
}  // namespace

TEST_CASE("a known difference passes on its reference and fails off it", "[validation][known]") {
  const CaseResult on = run_of(0.205);   // off the paper by 0.05, on our reference within 0.02
  const CaseResult off = run_of(0.240);  // off both: a regression
  const CaseResult gone = run_of(0.160); // agrees with the paper now
  CHECK(on.checks[0].status() == Status::differs);
  CHECK(off.checks[0].status() == Status::regressed);
  CHECK(gone.checks[0].status() == Status::unexpected);
  CHECK(on.checks[1].status() == Status::agrees);  // the entry touches only the check it names
  CHECK_FALSE(on.checks[1].known);
  CHECK(on.pass());
  CHECK_FALSE(off.pass());
  CHECK(gone.pass());
  const Tally t = tally({on, off, gone});
  CHECK(t.checks == 6);
  CHECK(t.failed == 1);
  CHECK(t.known == 1);
  CHECK(t.unexpected == 1);
  CHECK_THAT(table({on}), Contains("known"));
  CHECK_THAT(table({off}), Contains("NO: regressed"));
  CHECK_THAT(table({gone}), Contains("yes: known gone"));
  CHECK_THAT(known_list({on}), Contains("denser where impacts stick"));
  CHECK_THAT(known_list({on}), Contains("reference 0.2 +- 0.02"));
}

TEST_CASE("without an entry a disagreement fails, and a stale entry fails its case", "[validation][known]") {
  CaseResult r;
  r.name = "demo";
  r.checks = {absolute("phi", 0.155, 0.205, 0.03, "paper value +- 0.03")};
  CHECK(r.checks[0].status() == Status::fails);
  CHECK_FALSE(r.pass());
  std::vector<Check> renamed = {absolute("phi (slab)", 0.155, 0.205, 0.03, "paper value +- 0.03")};
  apply_known_differences("demo", renamed, list);
  REQUIRE(renamed.size() == 2);
  CHECK(renamed[1].status() == Status::fails);
  CHECK_THAT(renamed[1].quantity, Contains("known difference 'phi'"));
}

TEST_CASE("only comparison cases have known differences", "[validation][known]") {
  for (const KnownDifference& k : known_differences()) {
    CAPTURE(k.case_name, k.quantity);
    const auto chosen = select(false, k.case_name);  // an unknown case name throws
    REQUIRE(chosen.size() == 1);
    CHECK(chosen.front()->kind == Kind::comparison);
    CHECK(k.tolerance > 0.0);
    CHECK_FALSE(k.reason.empty());
  }
  for (const Case& c : cases())
    if (c.name == "equal-ad-elastic" || c.name == "equal-ad-similar" || c.quick) CHECK(c.kind == Kind::verification);
}
