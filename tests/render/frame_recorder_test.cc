// Frame timing: frame j shows the state at exactly t_j = j/fps, whatever the MuJoCo step, and the
// recorder leaves the simulation untouched. Chart helpers. Renderers in parallel threads.
#include "render/frame_recorder.h"

#include <gtest/gtest.h>

#include <thread>

#include "app/build.h"
#include "app/run.h"
#include "render/chart.h"

namespace ahcsim {
namespace {

Scenario ShortDefaultScenario(double duration_s) {
  // At 1 kHz: the frame-time tests below count frames on a 1 ms step grid.
  return LoadScenarioFile("scenarios/paper_sine_dob_ancc.toml",
                          {"run.duration_s=" + std::to_string(duration_s), "run.timestep_s=0.001"});
}

// Simulation keeps pointers into the registry: it must outlive every Simulation.
const PluginRegistry& Registry() {
  static const PluginRegistry registry = MakeDefaultRegistry();
  return registry;
}

SceneConfig TinyScene() {
  SceneConfig c;
  c.canvas.width_px = 64;
  c.canvas.height_px = 36;
  c.layout = CameraLayout::kWide;
  c.overlay = false;
  return c;
}

struct ShownFrame {
  double t_s, vessel_m, stroke_m;
};

struct Recorded {
  std::vector<ShownFrame> frames;
  std::vector<double> stroke_m;  // sim qpos of the stroke joint at t_k, k = 0..n+1
  std::vector<double> payload_z_m;
  std::vector<ShownFrame> shown_payload;
};

// Runs `duration_s` with a recorder at `fps`, keeping the shown state of every frame and the
// simulation's own stroke at every step.
Recorded RunWithRecorder(double fps, double duration_s) {
  const Scenario sc = ShortDefaultScenario(duration_s);
  Simulation sim(Registry(), BuildSimulationConfig(sc));
  const mjModel* m = sim.model();
  const int vessel_adr = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "vessel_heave")];
  const int stroke_adr = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "stroke")];
  Recorded out;
  std::unique_ptr<FrameRecorder> recorder;
  SceneConfig scene = TinyScene();
  scene.sea_elevation_m = RenderSeaSurface(sc, sim);
  recorder = std::make_unique<FrameRecorder>(
      sim, scene, RenderVesselPrescription(sim), RunLabels{}, FrameTimes::Video(fps, duration_s),
      [&](const RgbImage&, double t) {
        const mjData* shown = recorder->scene().data();
        out.frames.push_back({t, shown->qpos[vessel_adr], shown->qpos[stroke_adr]});
      });
  mjData* d = sim.MakeData();
  StepRecord rec;
  const auto n = std::llround(duration_s / sim.timestep_s());
  for (long k = 0; k <= n; ++k) {
    out.stroke_m.push_back(d->qpos[stroke_adr]);
    recorder->BeforeStep(d);
    sim.Step(d, &rec);
    out.payload_z_m.push_back(rec.payload_z_m);
    recorder->AfterStep(rec, d);
  }
  out.stroke_m.push_back(d->qpos[stroke_adr]);
  EXPECT_TRUE(recorder->done());
  mj_deleteData(d);
  return out;
}

TEST(FrameTimes, CountIsDurationTimesFps) {
  // Frames at t = 0, 1/fps, ... below the duration: each is shown for 1/fps.
  EXPECT_EQ(FrameTimes::Video(30, 3.0).count, 90);
  EXPECT_EQ(FrameTimes::Video(25, 1.0).count, 25);
  EXPECT_EQ(FrameTimes::Video(30, 0.999).count, 30);
  EXPECT_EQ(FrameTimes::Video(30, 1.001).count, 31);
  EXPECT_DOUBLE_EQ(FrameTimes::Video(30, 3.0).time_s(45), 1.5);
}

TEST(FrameRecorder, OnTheStepGridAFrameIsExactlyTheStepState) {
  // 25 fps at 1 kHz: every frame time is a step time; the stroke is the step's own qpos.
  const Recorded r = RunWithRecorder(25, 1.0);
  ASSERT_EQ(r.frames.size(), 25u);
  const auto heave = BuildHeave(ShortDefaultScenario(1.0));
  for (const ShownFrame& f : r.frames) {
    const auto k = static_cast<std::size_t>(std::llround(f.t_s * 1000));
    EXPECT_EQ(f.stroke_m, r.stroke_m[k]) << "t = " << f.t_s;
    EXPECT_EQ(f.vessel_m, heave->At(f.t_s).x_m) << "t = " << f.t_s;
  }
}

TEST(FrameRecorder, OffTheGridAFrameIsTheEulerPositionUpdateOverTheStepFraction) {
  // 30 fps at 1 kHz: t_j = j/30 s falls between steps for j not a multiple of 3.
  const Recorded r = RunWithRecorder(30, 1.0);
  ASSERT_EQ(r.frames.size(), 30u);
  const auto heave = BuildHeave(ShortDefaultScenario(1.0));
  for (const ShownFrame& f : r.frames) {
    const auto k = static_cast<std::size_t>(std::floor(f.t_s * 1000 + 1e-9));
    const double s = f.t_s * 1000 - static_cast<double>(k);  // fraction of the step
    // x(t_k + s·dt) = x_k + s·(x_{k+1} − x_k): the Euler step moves x linearly at v_{k+1}.
    const double expected = r.stroke_m[k] + s * (r.stroke_m[k + 1] - r.stroke_m[k]);
    EXPECT_NEAR(f.stroke_m, expected, 1e-12) << "t = " << f.t_s;
    EXPECT_EQ(f.vessel_m, heave->At(f.t_s).x_m) << "t = " << f.t_s;
  }
  // Frame 1 is a third of the way through step 33.
  EXPECT_GT(r.frames[1].stroke_m, std::min(r.stroke_m[33], r.stroke_m[34]));
  EXPECT_LT(r.frames[1].stroke_m, std::max(r.stroke_m[33], r.stroke_m[34]));
}

TEST(FrameRecorder, LeavesTheSimulationUntouched) {
  const Recorded with = RunWithRecorder(30, 0.5);
  const Scenario sc = ShortDefaultScenario(0.5);
  Simulation sim(Registry(), BuildSimulationConfig(sc));
  mjData* d = sim.MakeData();
  StepRecord rec;
  for (std::size_t k = 0; k < with.payload_z_m.size(); ++k) {
    sim.Step(d, &rec);
    ASSERT_EQ(rec.payload_z_m, with.payload_z_m[k]) << "step " << k;
  }
  mj_deleteData(d);
}

TEST(SceneRenderer, ParallelThreadsRenderTheSameFrame) {
  // GL contexts are per thread; sweeps render from several threads at once.
  const Scenario sc = ShortDefaultScenario(1.0);
  Simulation sim(Registry(), BuildSimulationConfig(sc));
  mjData* d = sim.MakeData();
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + sim.model()->nq);
  mj_deleteData(d);
  const auto render = [&](RgbImage* out) {
    SceneConfig c = TinyScene();
    c.canvas.width_px = 160;
    c.canvas.height_px = 90;
    c.layout = CameraLayout::kSplit;
    c.sea_elevation_m = RenderSeaSurface(sc, sim);
    SceneRenderer scene(sim.render_model(), c);
    scene.SetState(qpos.data(), 0.25);
    scene.Render({}, out);
  };
  RgbImage alone, a, b;
  render(&alone);
  std::thread ta(render, &a), tb(render, &b);
  ta.join();
  tb.join();
  EXPECT_EQ(alone.rgb.size(), 3u * 160 * 90);
  EXPECT_EQ(a.rgb, alone.rgb);
  EXPECT_EQ(b.rgb, alone.rgb);
}

TEST(Chart, NiceTickStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(NiceTickStep(6.0, 4), 2.0);
  EXPECT_DOUBLE_EQ(NiceTickStep(120.0, 7), 20.0);
  EXPECT_DOUBLE_EQ(NiceTickStep(0.07, 5), 0.02);
  EXPECT_DOUBLE_EQ(NiceTickStep(1.0, 2), 0.5);
}

TEST(Chart, MinMaxEnvelopeKeepsEveryPeakInBoundedPoints) {
  MinMaxEnvelope env(0, 100, 50);
  for (int i = 0; i <= 100000; ++i) {
    const double t = i * 1e-3;
    env.Add(t, i == 73456 ? 10.0 : std::sin(t));
  }
  std::vector<float> x, y;
  env.Points(&x, &y);
  EXPECT_LE(x.size(), 100u);
  EXPECT_FLOAT_EQ(*std::max_element(y.begin(), y.end()), 10.0f);
  EXPECT_NEAR(*std::min_element(y.begin(), y.end()), -1.0, 1e-6);
  EXPECT_TRUE(std::is_sorted(x.begin(), x.end()));
}

}  // namespace
}  // namespace ahcsim
