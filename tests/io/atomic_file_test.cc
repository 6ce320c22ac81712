// AtomicFile: the final path appears only on Commit; an abandoned write leaves nothing.
#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "tests/io/scratch_dir_test.h"

namespace ahcsim {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ScratchDirTest {
 protected:
  AtomicFileTest() : ScratchDirTest("atomic") {}
};

TEST_F(AtomicFileTest, CommitRenamesIntoPlace) {
  const fs::path path = dir_ / "summary.json";
  {
    AtomicFile file(path.string());
    file.stream() << "{\"ok\": true}\n";
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::exists(path.string() + ".partial"));
    file.Commit();
    EXPECT_EQ(file.final_path(), path.string());
  }
  EXPECT_EQ(Read(path), "{\"ok\": true}\n");
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST_F(AtomicFileTest, UncommittedFileLeavesNothing) {
  const fs::path path = dir_ / "timeseries.csv";
  {
    AtomicFile file(path.string());
    file.stream() << "time\n0\n";
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFileTest, UncommittedFileKeepsThePreviousVersion) {
  const fs::path path = dir_ / "summary.json";
  WriteFileAtomically(path.string(), "old");
  {
    AtomicFile file(path.string());
    file.stream() << "new, but abandoned";
  }
  EXPECT_EQ(Read(path), "old");
}

TEST_F(AtomicFileTest, WriteFileAtomicallyReplaces) {
  const fs::path path = dir_ / "a.txt";
  WriteFileAtomically(path.string(), "first");
  WriteFileAtomically(path.string(), std::string("second\0bytes", 12));
  EXPECT_EQ(Read(path), std::string("second\0bytes", 12));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST_F(AtomicFileTest, UnwritableDirectoryThrowsNamingThePath) {
  const std::string path = (dir_ / "missing_dir" / "out.csv").string();
  try {
    AtomicFile file(path);
    FAIL() << "opened a file in a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFileTest, SecondCommitThrows) {
  AtomicFile file((dir_ / "x").string());
  file.Commit();
  EXPECT_THROW(file.Commit(), std::runtime_error);
  EXPECT_TRUE(fs::exists(dir_ / "x"));
}

}  // namespace
}  // namespace ahcsim
