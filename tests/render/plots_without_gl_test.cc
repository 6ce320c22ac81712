// A run that writes its plots never loads OpenGL: after `ahcsim run` in this process (its own
// process under CTest, one per test) with output.plots on, libOSMesa (and through it libLLVM,
// ~120 MB of the run's peak before the plots were drawn on the CPU) is not mapped. And the
// ahcsim binary links neither OSMesa nor FFmpeg: both are opened on demand (video, render).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/build.h"
#include "app/run.h"
#include "render/run_plots.h"

namespace ahcsim {
namespace {

bool Mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(library) != std::string::npos) return true;
  return false;
}

TEST(PlotsWithoutGl, ARunWritesItsPlotsWithoutMappingOsMesa) {
  ASSERT_FALSE(Mapped("libOSMesa")) << "loaded before the run: the check would prove nothing";
  const auto dir =
      std::filesystem::temp_directory_path() / ("ahcsim_plots_no_gl_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const Scenario scenario =
      LoadScenarioFile("scenarios/bench_spool_sine.toml", {"run.duration_s=0.5"});
  RunOptions options;
  options.output_dir = dir.string();
  options.quiet = true;
  ASSERT_EQ(RunScenarioCommand(scenario, options), 0);
  for (const std::string& name : RunPlots::FileNames())
    EXPECT_GT(std::filesystem::file_size(dir / "plots" / name), 1000u) << name;
  EXPECT_FALSE(Mapped("libOSMesa"));
  EXPECT_FALSE(Mapped("libLLVM"));
  std::filesystem::remove_all(dir);
}

TEST(PlotsWithoutGl, TheBinaryLinksNeitherFfmpegNorOsMesa) {
  std::FILE* pipe = ::popen("readelf -d " AHCSIM_BINARY, "r");
  ASSERT_NE(pipe, nullptr);
  std::string dynamic;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
    dynamic.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0);
  ASSERT_NE(dynamic.find("libmujoco"), std::string::npos) << dynamic;  // the listing is real
  for (const char* library : {"libavformat", "libavcodec", "libswscale", "libavutil", "libOSMesa"})
    EXPECT_EQ(dynamic.find(library), std::string::npos) << library;
}

}  // namespace
}  // namespace ahcsim
