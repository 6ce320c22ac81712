#include "io/number_format.h"

#include <charconv>
#include <cstdio>

#include "io/number_format_as.h"

namespace ahcsim {

std::string FormatNumber(double v) {
  return FormatNumberAs(v, "%g");
}

std::string FormatNumberAs(double v, const char* printf_format) {
  char buf[40];
  std::snprintf(buf, sizeof buf, printf_format, v);
  std::string s = buf;
  // "1e+11" -> "1e11", "2.5e-05" -> "2.5e-5": the way engineers write it.
  const auto e = s.find('e');
  if (e != std::string::npos) {
    std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, exponent.find_first_not_of("+-0"));
    s = mantissa + "e" + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
  }
  return s;
}

std::string ShortestNumber(double v) {
  char buf[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace ahcsim
