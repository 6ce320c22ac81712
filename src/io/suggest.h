// Did-you-mean for refused names: the closest candidate by edit distance.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ahcsim {

// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions ("tpye" -> "type"
// costs 1), the commonest typing slip.
std::size_t EditDistance(std::string_view a, std::string_view b);

// The closest candidate when at most a third of the characters differ (or one edit); otherwise
// the only candidate with the same last dotted segment ("duration_s" -> "run.duration_s").
std::optional<std::string> Suggest(const std::string& given,
                                   const std::vector<std::string>& candidates);

}  // namespace ahcsim
