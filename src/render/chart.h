// Line charts: title with the unit, x-axis label, tick labels, grid and legend. ChartRenderer
// draws them with MuJoCo's own 2-D renderer (mjvFigure / mjr_figure) for the live strip chart in
// videos; the PNG plots are drawn on the CPU from the same LineChart (render/report_chart.h).
// MuJoCo's fonts and the PNG glyph cache are ASCII only, so every label must be ASCII.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ahcsim {

struct ChartSeries {
  std::string name;  // legend entry
  std::array<float, 3> rgb{1, 1, 1};
  std::vector<float> x, y;  // at most mjMAXLINEPNT points; x ascending
};

struct ChartStyle {
  std::array<float, 4> figure_rgba, pane_rgba, legend_rgba;
  std::array<float, 3> text_rgb, grid_rgb;
  float line_width_px;
  static ChartStyle Report();   // white background, for PNG plots
  static ChartStyle Overlay();  // dark and translucent, over a video frame
};

struct LineChart {
  std::string title;    // e.g. "heave [m]"
  std::string x_label;  // e.g. "time [s]"
  std::vector<ChartSeries> series;
  // Axis ranges; lo >= hi: from the data, widened to whole tick steps.
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  int x_ticks = 7, y_ticks = 5;  // approximate number of grid lines
  // Automatic y range: room above the data, as a fraction of its span, for the legend (which
  // both renderers draw top right, inside the plot).
  double legend_headroom = 0.0;
};

// Line colours of the report charts, distinct on white and on the dark legend box: series i
// takes kSeriesColours[i % 6] (sweep/sweep_file.cc allows at most 6 lines a plot).
inline constexpr std::array<std::array<float, 3>, 6> kSeriesColours = {{{0.16f, 0.5f, 1.0f},
                                                                        {1.0f, 0.56f, 0.1f},
                                                                        {0.3f, 0.75f, 0.35f},
                                                                        {0.9f, 0.3f, 0.3f},
                                                                        {0.65f, 0.45f, 0.9f},
                                                                        {0.6f, 0.6f, 0.62f}}};

// One axis of a chart as drawn: its range, grid lines lo, lo + step, ... hi (`lines` of them)
// and the decimals its tick labels need.
struct ChartAxis {
  double lo = 0, hi = 1, step = 1;
  int lines = 2, decimals = 0;
  std::string Label(int i) const;  // tick label of grid line i
};
struct ChartAxes {
  ChartAxis x, y;
};
// The axes of `chart`: its fixed ranges, or the data's widened to whole tick steps.
ChartAxes ResolveAxes(const LineChart& chart);

// The largest |v_i| over the finite values (0 when there are none).
double MaxAbsFinite(const std::vector<double>& v);

// A tick step of 1, 2 or 5 × 10^n with about `ticks` steps across `span`.
double NiceTickStep(double span, int ticks);

class ChartRenderer {
 public:
  ChartRenderer();
  ~ChartRenderer();
  ChartRenderer(const ChartRenderer&) = delete;
  ChartRenderer& operator=(const ChartRenderer&) = delete;
  // Draws into `viewport` of the current framebuffer of `context`. Series beyond mjMAXLINE and
  // points beyond mjMAXLINEPNT are dropped.
  void Draw(const LineChart& chart, const ChartStyle& style, mjrRect viewport,
            const mjrContext* context);

 private:
  std::unique_ptr<mjvFigure> figure_;  // ~800 kB: kept, not rebuilt per frame
};

// Keeps the shape of a long signal in a bounded number of points: the time axis [t0, t1] is cut
// into `buckets` equal bins and each bin keeps its minimum and maximum sample (in time order),
// so peaks survive decimation. Constant memory, whatever the run length.
class MinMaxEnvelope {
 public:
  MinMaxEnvelope(double t0_s, double t1_s, int buckets);
  void Add(double t_s, double value);
  // (x, y) points, at most 2·buckets.
  void Points(std::vector<float>* x, std::vector<float>* y, double y_scale = 1.0) const;

 private:
  struct Bin {
    double t_min, v_min, t_max, v_max;
    bool used = false;
  };
  double t0_s_, bin_width_s_;
  std::vector<Bin> bins_;
};

// 10^(3n) that brings the largest magnitude into [1, 1000) (1 for zero or non-finite), and its
// title suffix (" [x 1e-3]"; "" for 1), so tick labels stay short.
double EngineeringScale(double max_abs);
std::string EngineeringScaleText(double scale);

// (t, v) samples within [t0, t1] (non-finite values skipped) as a series of `bins` min/max
// buckets, values divided by `scale`.
ChartSeries EnvelopeSeries(const std::string& name, std::array<float, 3> rgb,
                           const std::vector<double>& t, const std::vector<double>& v, double t0,
                           double t1, double scale, int bins);

}  // namespace ahcsim
