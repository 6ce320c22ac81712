// End to end (docs/vessel.md, "RAO file formats"): the full crane driven by the generic
// vessel's table written as WAMIT .4 and as OrcaFlex YAML must run as with the committed CSV,
// at every output step of a short run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/vessel/rao_writers.h"
#include "vessel/rao.h"

namespace ahcsim {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = AHCSIM_SOURCE_DIR;

std::vector<std::vector<double>> ReadTimeseries(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ',')) row.push_back(std::strtod(f.c_str(), nullptr));
    rows.push_back(std::move(row));
  }
  return rows;
}

// `ahcsim run` of the sea-state-4 crane for 3 s with extra --set arguments => time series.
std::vector<std::vector<double>> RunCrane(const fs::path& work, const std::string& name,
                                          const std::string& sets) {
  const fs::path out = work / name;
  const std::string cmd = std::string(AHCSIM_BINARY) + " run " +
                          (kSource / "scenarios/crane_sea_state4.toml").string() +
                          " -q --set run.duration_s=3 " + sets + " -o " + out.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return ReadTimeseries(out / "timeseries.csv");
}

TEST(RaoFormatsCli, WamitAndOrcaFlexFilesRunTheCraneAsTheCsvDoes) {
  const fs::path work =
      fs::temp_directory_path() / ("ahcsim_rao_cli_" + std::to_string(::getpid()));
  fs::create_directories(work);
  const RaoTable csv = RaoTable::Load((kSource / "models/rao/generic_100m_cv.csv").string());
  std::ofstream(work / "generic.4") << test::WriteWamit4(csv, 37.0, 2);
  test::OrcaFlexStyle style;
  style.rao_origin = {-50.0, 0.0, 4.0};
  std::ofstream(work / "generic.yml") << test::WriteOrcaFlex(csv, style);

  const auto reference = RunCrane(work, "csv", "");
  const auto wamit = RunCrane(work, "wamit",
                              "--set vessel.rao_file=" + (work / "generic.4").string() +
                                  " --set vessel.wamit_ulen_m=37 --set vessel.wamit_iperout=2");
  const auto orcaflex =
      RunCrane(work, "orcaflex", "--set vessel.rao_file=" + (work / "generic.yml").string());
  ASSERT_GT(reference.size(), 100u);
  // Tolerance 1e-9 of each column's largest value: the tables agree to ~1e-15 (the unit test
  // RaoFormatRoundTrip), and 3 s of the stiff co-simulation amplify that little; a convention
  // error moves the vessel by metres. The 1e-12 floor serves columns that stay near zero.
  for (const auto* other : {&wamit, &orcaflex}) {
    ASSERT_EQ(other->size(), reference.size());
    const std::size_t n_columns = reference.front().size();
    for (std::size_t c = 0; c < n_columns; ++c) {
      double scale = 0.0, worst = 0.0;
      for (std::size_t r = 0; r < reference.size(); ++r) {
        scale = std::max(scale, std::abs(reference[r][c]));
        worst = std::max(worst, std::abs(reference[r][c] - (*other)[r][c]));
      }
      EXPECT_LE(worst, 1e-9 * scale + 1e-12) << "column " << c;
    }
  }
  fs::remove_all(work);
}

}  // namespace
}  // namespace ahcsim
