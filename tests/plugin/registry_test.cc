// Plugin registry: MJCF <custom> binding, attribute validation with the instance and key named,
// and the userdata layout.
#include "plugin/registry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/build.h"
#include "cosim/simulation.h"

namespace {

std::string WriteModel(const std::string& name, const std::string& custom) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ahcsim_registry_" + name + ".xml")).string();
  std::ofstream(path) << R"(<mujoco><custom>)" << custom << R"(</custom><worldbody>
    <body name="vessel"><joint name="vessel_heave" type="slide" axis="0 0 1"/>
      <geom type="box" size="1 1 1" mass="1000"/>
      <body name="payload" pos="0 0 -5"><joint name="stroke" type="slide" axis="0 0 -1"/>
        <geom type="box" size="1 1 1" mass="100"/></body></body></worldbody></mujoco>)";
  return path;
}

const char* kBinding = R"(<text name="ahc_cylinder:plugin" data="hydraulic.cylinder"/>
  <text name="ahc_cylinder:joint" data="stroke"/>
  <text name="ahc_cylinder:payload_body" data="payload"/>)";

// Binds the instances of a model; returns the error message, or "" on success.
std::string BindError(const std::string& name, const std::string& custom,
                      const ahcsim::ConfigOverrides& overrides = {}) {
  ahcsim::InstallMujocoErrorHandler();
  const ahcsim::PluginRegistry registry = ahcsim::MakeDefaultRegistry();
  char error[512] = "";
  mjModel* m = mj_loadXML(WriteModel(name, custom).c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  std::string message;
  try {
    ahcsim::BindPlugins(registry, m, overrides, 0);
  } catch (const ahcsim::ConfigError& e) {
    message = e.what();
  }
  mj_deleteModel(m);
  return message;
}

TEST(Registry, OutOfRangeNamesInstanceKeyAndRange) {
  EXPECT_EQ(BindError("range", std::string(kBinding) +
                                   R"(<numeric name="ahc_cylinder:beta_Pa" data="-1"/>)"),
            "ahc_cylinder:beta_Pa: -1 is out of range (0, 1e11]");
}

TEST(Registry, UnknownKeyIsRefusedAndValidKeysListed) {
  const std::string msg = BindError(
      "unknown", std::string(kBinding) + R"(<numeric name="ahc_cylinder:bta_Pa" data="1"/>)");
  EXPECT_NE(msg.find("ahc_cylinder:bta_Pa: unknown attribute of hydraulic.cylinder"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("beta_Pa"), std::string::npos) << msg;
}

TEST(Registry, MissingRequiredTextAttributeIsRefused) {
  EXPECT_EQ(BindError("missing", R"(<text name="c:plugin" data="hydraulic.cylinder"/>)"),
            "c:joint: required attribute of hydraulic.cylinder is missing");
}

TEST(Registry, UnknownPluginAndUnboundInstanceAreRefused) {
  EXPECT_NE(BindError("noplugin", R"(<text name="c:plugin" data="hydraulic.pump"/>)")
                .find("c:plugin: unknown plugin 'hydraulic.pump' (registered: hydraulic.cylinder)"),
            std::string::npos);
  EXPECT_NE(BindError("unbound", R"(<numeric name="c:beta_Pa" data="1e9"/>)").find("c:plugin"),
            std::string::npos);
}

TEST(Registry, MissingJointAndBadChoiceAreRefused) {
  EXPECT_EQ(BindError("nojoint", R"(<text name="c:plugin" data="hydraulic.cylinder"/>
      <text name="c:joint" data="nosuch"/>)"),
            "c:joint: no joint named 'nosuch' in the model (valid: a slide joint: vessel_heave, "
            "stroke)");
  EXPECT_NE(BindError("choice", std::string(kBinding) +
                                    R"(<text name="ahc_cylinder:spool_dynamics" data="third"/>)")
                .find("ahc_cylinder:spool_dynamics: 'third' is not one of: none, first_order"),
            std::string::npos);
}

TEST(Registry, DragWithoutPayloadBodyIsRefused) {
  EXPECT_EQ(BindError("nopayload", R"(<text name="c:plugin" data="hydraulic.cylinder"/>
      <text name="c:joint" data="stroke"/>)"),
            "c:payload_body: drag and buoyancy need a payload body");
}

TEST(Registry, CrossAttributeChecksNameTheKey) {
  EXPECT_NE(BindError("areas", std::string(kBinding) +
                                   R"(<numeric name="ahc_cylinder:A_o_m2" data="0.02"/>)")
                .find("ahc_cylinder:A_o_m2: 0.02 must be below A_i_m2"),
            std::string::npos);
}

TEST(Registry, OverridesAreValidatedLikeMjcfValues) {
  EXPECT_EQ(BindError("override", kBinding, {{"ahc_cylinder:beta_Pa", "0"}}),
            "ahc_cylinder:beta_Pa: 0 is out of range (0, 1e11]");
  EXPECT_NE(BindError("override2", kBinding, {{"other:beta_Pa", "1e9"}}).find("no plugin instance"),
            std::string::npos);
}

TEST(Registry, MisspeltAttributeGetsADidYouMean) {
  const std::string msg = BindError(
      "typo", std::string(kBinding) + R"(<numeric name="ahc_cylinder:bta_Pa" data="1e9"/>)");
  EXPECT_NE(msg.find("did you mean beta_Pa?"), std::string::npos) << msg;
}

TEST(Registry, ValueInTheWrongElementIsRefused) {
  EXPECT_NE(BindError("as_text",
                      std::string(kBinding) + R"(<text name="ahc_cylinder:beta_Pa" data="1e9"/>)")
                .find("ahc_cylinder:beta_Pa: given as <text>, but it is a numeric attribute"),
            std::string::npos);
  EXPECT_NE(BindError("as_numeric", R"(<text name="c:plugin" data="hydraulic.cylinder"/>
      <numeric name="c:joint" data="1"/>)")
                .find("c:joint: given as <numeric>, but it is a text attribute"),
            std::string::npos);
}

TEST(Registry, NonFiniteValueIsRefusedWithTheRange) {
  EXPECT_EQ(BindError("nan", std::string(kBinding), {{"ahc_cylinder:beta_Pa", "nan"}}),
            "ahc_cylinder:beta_Pa: nan is not a finite number (valid: (0, 1e11])");
}

TEST(Registry, ErrorsCarryTheInstanceAndKey) {
  ahcsim::InstallMujocoErrorHandler();
  const ahcsim::PluginRegistry registry = ahcsim::MakeDefaultRegistry();
  char error[512] = "";
  mjModel* m = mj_loadXML(WriteModel("parts", kBinding).c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  try {
    ahcsim::BindPlugins(registry, m, {{"ahc_cylinder:A_o_m2", "0.5"}}, 0);
    ADD_FAILURE() << "accepted A_o > A_i";
  } catch (const ahcsim::PluginConfigError& e) {
    EXPECT_EQ(e.instance(), "ahc_cylinder");
    EXPECT_EQ(e.key(), "A_o_m2");
    EXPECT_EQ(e.problem(), "0.5 must be below A_i_m2 = 0.01113 (valid: (0, 0.01113))");
  }
  mj_deleteModel(m);
}

TEST(Registry, StateIsPlacedAfterReservedUserdataAndSized) {
  ahcsim::InstallMujocoErrorHandler();
  const ahcsim::PluginRegistry registry = ahcsim::MakeDefaultRegistry();
  char error[512] = "";
  const std::string custom = std::string(kBinding) +
                             R"(<text name="second:plugin" data="hydraulic.cylinder"/>
                                <text name="second:joint" data="vessel_heave"/>
                                <numeric name="second:drag_enabled" data="0"/>)";
  mjModel* m = mj_loadXML(WriteModel("layout", custom).c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  const auto bound = ahcsim::BindPlugins(registry, m, {}, 7);
  ASSERT_EQ(bound.size(), 2u);
  const int n = bound[0].spec->nstate;
  EXPECT_EQ(bound[0].state_adr, 7);
  EXPECT_EQ(bound[1].state_adr, 7 + n);
  EXPECT_EQ(m->nuserdata, 7 + 2 * n);
  mj_deleteModel(m);
}

}  // namespace
