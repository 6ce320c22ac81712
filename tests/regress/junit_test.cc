// JUnit reports: well-formed XML (checked by an independent small parser), the element
// structure CI reporters read, and counts that agree with the elements.
#include "regress/junit.h"

#include <gtest/gtest.h>

#include "regress/report.h"
#include "tests/regress/xml_checker.h"

namespace ahcsim::regress {
namespace {

using testing::XmlChecker;
using testing::XmlElement;

TEST(JUnit, EscapesMarkupQuotesAndDropsForbiddenCharacters) {
  EXPECT_EQ(XmlEscape("a<b & c>\"d\" 'e'", true), "a&lt;b &amp; c&gt;&quot;d&quot; &apos;e&apos;");
  EXPECT_EQ(XmlEscape("a<b \"d\"", false), "a&lt;b \"d\"");
  EXPECT_EQ(XmlEscape(std::string("x\x01y\tz\n", 6), true), "xy&#9;z&#10;");
  EXPECT_EQ(XmlEscape(std::string("x\x01y\tz\n", 6), false), "xy\tz\n");
  EXPECT_EQ(XmlEscape("\xCE\xB2 = 1.4e9", true), "\xCE\xB2 = 1.4e9");  // UTF-8 kept
  EXPECT_EQ(XmlEscape("bad \xFF byte", true), "bad ? byte");
  EXPECT_EQ(XmlEscape("]]>", false), "]]&gt;");
}

std::vector<JUnitSuite> Sample() {
  JUnitSuite a;
  a.name = "s.a";
  a.time_s = 1.25;
  a.timestamp = "2024-05-01T12:00:00";
  a.hostname = "ci-runner";
  a.properties = {{"scenario", "x<y>.toml"}};
  a.cases = {{"s.a", "run", 1.25, JUnitCase::Outcome::kPassed, "", ""},
             {"s.a", "x_p_m <= 1 & \"so\"", 0, JUnitCase::Outcome::kFailure,
              "worst sample t = 3 s\n(second line)", "expected <1>\ncontrol \x02 char"},
             {"s.a", "e", 0, JUnitCase::Outcome::kSkipped, "run failed", ""}};
  JUnitSuite b;
  b.name = "s.b";
  b.cases = {{"s.b", "run", 0, JUnitCase::Outcome::kError, "exit status 3", "diverged"},
             {"s.b", "m", 0, JUnitCase::Outcome::kFailure, "m off", ""}};
  b.system_out = "a & b";
  return {a, b};
}

TEST(JUnit, IsWellFormedWithTheStructureReportersRead) {
  const std::string xml = FormatJUnit("s", Sample());
  std::unique_ptr<XmlElement> root;
  ASSERT_NO_THROW(root = XmlChecker::Parse(xml)) << xml;
  EXPECT_EQ(root->name, "testsuites");
  EXPECT_EQ(root->Attr("tests"), "5");
  EXPECT_EQ(root->Attr("failures"), "2");
  EXPECT_EQ(root->Attr("errors"), "1");
  EXPECT_EQ(root->Attr("skipped"), "1");
  EXPECT_EQ(root->Attr("time"), "1.250");
  const auto suites = root->Children("testsuite");
  ASSERT_EQ(suites.size(), 2u);
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  for (const XmlElement* s : suites) {
    const auto cases = s->Children("testcase");
    int f = 0, e = 0, k = 0;
    for (const XmlElement* c : cases) {
      f += static_cast<int>(c->Children("failure").size());
      e += static_cast<int>(c->Children("error").size());
      k += static_cast<int>(c->Children("skipped").size());
      EXPECT_FALSE(c->Attr("classname").empty());
      EXPECT_FALSE(c->Attr("name").empty());
    }
    // Each suite's attributes count its own elements.
    EXPECT_EQ(s->Attr("tests"), std::to_string(cases.size()));
    EXPECT_EQ(s->Attr("failures"), std::to_string(f));
    EXPECT_EQ(s->Attr("errors"), std::to_string(e));
    EXPECT_EQ(s->Attr("skipped"), std::to_string(k));
    tests += static_cast<int>(cases.size()), failures += f, errors += e, skipped += k;
    // The strict (Ant) schema wants these three in every testsuite.
    EXPECT_EQ(s->Children("properties").size(), 1u);
    EXPECT_EQ(s->Children("system-out").size(), 1u);
    EXPECT_EQ(s->Children("system-err").size(), 1u);
  }
  EXPECT_EQ(std::to_string(tests), root->Attr("tests"));
  EXPECT_EQ(std::to_string(failures), root->Attr("failures"));
  EXPECT_EQ(std::to_string(errors), root->Attr("errors"));
  EXPECT_EQ(std::to_string(skipped), root->Attr("skipped"));

  // Text survives escaping exactly (less the forbidden control character).
  const XmlElement* failing = suites[0]->Children("testcase")[1];
  EXPECT_EQ(failing->Attr("name"), "x_p_m <= 1 & \"so\"");
  const XmlElement* failure = failing->Children("failure")[0];
  EXPECT_EQ(failure->Attr("message"), "worst sample t = 3 s\n(second line)");
  EXPECT_EQ(failure->Attr("type"), "tolerance");
  EXPECT_EQ(failure->text, "expected <1>\ncontrol  char");
  EXPECT_EQ(suites[0]->Children("properties")[0]->Children("property")[0]->Attr("value"),
            "x<y>.toml");
  EXPECT_EQ(suites[1]->Children("system-out")[0]->text, "a & b");
  EXPECT_EQ(suites[0]->Attr("timestamp"), "2024-05-01T12:00:00");
  EXPECT_EQ(suites[0]->Attr("hostname"), "ci-runner");
  EXPECT_EQ(suites[1]->attributes.count("timestamp"), 0u);
}

TEST(JUnit, CheckerRejectsMalformedDocuments) {
  // The checker is what the tests above rely on: it must refuse broken XML.
  for (const char* bad : {"<a>", "<a></b>", "<a x=\"1\" x=\"2\"/>", "<a>&nbsp;</a>", "<a x=\"<\"/>",
                          "<a/><b/>", "<a>\x01</a>", "<a x=1/>", "<a>&#0;</a>"})
    EXPECT_THROW(XmlChecker::Parse(bad), std::runtime_error) << bad;
  EXPECT_NO_THROW(XmlChecker::Parse("<?xml version=\"1.0\"?>\n<!-- c --><a b='&#x3b2;'>t</a>\n"));
}

TEST(JUnit, ReportMapsChecksToTestcases) {
  CaseReport c;
  c.name = "sine";
  c.scenario_path = "scenarios/sine.toml";
  c.wall_time_s = 2;
  CheckResult run;
  run.check = "run";
  run.subject = "run";
  CheckResult bad;
  bad.check = "golden x_p_m rms_abs 1e-6";
  bad.subject = "x_p_m";
  bad.series = true;
  bad.status = CheckStatus::kFail;
  bad.message = "x_p_m: rms too large";
  SeriesDifference d;
  d.samples = 10;
  d.worst_time_s = 4.5;
  d.worst_expected = 1;
  d.worst_measured = 2;
  bad.difference = d;
  c.checks = {run, bad};
  c.plots["x_p_m"] = "out/sine/failures/x_p_m.png";
  const auto suites = ToJUnit("phys", {c});
  ASSERT_EQ(suites.size(), 1u);
  EXPECT_EQ(suites[0].name, "phys.sine");
  ASSERT_EQ(suites[0].cases.size(), 2u);
  const JUnitCase& t = suites[0].cases[1];
  EXPECT_EQ(t.outcome, JUnitCase::Outcome::kFailure);
  EXPECT_EQ(t.message, "x_p_m: rms too large");
  EXPECT_NE(t.details.find("worst sample: t = 4.5 s, column x_p_m, expected 1, measured 2"),
            std::string::npos);
  EXPECT_NE(t.details.find("plot: out/sine/failures/x_p_m.png"), std::string::npos);
  const Tally tally = Count({c});
  EXPECT_EQ(tally.checks, 2);
  EXPECT_EQ(tally.failed, 1);
  EXPECT_EQ(tally.failed_cases, 1);
}

}  // namespace
}  // namespace ahcsim::regress
