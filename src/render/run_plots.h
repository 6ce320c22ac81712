// The PNG plots every run writes to DIR/plots/, drawn on the CPU (render/report_chart.h):
//   heave.png           crane-tip heave x_h - x_h(0) and payload heave z - z(0) [m]
//   tracking_error.png  x_p - x_d [mm]
//   pressures.png       chamber pressures P_i, P_o [MPa]
//   valve.png           spool position x_v and command x_v_cmd [-]
// Each series is kept as a min/max envelope over a fixed number of time bins, so memory is
// constant and peaks are not lost, however long the run.
#pragma once

#include <string>
#include <vector>

#include "cosim/step_record.h"
#include "render/chart.h"

namespace ahcsim {

class Simulation;

struct PlotSize {
  int width_px = 800;
  int height_px = 450;
};

class RunPlots {
 public:
  RunPlots(const Simulation& sim, double duration_s);
  void Add(const StepRecord& record);  // every step
  // The charts as drawn (also for tests).
  std::vector<std::pair<std::string, LineChart>> Charts() const;
  // Renders every chart to `dir`/<name>.png (dir is created). Throws RenderError.
  void Write(const std::string& dir, PlotSize size = {}) const;

  static std::vector<std::string> FileNames();

 private:
  static constexpr int kBins = 450;  // 900 points per series, below mjMAXLINEPNT
  int sig_x_p_, sig_P_i_, sig_P_o_, sig_x_v_, sig_x_v_cmd_;
  bool have_z0_ = false;
  double payload_z0_m_ = 0, tip_z0_m_ = 0;
  MinMaxEnvelope tip_, payload_, error_, P_i_, P_o_, x_v_, x_v_cmd_;
};

// Draws each chart on the CPU and writes it as a PNG. Throws RenderError.
void WriteChartPngs(const std::vector<std::pair<std::string, LineChart>>& charts,
                    const std::string& dir, PlotSize size);

// Renders each page's charts stacked top to bottom, each chart `chart_size`, into one PNG per
// page (dir/<name>); every page must hold the same number of charts. Throws RenderError.
void WriteStackedChartPngs(const std::vector<std::pair<std::string, std::vector<LineChart>>>& pages,
                           const std::string& dir, PlotSize chart_size);

}  // namespace ahcsim
