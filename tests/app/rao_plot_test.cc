// `ahcsim plot-rao` (docs/vessel.md, "Checking an import"): the pages carry the table's values,
// the command writes one PNG per DOF, and a bad file is refused with status 2 and one line.
#include "app/rao_plot.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace ahcsim {
namespace {

namespace fs = std::filesystem;
const fs::path kGeneric = fs::path(AHCSIM_SOURCE_DIR) / "models/rao/generic_100m_cv.csv";

TEST(RaoPlot, PagesHoldEveryHeadingAndTheTableValues) {
  const RaoTable t = RaoTable::Load(kGeneric.string());
  const auto pages = RaoPlotPages(t);
  ASSERT_EQ(pages.size(), 6u);
  EXPECT_EQ(pages[3].first, "rao_roll.png");
  const LineChart& roll = pages[3].second[0];
  ASSERT_EQ(roll.series.size(), t.headings_deg().size());
  // Node (i, j) = (10, 3): roll at 90 deg; the chart holds it in deg/m (float precision).
  const double expected = std::abs(t.Node(Dof::kRoll, 10, 3)) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(roll.series[3].y[10], expected, 1e-6 * expected);
  EXPECT_EQ(roll.series[3].name, "90 deg");
  const LineChart& heave_phase = pages[2].second[1];
  EXPECT_NEAR(heave_phase.series[0].y[0],
              std::arg(t.Node(Dof::kHeave, 0, 0)) * 180 / std::numbers::pi, 1e-4);
}

int Status(const std::string& cmd) {
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(RaoPlot, CommandWritesOnePngPerDofAndRefusesABadFile) {
  const fs::path out =
      fs::temp_directory_path() / ("ahcsim_plot_rao_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ASSERT_EQ(Status(std::string(AHCSIM_BINARY) + " plot-rao " + kGeneric.string() + " -q -o " +
                   out.string()),
            0);
  for (const char* dof : {"surge", "sway", "heave", "roll", "pitch", "yaw"}) {
    const fs::path png = out / (std::string("rao_") + dof + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 10000u) << png;  // a drawn 800 x 900 chart, not an empty file
  }
  const fs::path bad = out / "bad.4";
  std::ofstream(bad) << "10 0 9 1 0 1 0\n";
  const fs::path err = out / "stderr.txt";
  EXPECT_EQ(Status(std::string(AHCSIM_BINARY) + " plot-rao " + bad.string() + " -q -o " +
                   (out / "bad").string() + " 2>" + err.string()),
            2);
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "ahcsim: " + bad.string() +
                          ":1: I: 9 must be a mode 1..6 (surge, sway, heave, roll, pitch, yaw of "
                          "one body)\n");
  EXPECT_FALSE(fs::exists(out / "bad"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace ahcsim
