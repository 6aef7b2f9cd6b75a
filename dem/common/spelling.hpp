#pragma once
// "Did you mean": the closest of a list of names to a mistyped one, by edit distance (insertions, deletions,
// substitutions and swaps of neighbours, each 1: the optimal-string-alignment distance). A name is offered only
// when it is close enough to be the intended one: at most 2 edits, and at most a third of the longer name.
#include <string>
#include <vector>

namespace adem::spelling {

std::size_t edit_distance(const std::string& a, const std::string& b);

// The closest candidate, or "" when none is close enough.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" for the closest candidate, or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace adem::spelling
