// results.csv rows: columns, case order, empty cells for missing values, quoting, and event
// counts after the settle time.
#include "sweep/results_table.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace ahcsim {
namespace {

using Json = nlohmann::ordered_json;

Manifest TwoCaseManifest() {
  Manifest m;
  m.name = "t";
  m.parameter_keys = {"sea.Hs_m", "controller.type"};
  for (std::size_t i = 0; i < 2; ++i) {
    ManifestCase c;
    c.index = i;
    c.id = "case" + std::to_string(i);
    c.params = {{"sea.Hs_m", i == 0 ? "1" : "2.5"}, {"controller.type", "pid"}};
    m.cases.push_back(c);
  }
  return m;
}

CaseResult Ok(std::size_t index) {
  CaseResult r;
  r.index = index;
  r.id = "case" + std::to_string(index);
  r.status = "ok";
  r.relief_pressure_Pa = 2.5e7;
  r.summary = {{"payload_heave_p2p_m", 0.125},
               {"steps", 3001},
               {"metrics_settle_s", 20.0},
               {"events", Json::array({{{"time_s", 3.5}, {"type", "cavitation"}},
                                       {{"time_s", 25.0}, {"type", "cavitation"}},
                                       {{"time_s", 7.0}, {"type", "end_stop"}}})},
               {"event_counts", {{"end_stop", 1}, {"cavitation", 2}, {"divergence", 0}}}};
  return r;
}

std::string Cell(const Manifest& m, const ResultsRow& row, const std::string& column) {
  const auto header = ResultsHeader(m);
  for (std::size_t i = 0; i < row.cells.size(); ++i)
    if (header[i] == column) return row.cells[i];
  return "<no column>";
}

TEST(ResultsTable, RowHasParametersMetricsAndEventsAfterSettle) {
  const Manifest m = TwoCaseManifest();
  const ResultsRow row = MakeResultsRow(m, m.cases[1], Ok(1));
  EXPECT_EQ(Cell(m, row, "case_index"), "1");
  EXPECT_EQ(Cell(m, row, "sea.Hs_m"), "2.5");
  EXPECT_EQ(Cell(m, row, "controller.type"), "pid");
  EXPECT_EQ(Cell(m, row, "payload_heave_p2p_m"), "0.125");
  EXPECT_EQ(Cell(m, row, "steps"), "3001");
  EXPECT_EQ(Cell(m, row, "relief_pressure_Pa"), "2.5e+07");
  EXPECT_EQ(Cell(m, row, "cavitation_events"), "2");
  EXPECT_EQ(Cell(m, row, "cavitation_events_after_settle"), "1");  // 3.5 s is before 20 s
  EXPECT_EQ(Cell(m, row, "end_stop_events_after_settle"), "0");
  EXPECT_EQ(Cell(m, row, "max_tracking_error_m"), "");  // not in this summary
  EXPECT_EQ(row.numbers.at("sea.Hs_m"), 2.5);
  EXPECT_EQ(row.numbers.count("controller.type"), 0u);  // text, not a number
}

TEST(ResultsTable, CsvInCaseOrderWithOperableAndQuotedErrors) {
  Manifest m = TwoCaseManifest();
  m.operability = OperabilitySpec{{"payload_heave_p2p_m <= 0.2"}, {}, ""};
  std::map<std::size_t, CaseResult> results;
  CaseResult bad;
  bad.index = 1;
  bad.id = "case1";
  bad.status = "bad_input";
  bad.error = "b.toml: x: \"a\", b";
  results.emplace(1, bad);
  results.emplace(0, Ok(0));
  const std::vector<Criterion> criteria = {
      ParseCriterion("payload_heave_p2p_m <= 0.2", CriterionColumns(m.parameter_keys))};
  const std::string csv = ResultsCsv(m, results, criteria);
  const auto first = csv.find('\n'), second = csv.find('\n', first + 1);
  EXPECT_EQ(csv.substr(first + 1, 2), "0,");
  EXPECT_EQ(csv.substr(second + 1, 2), "1,");
  EXPECT_NE(csv.find(",true,\n"), std::string::npos) << csv;  // case 0: operable, no error
  EXPECT_NE(csv.find(",false,\"b.toml: x: \"\"a\"\", b\"\n"), std::string::npos) << csv;
  // A case without a result has no row.
  results.erase(1);
  const std::string one = ResultsCsv(m, results, criteria);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 2);
}

}  // namespace
}  // namespace ahcsim
