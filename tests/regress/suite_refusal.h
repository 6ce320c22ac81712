// The message of the SuiteError a regression-file parse raises, for the refusal tests.
#pragma once

#include <string>

#include "regress/suite.h"

namespace ahcsim::regress {

// parse() (reading a bad file's text) => the SuiteError's message, or "(accepted)".
template <typename Parse>
std::string SuiteRefusal(Parse parse) {
  try {
    parse();
  } catch (const SuiteError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace ahcsim::regress
