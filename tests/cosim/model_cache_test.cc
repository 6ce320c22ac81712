// LoadModelsShared: a second load of the same MJCF text is a copy, byte-identical to a fresh
// load (mj_saveModel images); an edited file or one that references other files is parsed again.
#include "cosim/model_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ahcsim {
namespace {

std::vector<char> Image(const mjModel* m) {
  std::vector<char> buffer(static_cast<std::size_t>(mj_sizeModel(m)));
  mj_saveModel(m, nullptr, buffer.data(), static_cast<int>(buffer.size()));
  return buffer;
}

void Delete(const LoadedModels& models) {
  if (models.physics != models.full) mj_deleteModel(models.physics);
  mj_deleteModel(models.full);
}

TEST(ModelCache, SecondLoadIsAByteIdenticalCopy) {
  const std::string path = std::string(AHCSIM_SOURCE_DIR) + "/models/crane_vessel.xml";
  const LoadedModels fresh = LoadModels(path, true);
  const LoadedModels first = LoadModelsShared(path, true);
  const long parses = ModelCacheParses();
  const LoadedModels second = LoadModelsShared(path, true);
  EXPECT_EQ(ModelCacheParses(), parses);  // no parse: a copy
  ASSERT_TRUE(second.stripped);
  EXPECT_NE(second.full, first.full);  // the caller owns its own models
  EXPECT_EQ(Image(second.full), Image(fresh.full));
  EXPECT_EQ(Image(second.physics), Image(fresh.physics));
  EXPECT_EQ(Image(first.physics), Image(fresh.physics));
  for (const auto& m : {fresh, first, second}) Delete(m);
}

TEST(ModelCache, EditedOrReferencingFilesAreParsedAgain) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("ahcsim_model_cache_" + std::to_string(::getpid()) + ".xml");
  const auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  const std::string model =
      "<mujoco><worldbody><body><joint type='slide'/><geom size='0.1' mass='MASS'/></body>"
      "</worldbody></mujoco>";
  const auto with_mass = [&](const std::string& mass) {
    std::string text = model;
    return text.replace(text.find("MASS"), 4, mass);
  };
  write(with_mass("1"));
  Delete(LoadModelsShared(path.string(), false));
  long parses = ModelCacheParses();
  const LoadedModels same = LoadModelsShared(path.string(), false);
  EXPECT_EQ(ModelCacheParses(), parses);
  EXPECT_DOUBLE_EQ(same.full->body_mass[1], 1.0);
  write(with_mass("2"));  // edited: loaded afresh
  const LoadedModels edited = LoadModelsShared(path.string(), false);
  EXPECT_EQ(ModelCacheParses(), parses + 1);
  EXPECT_DOUBLE_EQ(edited.full->body_mass[1], 2.0);
  write("<!-- file=\"x\" -->" + with_mass("3"));  // may reference other files: never kept
  parses = ModelCacheParses();
  Delete(LoadModelsShared(path.string(), false));
  Delete(LoadModelsShared(path.string(), false));
  EXPECT_EQ(ModelCacheParses(), parses + 2);
  Delete(same);
  Delete(edited);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ahcsim
