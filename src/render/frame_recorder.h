// Frames of a running simulation at given simulation times, whatever the MuJoCo step.
//
// Frame j shows the state at exactly t_j. With t_j in the step interval [t_k, t_k + dt):
//   qpos(t_j) = qpos_k ⊕ (t_j − t_k)·qvel_{k+1}   (mj_integratePos)
// which is the semi-implicit Euler step's own position update over the fraction of the step
// (qpos_{k+1} = qpos_k ⊕ dt·qvel_{k+1}); when t_j = t_k (the frame rate divides the step rate)
// it is qpos_k exactly, the state the step's own kinematics saw. The vessel joints are then set
// to their prescribed motion at t_j by the VesselPrescription, as the co-simulation does at the
// start of every step.
//
// The recorder only reads the simulation's mjData (a copy of qpos before the step, qvel after
// it); the run's outputs are byte-identical with and without it.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cosim/step_record.h"
#include "render/scene.h"

namespace ahcsim {

class Simulation;

struct FrameTimes {
  std::int64_t count = 0;
  std::function<double(std::int64_t)> time_s;  // ascending
  // t_j = j/fps for 0 <= t_j < duration: duration·fps frames, a video exactly `duration` long.
  static FrameTimes Video(double fps, double duration_s);
  static FrameTimes Still(double t_s);
};

// Text shown in the overlay, fixed for the run.
struct RunLabels {
  std::string sea;         // e.g. "regular, A 3 m, T 10 s"
  std::string controller;  // e.g. "dob_ancc"
  double settle_s = 20;    // the running efficiency counts from here, as summary.json does
};

// (d, t) => the vessel joints' qpos (and qvel) in d at time t, as the co-simulation prescribes
// them.
using VesselPrescription = std::function<void(mjData* d, double t_s)>;

class FrameRecorder {
 public:
  using Sink = std::function<void(const RgbImage& frame, double t_s)>;
  // Creates the scene renderer (and its GL context) on the calling thread. Throws RenderError.
  FrameRecorder(const Simulation& sim, const SceneConfig& scene, VesselPrescription vessel,
                RunLabels labels, FrameTimes times, Sink sink);
  ~FrameRecorder();

  // Call with the simulation's data before and after every Simulation::Step.
  void BeforeStep(const mjData* d);
  void AfterStep(const StepRecord& record, const mjData* d);

  std::int64_t frames_done() const { return next_frame_; }
  // The renderer, holding the state of the frame last rendered (for tests and tools).
  const SceneRenderer& scene() const { return *scene_; }
  bool done() const { return next_frame_ >= times_.count; }
  // The running compensation efficiency, 1 − p2p(payload)/p2p(tip) over [settle_s, t].
  double running_efficiency() const;

  static constexpr double kStripChartWindow_s = 30.0;

 private:
  std::int64_t StepOf(double t_s) const;
  void RenderFrame(const StepRecord& record, double t_s);
  void UpdateStripChart();

  const Simulation& sim_;
  RunLabels labels_;
  FrameTimes times_;
  Sink sink_;
  VesselPrescription vessel_;
  std::unique_ptr<SceneRenderer> scene_;
  double dt_s_;
  std::int64_t next_frame_ = 0, next_frame_step_ = -1;
  std::vector<mjtNum> qpos_k_;
  bool captured_ = false;
  int sig_x_p_ = -1;
  // Overlay data.
  double payload_z0_m_ = 0, tip_z0_m_ = 0;  // t = 0 values: the chart shows heave about them
  double tip_min_ = 1e300, tip_max_ = -1e300, payload_min_ = 1e300, payload_max_ = -1e300;
  std::int64_t chart_every_steps_ = 1;
  struct ChartSample {
    float t_s, tip_m, payload_m, stroke_m;
  };
  std::vector<ChartSample> chart_ring_;
  std::size_t chart_head_ = 0, chart_size_ = 0;
  double chart_abs_max_m_ = 0;
  LineChart strip_chart_;
  RgbImage frame_;
};

}  // namespace ahcsim
