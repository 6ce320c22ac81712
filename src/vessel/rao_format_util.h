// Shared by the RAO readers (rao.cc, rao_formats.cc, orcaflex_rao.cc): message helpers and the
// heading wrap. Internal to src/vessel/.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/errors.h"
#include "vessel/rao.h"

namespace ahcsim {

// v => "%.6g" text.
inline std::string RaoNum(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

// '<text>', built by appending (GCC 12 warns falsely, -Wrestrict, on "'" + std::string).
inline std::string RaoQuoted(std::string_view text) {
  std::string s(1, '\'');
  s.append(text);
  s.push_back('\'');
  return s;
}

// Throws ConfigError "<source>:<line>: <field>: <problem>" ("<source>: ..." for line 0).
class RaoFieldError {
 public:
  RaoFieldError(const std::string& source, int line)
      : prefix_(line > 0 ? source + ":" + std::to_string(line) : source) {}
  [[noreturn]] void Throw(std::string_view field, const std::string& problem) const {
    throw ConfigError(prefix_ + ": " + std::string(field) + ": " + problem);
  }
  [[noreturn]] void Throw(const std::string& problem) const {
    throw ConfigError(prefix_ + ": " + problem);
  }

 private:
  std::string prefix_;
};

// Calls f(line_number, line) for every line of text (1-based; '\n' ends a line).
template <typename F>
void ForEachLine(std::string_view text, F f) {
  int line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t newline = text.find('\n', start);
    const std::string_view line = text.substr(start, newline - start);
    start = newline == std::string_view::npos ? text.size() : newline + 1;
    f(++line_number, line);
  }
}

// A Fortran number (E or D exponent, optional '+') => double; nullopt if the token is not one.
std::optional<double> FortranNumber(std::string_view token);
// The whitespace-separated tokens of a line.
std::vector<std::string_view> Tokens(std::string_view line);

// The file's bytes; throws ConfigError "<path>: is a folder, ..." or "<path>: cannot open ...".
std::string ReadRaoFile(const std::string& path, const std::string& what = "RAO table",
                        const std::string& expected = "an RAO table (CSV file)");

// Heading in degrees => [0, 360).
double WrapHeading_deg(double heading_deg);

// Drops a node that repeats another's (ω, heading, dof) after wrapping (wrapped[k]: node k's
// heading was outside [0, 360) in the file, e.g. 360 next to 0) when the two agree to 1e-6;
// throws ConfigError naming both lines when they do not. Other repeats are left to FromNodes.
std::vector<RaoNode> MergeWrappedHeadings(std::vector<RaoNode> nodes, std::vector<bool> wrapped,
                                          const std::string& source_name);

}  // namespace ahcsim
