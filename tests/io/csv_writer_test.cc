// CsvWriter: exact round trip, deterministic bytes, header checks, atomic commit.
#include "io/csv_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/io/scratch_dir_test.h"

namespace ahcsim {
namespace {

namespace fs = std::filesystem;

class CsvWriterTest : public ScratchDirTest {
 protected:
  CsvWriterTest() : ScratchDirTest("csv") {}
};

// Rows that exercise the formatter: awkward decimals, extremes, signed zero, subnormals.
std::vector<std::vector<double>> AwkwardRows(std::size_t n) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uniform(-1e3, 1e3);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < n; ++i) {
    rows.push_back({static_cast<double>(i) * 1e-3, uniform(rng), 0.1 + uniform(rng) * 1e-9,
                    std::ldexp(uniform(rng), -1060)});
  }
  rows.push_back(
      {1.0, -0.0, std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()});
  rows.push_back({2.0, 1.0 / 3.0, -std::numeric_limits<double>::min(), 21e6});
  return rows;
}

std::string WriteCsv(const fs::path& path, const std::vector<std::vector<double>>& rows) {
  CsvWriter csv(path.string(), {"time", "x_p_m", "P_i_Pa", "tiny"});
  for (const auto& row : rows) csv.WriteRow(row);
  EXPECT_EQ(csv.rows_written(), rows.size());
  csv.Commit();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(CsvWriterTest, RoundTripsExactly) {
  // Enough rows to cross several 64 KiB flushes.
  const auto rows = AwkwardRows(5000);
  const std::string text = WriteCsv(dir_ / "timeseries.csv", rows);
  std::istringstream lines(text);
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(line, "time,x_p_m,P_i_Pa,tiny");
  std::size_t r = 0;
  while (std::getline(lines, line)) {
    ASSERT_LT(r, rows.size());
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      double v = 0.0;
      const auto [next, ec] = std::from_chars(p, end, v);
      ASSERT_EQ(ec, std::errc()) << line;
      EXPECT_EQ(std::signbit(v), std::signbit(rows[r][c])) << line;
      EXPECT_EQ(v, rows[r][c]) << "row " << r << " column " << c << ": " << line;
      p = next;
      if (c + 1 < rows[r].size()) {
        ASSERT_EQ(*p, ',') << line;
        ++p;
      }
    }
    EXPECT_EQ(p, end) << line;
    ++r;
  }
  EXPECT_EQ(r, rows.size());
}

TEST_F(CsvWriterTest, IdenticalDoublesGiveIdenticalBytes) {
  const auto rows = AwkwardRows(300);
  const std::string a = WriteCsv(dir_ / "a.csv", rows);
  const std::string b = WriteCsv(dir_ / "b.csv", rows);
  EXPECT_EQ(a, b);
}

TEST_F(CsvWriterTest, ShortestFormat) {
  const fs::path path = dir_ / "t.csv";
  {
    CsvWriter csv(path.string(), {"time", "a", "b"});
    const std::vector<double> row = {0.001, 0.1, 1e22};
    csv.WriteRow(row);
    const std::vector<double> row2 = {2.0, -0.5, 21000000.0};
    csv.WriteRow(row2);
    csv.Commit();
  }
  EXPECT_EQ(Read(path), "time,a,b\n0.001,0.1,1e+22\n2,-0.5,2.1e+07\n");
}

TEST_F(CsvWriterTest, RefusesRowLengthMismatchAndBadHeaders) {
  const fs::path path = dir_ / "t.csv";
  CsvWriter csv(path.string(), {"time", "x_p_m"});
  const std::vector<double> short_row = {0.0};
  EXPECT_THROW(csv.WriteRow(short_row), std::runtime_error);
  const std::vector<double> long_row = {0.0, 1.0, 2.0};
  EXPECT_THROW(csv.WriteRow(long_row), std::runtime_error);
  EXPECT_THROW(CsvWriter((dir_ / "u.csv").string(), {"x_p_m", "time"}), std::runtime_error);
  EXPECT_THROW(CsvWriter((dir_ / "v.csv").string(), {}), std::runtime_error);
  EXPECT_THROW(CsvWriter((dir_ / "w.csv").string(), {"time", "a,b"}), std::runtime_error);
}

TEST_F(CsvWriterTest, UncommittedWriterLeavesNothing) {
  const fs::path path = dir_ / "timeseries.csv";
  {
    CsvWriter csv(path.string(), {"time"});
    const std::vector<double> row = {0.0};
    for (int i = 0; i < 20000; ++i) csv.WriteRow(row);  // flushed to the partial file
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace ahcsim
