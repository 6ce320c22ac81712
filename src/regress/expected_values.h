// The generated expected-values file (docs/regress.md, "Expected values"): one TOML table per
// case holding the blessed value of every metric that has an abs or rel check. `ahcsim regress
// --update` writes it; the hand-written suite keeps only the tolerances.
#pragma once

#include <map>
#include <string>

#include "regress/suite.h"

namespace ahcsim::regress {

// case name => metric (dotted summary.json path) => value.
using ExpectedValues = std::map<std::string, std::map<std::string, double>>;

// Reads `path`; a missing file is an empty set (nothing blessed yet). Throws SuiteError naming
// the file, line and key for anything but tables of numbers.
ExpectedValues LoadExpectedValues(const std::string& path);
ExpectedValues ParseExpectedValues(const std::string& toml_text, const std::string& source);

// The file text: a header naming the suite and the versions, then the cases in suite order and
// each case's metrics in check order (only cases present in `values`). Values are written in
// shortest round-trip form, so reading them back gives the same doubles.
std::string FormatExpectedValues(const SuiteSpec& suite, const ExpectedValues& values,
                                 const std::string& versions);

// The metrics of `c` whose checks need an expected value from the file (abs/rel, not pinned),
// each once, in check order.
std::vector<std::string> MetricsToBless(const CaseSpec& c);

}  // namespace ahcsim::regress
