#include "sweep/shard.h"

#include <charconv>
#include <stdexcept>

namespace ahcsim {

namespace {

constexpr std::size_t kMaxShards = 100000;

bool ParseCount(const std::string& text, std::size_t* out) {
  if (text.empty()) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), *out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  const std::string valid = " (valid: K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) + ")";
  if (slash == std::string::npos || !ParseCount(text.substr(0, slash), &s.k) ||
      !ParseCount(text.substr(slash + 1), &s.n))
    throw std::invalid_argument("\"" + text + "\" is not K/N" + valid);
  if (s.n < 1 || s.n > kMaxShards || s.k < 1 || s.k > s.n)
    throw std::invalid_argument("\"" + text + "\" is out of range" + valid);
  return s;
}

}  // namespace ahcsim
