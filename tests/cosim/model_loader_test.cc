// The physics model without visual-only elements: what is stripped, that the dynamics are
// checked at load, and that the trajectory is bit-identical to the model as written.
#include "cosim/model_loader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/build.h"
#include "cosim/simulation.h"

namespace ahcsim {
namespace {

TEST(ModelLoader, StripsVisualGeomsCamerasAndLightsOnly) {
  const std::string text = R"(<mujoco><worldbody>
    <light name="sun" directional="true"/>
    <camera name="wide" pos="0 0 1"/>
    <geom class="visual" type="box" size="1 1 1"
          rgba="1 0 0 1"/>
    <geom class="visual" type="box" size="1 1 1" mass="5"/>
    <geom name="hull" type="box" size="1 1 1"/>
    <site name="tip" pos="0 0 1"/>
  </worldbody></mujoco>)";
  const std::string out = StripVisualElements(text);
  EXPECT_EQ(out.find("<light"), std::string::npos);
  EXPECT_EQ(out.find("<camera"), std::string::npos);
  EXPECT_EQ(out.find("rgba=\"1 0 0 1\""), std::string::npos);
  EXPECT_NE(out.find("mass=\"5\""), std::string::npos);  // sets its own mass: kept
  EXPECT_NE(out.find("name=\"hull\""), std::string::npos);
  EXPECT_NE(out.find("<site"), std::string::npos);
}

TEST(ModelLoader, ShippedModelsLoseTheirVisualsButNotTheirDynamics) {
  for (const char* file : {"models/ahc_1dof.xml", "models/crane_vessel.xml"}) {
    const LoadedModels models = LoadModels(file, true);
    EXPECT_TRUE(models.stripped) << file;
    EXPECT_LT(models.physics->ngeom, models.full->ngeom) << file;
    EXPECT_EQ(models.physics->ncam, 0) << file;
    EXPECT_TRUE(SameDynamics(models.full, models.physics)) << file;
    if (models.stripped) mj_deleteModel(models.physics);
    mj_deleteModel(models.full);
  }
}

// A "visual" class that carries mass: stripping would change the body's mass, so the loader
// keeps the model as written.
TEST(ModelLoader, FallsBackWhenStrippingWouldChangeTheDynamics) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("ahcsim_loader_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << R"(<mujoco>
    <default><default class="visual"><geom mass="3" contype="0" conaffinity="0"/></default>
    </default>
    <worldbody><body name="b"><freejoint/>
      <geom type="sphere" size="0.1" mass="1"/>
      <geom class="visual" type="box" size="0.2 0.2 0.2"/>
    </body></worldbody></mujoco>)";
  const LoadedModels models = LoadModels(path.string(), true);
  EXPECT_FALSE(models.stripped);
  EXPECT_EQ(models.physics, models.full);
  mj_deleteModel(models.full);
  std::filesystem::remove(path);
}

// Massless, contact-free geoms, cameras and lights never enter the dynamics: the same run with
// and without them is bit-identical (state after 2000 steps, 1-DOF and full crane).
TEST(ModelLoader, TrajectoryIsBitIdenticalToTheModelAsWritten) {
  const PluginRegistry registry = MakeDefaultRegistry();
  for (const char* scenario :
       {"scenarios/paper_sine_dob_ancc.toml", "scenarios/crane_sea_state4.toml"}) {
    std::vector<std::vector<double>> states;
    for (bool strip : {true, false}) {
      SimulationConfig config = BuildSimulationConfig(LoadScenarioFile(scenario, {}));
      config.strip_visual_elements = strip;
      const Simulation sim(registry, config);
      mjData* d = sim.MakeData();
      for (int k = 0; k < 2000; ++k) sim.Step(d, nullptr);
      const mjModel* m = sim.model();
      std::vector<double> s(d->qpos, d->qpos + m->nq);
      s.insert(s.end(), d->qvel, d->qvel + m->nv);
      s.insert(s.end(), d->userdata, d->userdata + m->nuserdata);
      states.push_back(s);
      mj_deleteData(d);
    }
    ASSERT_EQ(states[0].size(), states[1].size()) << scenario;
    EXPECT_EQ(std::memcmp(states[0].data(), states[1].data(), states[0].size() * sizeof(double)), 0)
        << scenario;
  }
}

}  // namespace
}  // namespace ahcsim
