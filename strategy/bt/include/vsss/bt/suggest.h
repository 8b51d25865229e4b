#pragma once
// "Did you mean" for names typed by people: the closest known name by edit distance.
#include <cstddef>
#include <string>
#include <string_view>

namespace vsss::bt {

// Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t editDistance(std::string_view a, std::string_view b);

// " (did you mean 'NAME'?)" for the known name closest to `word` when it is at most 2 edits away
// (ties: the first), else "". `known` is any range of things convertible to std::string_view.
template <class Range>
std::string didYouMean(std::string_view word, const Range& known) {
  constexpr std::size_t kLongest = 64;  // longer names are not typos worth a quadratic search
  if (word.size() > kLongest) return {};
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& candidate : known) {
    const std::string_view name(candidate);
    if (name.size() > kLongest) continue;
    const std::size_t d = editDistance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

}  // namespace vsss::bt
