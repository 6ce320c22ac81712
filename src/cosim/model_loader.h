// Loads an MJCF twice: as written, for renderers, and as a physics model without its
// visual-only elements, for the step loop.
//
// MuJoCo computes the pose of every geom, camera and light in every step (mj_kinematics,
// mj_camlight), drawn or not. The 1-DOF model carries 30 massless, contact-free geoms for the
// renderer; they cost a third of its bare mj_step (bench/README.md). The physics model drops
//   - <geom .../> elements of class "visual" that set none of mass, density, contype or
//     conaffinity themselves (the class makes them massless and contact-free),
//   - every <camera .../> and <light .../>,
// and is used only if it compiles to the same dynamics: the same counts of bodies, joints, DOFs,
// sites, actuators, sensors, tendons and equalities, bit-identical body masses, positions and
// centres of mass, the same inertia tensors (to 1e-12: massless geoms can reorder the principal
// axes MuJoCo stores), joint springs, damping and options, and as many colliding geoms
// (contype or conaffinity set). Otherwise the physics model is the model as written. The
// shipped models' trajectories are bit-identical either way (tests/cosim/model_loader_test.cc).
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace ahcsim {

// The MJCF text without the visual-only elements above.
std::string StripVisualElements(const std::string& mjcf_text);

struct LoadedModels {
  mjModel* physics = nullptr;  // step loop; == full when nothing could be stripped
  mjModel* full = nullptr;     // as written: renderers
  bool stripped = false;       // physics is a separate, smaller model
};

// Loads `path`; with strip_visual, also the physics model. The caller owns both models (delete
// physics only if stripped). Throws ConfigError naming the file on a load error.
LoadedModels LoadModels(const std::string& path, bool strip_visual);

// True if the two models have the same dynamics in the sense above.
bool SameDynamics(const mjModel* a, const mjModel* b);

}  // namespace ahcsim
