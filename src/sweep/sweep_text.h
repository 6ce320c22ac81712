// Text forms shared by the sweep files: exact numbers, TOML values and CSV fields.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace ahcsim {

// Shortest text that parses back to the same double (std::to_chars): "2", "0.1", "1e+300".
std::string ExactNumber(double v);

// A TOML basic string literal: quoted, with \", \\ and control characters escaped.
std::string TomlQuoted(std::string_view text);

// One CSV field (RFC 4180): quoted, with "" for ", when it holds a comma, quote or line break.
std::string CsvField(std::string_view text);

// FNV-1a, 64 bit: a stable hash of bytes (ids and fingerprints, not security).
std::uint64_t Fnv1a64(std::string_view bytes);
std::string Hex(std::uint64_t v, int digits);

}  // namespace ahcsim
