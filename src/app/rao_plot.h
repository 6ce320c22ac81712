// `ahcsim plot-rao FILE`: a loaded RAO set drawn per DOF (amplitude and phase against ω, one line
// per heading), so a user can check an import by eye (docs/vessel.md, "Checking an import").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "render/chart.h"
#include "vessel/rao.h"
#include "vessel/rao_formats.h"

namespace ahcsim {

// One page per DOF, named rao_<dof>.png: amplitude (m/m, or deg/m for rotations) and phase
// (deg, lead on the crest, in (−180, 180]) against ω, a series per table heading.
std::vector<std::pair<std::string, std::vector<LineChart>>> RaoPlotPages(const RaoTable& table);

struct PlotRaoOptions {
  std::string file;
  std::string output_dir;  // default renders/<file stem>_rao/
  RaoImportOptions import;
  bool quiet = false;
};

// Loads the file as `ahcsim run` would and writes the pages. Returns 0, 2 for bad input (one
// line on stderr naming the file) or 1 if the PNGs cannot be written.
int PlotRaoCommand(const PlotRaoOptions& options);

}  // namespace ahcsim
