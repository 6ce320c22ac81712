#include "cosim/model_loader.h"

// GCC 12 with -fsanitize=address (tests/ci/sanitizers.sh) warns -Wmaybe-uninitialized inside
// libstdc++'s std::regex compiler: a false positive, GCC bug 105616. Off for that build only.
#if defined(__SANITIZE_ADDRESS__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

#include "plugin/registry.h"

namespace ahcsim {
namespace {

// MuJoCo's message spans lines (element, line number); keep it on one line.
std::string OneLine(const char* error) {
  std::string text = error[0] ? error : "cannot load model";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text;
}

mjModel* LoadOrThrow(const std::string& path, const mjVFS* vfs) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), vfs, error, sizeof error);
  if (!m) throw ConfigError("run.model: " + path + ": " + OneLine(error));
  return m;
}

// The physics model from stripped text, compiled from a VFS file with the model's own name so
// that relative asset paths still resolve beside the original file. Null if it does not load.
mjModel* LoadStripped(const std::string& path, const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const std::string name = std::filesystem::path(path).filename().string();
  mjModel* m = nullptr;
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) == 0) {
    const int i = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[i], text.data(), text.size());
    char error[1024] = "";
    m = mj_loadXML(path.c_str(), vfs.get(), error, sizeof error);
  }
  mj_deleteVFS(vfs.get());
  return m;
}

template <class T>
bool SameArray(const T* a, const T* b, int n) {
  return n == 0 || std::memcmp(a, b, sizeof(T) * static_cast<std::size_t>(n)) == 0;
}

// Field by field (the struct has padding).
bool SameOptions(const mjOption& a, const mjOption& b) {
  return a.timestep == b.timestep && SameArray(a.gravity, b.gravity, 3) &&
         SameArray(a.wind, b.wind, 3) && a.density == b.density && a.viscosity == b.viscosity &&
         a.integrator == b.integrator && a.disableflags == b.disableflags &&
         a.enableflags == b.enableflags && a.cone == b.cone && a.jacobian == b.jacobian &&
         a.solver == b.solver && a.iterations == b.iterations && a.impratio == b.impratio;
}

// Body inertia tensors about the COM in the body frame, R diag(I) Rᵀ with R from body_iquat:
// massless geoms leave the tensor alone, but can change which principal axis MuJoCo lists
// first. Equal to 1e-12 of the largest moment.
bool SameInertiaTensors(const mjModel* a, const mjModel* b) {
  const auto tensor = [](const mjModel* m, int body, double out[9]) {
    double r[9];
    mju_quat2Mat(r, m->body_iquat + 4 * body);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        out[3 * i + j] = 0;
        for (int k = 0; k < 3; ++k)
          out[3 * i + j] += r[3 * i + k] * m->body_inertia[3 * body + k] * r[3 * j + k];
      }
  };
  for (int body = 0; body < a->nbody; ++body) {
    double ta[9], tb[9];
    tensor(a, body, ta);
    tensor(b, body, tb);
    const double scale = std::max(
        {a->body_inertia[3 * body], a->body_inertia[3 * body + 1], a->body_inertia[3 * body + 2]});
    for (int i = 0; i < 9; ++i)
      if (std::abs(ta[i] - tb[i]) > 1e-12 * scale) return false;
  }
  return true;
}

int CollidingGeoms(const mjModel* m) {
  int n = 0;
  for (int i = 0; i < m->ngeom; ++i) n += (m->geom_contype[i] | m->geom_conaffinity[i]) != 0;
  return n;
}

}  // namespace

std::string StripVisualElements(const std::string& text) {
  // Self-closing elements only; [^>] spans line breaks.
  static const std::regex visual_geom(R"(<geom\b[^>]*\bclass\s*=\s*"visual"[^>]*/>)");
  static const std::regex physics_attribute(R"(\b(mass|density|contype|conaffinity)\s*=)");
  static const std::regex camera_or_light(R"(<(camera|light)\b[^>]*/>)");
  std::string out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), visual_geom);
  std::size_t copied = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const std::string element = it->str();
    if (std::regex_search(element, physics_attribute)) continue;  // sets physics: keep
    out.append(text, copied, static_cast<std::size_t>(it->position()) - copied);
    copied = static_cast<std::size_t>(it->position() + it->length());
  }
  out.append(text, copied);
  return std::regex_replace(out, camera_or_light, "");
}

bool SameDynamics(const mjModel* a, const mjModel* b) {
  if (a->nq != b->nq || a->nv != b->nv || a->nbody != b->nbody || a->njnt != b->njnt ||
      a->nsite != b->nsite || a->nu != b->nu || a->na != b->na || a->nsensor != b->nsensor ||
      a->ntendon != b->ntendon || a->neq != b->neq || a->nM != b->nM ||
      a->nnumeric != b->nnumeric || a->ntext != b->ntext)
    return false;
  return SameArray(a->body_mass, b->body_mass, a->nbody) && SameInertiaTensors(a, b) &&
         SameArray(a->body_ipos, b->body_ipos, 3 * a->nbody) &&
         SameArray(a->body_pos, b->body_pos, 3 * a->nbody) &&
         SameArray(a->body_quat, b->body_quat, 4 * a->nbody) &&
         SameArray(a->dof_damping, b->dof_damping, a->nv) &&
         SameArray(a->dof_armature, b->dof_armature, a->nv) &&
         SameArray(a->jnt_stiffness, b->jnt_stiffness, a->njnt) &&
         SameArray(a->site_pos, b->site_pos, 3 * a->nsite) &&
         SameArray(a->qpos0, b->qpos0, a->nq) && CollidingGeoms(a) == CollidingGeoms(b) &&
         SameOptions(a->opt, b->opt);
}

LoadedModels LoadModels(const std::string& path, bool strip_visual) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError("run.model: " + path + ": no such model file");
  LoadedModels out;
  out.full = LoadOrThrow(path, nullptr);
  out.physics = out.full;
  if (!strip_visual) return out;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string original = text.str();
  const std::string stripped = StripVisualElements(original);
  if (stripped == original) return out;
  mjModel* physics = LoadStripped(path, stripped);
  if (physics && SameDynamics(out.full, physics)) {
    out.physics = physics;
    out.stripped = true;
  } else if (physics) {
    mj_deleteModel(physics);
  }
  return out;
}

}  // namespace ahcsim
