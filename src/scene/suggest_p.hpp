// "Did you mean" hints for misspelt keys and names.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string_view>

namespace rastrum::scene::detail {

// Optimal string alignment distance (Levenshtein plus adjacent transpositions), ASCII
// case-insensitive. Stops early and returns a value > limit once the distance exceeds it.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit);

// The candidate closest to `word` when it is close enough to be a likely typo: at most one
// edit for short words, two for longer ones. Ties go to the earlier candidate.
std::optional<std::string_view> closest_match(std::string_view word,
                                              std::initializer_list<std::string_view> candidates);
std::optional<std::string_view> closest_match(std::string_view word,
                                              std::span<const std::string_view> candidates);

}  // namespace rastrum::scene::detail
