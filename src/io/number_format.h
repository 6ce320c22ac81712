// Numbers in messages: compact %g, with exponents written the way engineers write them (1e11).
#pragma once

#include <string>

namespace ahcsim {

std::string FormatNumber(double v);

// The shortest text that parses back to the same double (std::to_chars), e.g.
// "0.30000000000000004".
std::string ShortestNumber(double v);

}  // namespace ahcsim
