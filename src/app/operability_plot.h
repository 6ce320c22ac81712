// The operability heat map (DIR/operability.png): one panel per group (e.g. per controller),
// Hs up, period across; green where the criterion holds (shading to yellow as the first
// criterion's metric approaches its limit), orange to red where it fails, grey where the run
// failed; each cell shows the first criterion's metric (worst over combined cases). The panel
// title gives the scatter-weighted operability.
#pragma once

#include <string>

#include "render/heat_map.h"
#include "sweep/manifest.h"
#include "sweep/sweep_outputs.h"

namespace ahcsim {

HeatMap OperabilityHeatMap(const Manifest& m, const OperabilityReport& report);

// Throws RenderError.
void WriteOperabilityPng(const Manifest& m, const OperabilityReport& report,
                         const std::string& path);

}  // namespace ahcsim
