#pragma once
/// @file text.hpp
/// Small text helpers for configuration-time messages.

#include <string>
#include <string_view>
#include <vector>

namespace ganglion {

/// Levenshtein edit distance between a and b.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidates closest to `word` (at most `max_results`, edit distance
/// at most max(2, |word|/3)), nearest first; empty when none is close.
std::vector<std::string> nearest_names(std::string_view word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_results = 3);

/// " (did you mean 'x'?)" or " (did you mean 'x' or 'y'?)", or "" when no
/// candidate is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace ganglion
