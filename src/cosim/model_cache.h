// LoadModels (cosim/model_loader.h) with a process-wide memo, for commands that build many
// Simulations from one MJCF (`ahcsim sweep`, `ahcsim regress`, the sweep benchmark): the first
// load parses and compiles the file (twice: as written and stripped); later loads of the same text
// are mj_copyModel copies of the kept models, bit-identical to a fresh load.
//
// Why: MuJoCo 2.2.2 parses and compiles XML under one process-wide lock, so with two sweep jobs
// the model loads of the cases run one at a time; for the 10 s crane cases of the sweep benchmark
// the load was a sixth of a case (bench/README.md, "Sweep throughput").
//
// Kept only for files that reference no other file (no `file=` attribute: includes, meshes,
// textures, height fields), so the file's text is all of the model, and only for loads without a
// MuJoCo warning (a warning refuses the model, and a copy would not repeat it). The key is the
// path, the strip flag and the whole text, so an edited file is loaded afresh. At most
// kMaxEntries models are kept (the oldest is dropped).
#pragma once

#include <string>

#include "cosim/model_loader.h"

namespace ahcsim {

inline constexpr int kModelCacheMaxEntries = 8;

// As LoadModels: the caller owns the returned models. Thread-safe.
LoadedModels LoadModelsShared(const std::string& path, bool strip_visual);

// Models loaded so far by parsing (not copied): for tests.
long ModelCacheParses();

}  // namespace ahcsim
