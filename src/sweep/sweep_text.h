// Text forms shared by the sweep files: TOML values and CSV fields (exact numbers:
// ShortestNumber in io/number_format.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace ahcsim {

// A TOML basic string literal: quoted, with \", \\ and control characters escaped.
std::string TomlQuoted(std::string_view text);

// One CSV field (RFC 4180): quoted, with "" for ", when it holds a comma, quote or line break.
std::string CsvField(std::string_view text);

// FNV-1a, 64 bit: a stable hash of bytes (ids and fingerprints, not security).
std::uint64_t Fnv1a64(std::string_view bytes);
std::string Hex(std::uint64_t v, int digits);

}  // namespace ahcsim
