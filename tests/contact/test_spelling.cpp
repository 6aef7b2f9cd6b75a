// "Did you mean" (dem/common/spelling.hpp): the edit distance on worked pairs, and the closest name offered only
// within the allowed distance (both sides of it).
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "dem/common/spelling.hpp"

using namespace adem::spelling;

TEST_CASE("edit distance: insertions, deletions, substitutions, swaps of neighbours", "[spelling][unit]") {
  CHECK(edit_distance("deposit", "deposit") == 0);
  CHECK(edit_distance("depositt", "deposit") == 1);  // one insertion
  CHECK(edit_distance("analyse", "analyze") == 1);   // one substitution
  CHECK(edit_distance("slepe", "sleep") == 1);       // one swap of neighbours
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);
}

TEST_CASE("the closest name within two edits and a third of its length", "[spelling][unit]") {
  const std::vector<std::string> names = {"deposit", "analyze", "figure", "sweep", "bench"};
  CHECK(closest("depositt", names) == "deposit");
  CHECK(closest("analyse", names) == "analyze");
  CHECK(closest("swep", names) == "sweep");        // 1 edit of 5 letters: allowed (5/3 = 1)
  CHECK(closest("swap", names).empty());           // 2 edits of 5 letters: more than a third
  CHECK(closest("figurexx", names) == "figure");   // 2 edits of 8 letters
  CHECK(closest("figurexxx", names).empty());      // 3 edits: never
  CHECK(closest("", names).empty());
  CHECK(did_you_mean("benc", names) == " (did you mean 'bench'?)");
  CHECK(did_you_mean("nonsense", names).empty());
}
