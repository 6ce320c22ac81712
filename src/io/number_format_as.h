// Numbers at a chosen printf precision, with FormatNumber's exponents (io/number_format.h).
#pragma once

#include <string>

namespace ahcsim {

// (v, a printf conversion of one double such as "%.9g") => its text with the exponent written
// the way engineers write it: "1e+11" -> "1e11", "2.5e-05" -> "2.5e-5".
std::string FormatNumberAs(double v, const char* printf_format);

}  // namespace ahcsim
