#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace vtt::config {

/// ` (did you mean "speed"?)` when one of `candidates` is a plausible misspelling of `word`
/// (Levenshtein distance at most max(2, |word| / 3)), else an empty string.
std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& candidates);

/// `candidates` joined with ", " for "allowed keys: ..." lists.
std::string join_names(const std::vector<std::string_view>& candidates);

}  // namespace vtt::config
