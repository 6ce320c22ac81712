// The data of a sweep's [plot]: one line per y column, in ascending x whatever the grid order,
// without failed cases, and nothing until every case has a result.
#include "sweep/plot_data.h"

#include <gtest/gtest.h>

namespace ahcsim {
namespace {

// Headings listed out of order, as a grid may list them.
Manifest HeadingManifest() {
  Manifest m;
  m.name = "headings";
  m.parameter_keys = {"sea.heading_deg"};
  const char* headings[] = {"210", "30", "150"};
  for (std::size_t i = 0; i < 3; ++i) {
    ManifestCase c;
    c.index = i;
    c.id = "case" + std::to_string(i);
    c.params = {{"sea.heading_deg", headings[i]}};
    m.cases.push_back(c);
  }
  m.plot = PlotSpec{"sea.heading_deg", {"tip_heave_significant_m", "steps"}, ""};
  return m;
}

CaseResult Result(std::size_t index, const std::string& status, double tip_m) {
  CaseResult r;
  r.index = index;
  r.id = "case" + std::to_string(index);
  r.status = status;
  r.summary = {{"tip_heave_significant_m", tip_m}, {"steps", 100 + index}};
  return r;
}

TEST(PlotData, LinesAreInAscendingXWithTheirColumns) {
  const Manifest m = HeadingManifest();
  const std::map<std::size_t, CaseResult> results = {
      {0, Result(0, "ok", 2.1)}, {1, Result(1, "ok", 1.5)}, {2, Result(2, "ok", 3.9)}};
  const std::optional<PlotData> d = BuildPlotData(m, results);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->title, "headings");  // no title given: the sweep name
  EXPECT_EQ(d->x_key, "sea.heading_deg");
  ASSERT_EQ(d->lines.size(), 2u);
  EXPECT_EQ(d->lines[0].column, "tip_heave_significant_m");
  EXPECT_EQ(d->lines[0].x, (std::vector<double>{30, 150, 210}));
  EXPECT_EQ(d->lines[0].y, (std::vector<double>{1.5, 3.9, 2.1}));
  EXPECT_EQ(d->lines[1].column, "steps");
  EXPECT_EQ(d->lines[1].y, (std::vector<double>{101, 102, 100}));
}

TEST(PlotData, FailedCasesAreLeftOutAndAPartialSweepHasNoPlot) {
  Manifest m = HeadingManifest();
  m.plot->title = "tip";
  std::map<std::size_t, CaseResult> results = {{0, Result(0, "ok", 2.1)},
                                               {1, Result(1, "ok", 1.5)}};
  EXPECT_FALSE(BuildPlotData(m, results));  // case 2 has no result yet (another shard)
  results.emplace(2, Result(2, "diverged", 99.0));
  const std::optional<PlotData> d = BuildPlotData(m, results);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->title, "tip");
  EXPECT_EQ(d->lines[0].x, (std::vector<double>{30, 210}));
  EXPECT_EQ(d->lines[0].y, (std::vector<double>{1.5, 2.1}));
  m.plot.reset();
  EXPECT_FALSE(BuildPlotData(m, results));
}

}  // namespace
}  // namespace ahcsim
