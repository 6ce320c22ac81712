// --shard K/N: case index i belongs to shard (i mod N) + 1. Round robin spreads the grid's slow
// corners (long runs, a slow controller) over all shards, and depends on nothing but the index.
#pragma once

#include <cstddef>
#include <string>

namespace ahcsim {

struct Shard {
  std::size_t k = 1;  // 1-based
  std::size_t n = 1;
  bool Contains(std::size_t case_index) const { return case_index % n == k - 1; }
  std::string Text() const { return std::to_string(k) + "/" + std::to_string(n); }
};

// "K/N" with 1 <= K <= N <= 100000. Throws std::invalid_argument with the problem.
Shard ParseShard(const std::string& text);

}  // namespace ahcsim
