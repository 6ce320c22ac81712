// JUnit XML reports, the dialect Jenkins, GitLab and GitHub test reporters read:
//   <testsuites name tests failures errors skipped time>
//     <testsuite name tests failures errors skipped time [timestamp hostname]> <properties/>
//       <testcase classname name time> [<failure message type>text</failure> | <error .../> |
//                                       <skipped message/>] </testcase>
//       <system-out>...</system-out> <system-err/>
//     </testsuite>
//   </testsuites>
// Counts are computed from the cases, so they always agree with the elements. properties,
// system-out and system-err are always written, as the strict (Ant) schema requires.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ahcsim::regress {

struct JUnitCase {
  enum class Outcome { kPassed, kFailure, kError, kSkipped };
  std::string classname;  // e.g. "ahcsim-physics.paper_sine_pid"
  std::string name;       // e.g. "golden x_p_m rms_of_range 1e-5"
  double time_s = 0;
  Outcome outcome = Outcome::kPassed;
  std::string message;  // one line: the failure's message attribute
  std::string details;  // element text (worst sample, plot path)
};

struct JUnitSuite {
  std::string name;
  double time_s = 0;
  std::string timestamp;  // ISO 8601 without zone, e.g. "2024-05-01T12:00:00"; empty: omitted
  std::string hostname;   // empty: omitted
  std::vector<std::pair<std::string, std::string>> properties;
  std::vector<JUnitCase> cases;
  std::string system_out;
};

// Escapes &, <, >, " and ' and drops characters XML 1.0 does not allow (controls other than tab,
// line feed and carriage return); inside attributes tab and line breaks become character
// references so they survive attribute-value normalisation.
std::string XmlEscape(std::string_view text, bool attribute);

std::string FormatJUnit(const std::string& name, const std::vector<JUnitSuite>& suites);

}  // namespace ahcsim::regress
