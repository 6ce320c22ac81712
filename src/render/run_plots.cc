#include "render/run_plots.h"

#include <filesystem>

#include "cosim/simulation.h"
#include "render/png_writer.h"
#include "render/report_chart.h"

namespace ahcsim {

namespace {

// Bright enough to read on the dark legend box too.
constexpr std::array<float, 3> kBlue{0.16f, 0.5f, 1.0f};
constexpr std::array<float, 3> kOrange{1.0f, 0.56f, 0.1f};
constexpr std::array<float, 3> kGrey{0.7f, 0.7f, 0.74f};
constexpr double kLegendHeadroom = 0.3;

int SignalOrMinusOne(const Simulation& sim, const char* name) {
  for (std::size_t i = 0; i < sim.plugin_signal_specs().size(); ++i)
    if (sim.plugin_signal_specs()[i].name == name) return static_cast<int>(i);
  return -1;
}

ChartSeries Series(const std::string& name, std::array<float, 3> rgb, const MinMaxEnvelope& env,
                   double scale = 1.0) {
  ChartSeries s{name, rgb, {}, {}};
  env.Points(&s.x, &s.y, scale);
  return s;
}

void CreateFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RenderError(dir + ": cannot create folder: " + ec.message());
}

}  // namespace

RunPlots::RunPlots(const Simulation& sim, double duration_s)
    : sig_x_p_(sim.signal_index("x_p_m")),
      sig_P_i_(sim.signal_index("P_i_Pa")),
      sig_P_o_(sim.signal_index("P_o_Pa")),
      sig_x_v_(SignalOrMinusOne(sim, "x_v")),
      sig_x_v_cmd_(SignalOrMinusOne(sim, "x_v_cmd")),
      tip_(0, duration_s, kBins),
      payload_(0, duration_s, kBins),
      error_(0, duration_s, kBins),
      P_i_(0, duration_s, kBins),
      P_o_(0, duration_s, kBins),
      x_v_(0, duration_s, kBins),
      x_v_cmd_(0, duration_s, kBins) {}

void RunPlots::Add(const StepRecord& r) {
  if (!have_z0_) payload_z0_m_ = r.payload_z_m, tip_z0_m_ = r.heave.x_m, have_z0_ = true;
  const double t = r.time_s;
  const auto& s = r.plugin_signals;
  tip_.Add(t, r.heave.x_m - tip_z0_m_);
  payload_.Add(t, r.payload_z_m - payload_z0_m_);
  error_.Add(t, s[sig_x_p_] - r.tracking_target_m);
  P_i_.Add(t, s[sig_P_i_]);
  P_o_.Add(t, s[sig_P_o_]);
  if (sig_x_v_ >= 0) x_v_.Add(t, s[sig_x_v_]);
  if (sig_x_v_cmd_ >= 0) x_v_cmd_.Add(t, s[sig_x_v_cmd_]);
}

std::vector<std::string> RunPlots::FileNames() {
  return {"heave.png", "tracking_error.png", "pressures.png", "valve.png"};
}

std::vector<std::pair<std::string, LineChart>> RunPlots::Charts() const {
  std::vector<std::pair<std::string, LineChart>> out;
  LineChart heave;
  heave.title = "heave [m]";
  heave.x_label = "time [s]";
  heave.series = {Series("crane-tip heave x_h - x_h(0)", kBlue, tip_),
                  Series("payload heave z - z(0)", kOrange, payload_)};
  out.emplace_back("heave.png", heave);

  LineChart error;
  error.title = "tracking error x_p - x_d [mm]";
  error.x_label = "time [s]";
  error.series = {Series("x_p - x_d", kBlue, error_, 1e3)};
  out.emplace_back("tracking_error.png", error);

  LineChart pressures;
  pressures.title = "chamber pressures [MPa]";
  pressures.x_label = "time [s]";
  pressures.series = {Series("piston side P_i", kBlue, P_i_, 1e-6),
                      Series("rod side P_o", kOrange, P_o_, 1e-6)};
  out.emplace_back("pressures.png", pressures);

  LineChart valve;
  valve.title = "spool position x_v [-] (+-1 = fully open)";
  valve.x_label = "time [s]";
  valve.y_lo = -1.0;
  valve.y_hi = 1.5;  // room for the legend above the fully open spool
  valve.y_ticks = 5;
  // Series 0 is drawn last: the spool on top of its command.
  if (sig_x_v_ >= 0) valve.series.push_back(Series("spool x_v", kBlue, x_v_));
  if (sig_x_v_cmd_ >= 0) valve.series.push_back(Series("command x_v_cmd", kGrey, x_v_cmd_));
  out.emplace_back("valve.png", valve);
  for (auto& [name, chart] : out) chart.legend_headroom = kLegendHeadroom;
  return out;
}

void RunPlots::Write(const std::string& dir, PlotSize size) const {
  WriteChartPngs(Charts(), dir, size);
}

void WriteChartPngs(const std::vector<std::pair<std::string, LineChart>>& charts,
                    const std::string& dir, PlotSize size) {
  CreateFolder(dir);
  const ChartFonts fonts = ChartFonts::ForHeight(size.height_px);
  for (const auto& [name, chart] : charts) {
    Raster raster(size.width_px, size.height_px, {1, 1, 1});
    DrawReportChart(&raster, chart, ChartStyle::Report(), {0, 0, size.width_px, size.height_px},
                    fonts);
    WritePng(dir + "/" + name, raster.image());
  }
}

void WriteStackedChartPngs(const std::vector<std::pair<std::string, std::vector<LineChart>>>& pages,
                           const std::string& dir, PlotSize chart_size) {
  if (pages.empty()) return;
  const int per_page = static_cast<int>(pages.front().second.size());
  for (const auto& [name, charts] : pages)
    if (static_cast<int>(charts.size()) != per_page || per_page == 0)
      throw RenderError(dir + "/" + name + ": pages must hold the same number of charts");
  CreateFolder(dir);
  const ChartFonts fonts = ChartFonts::ForHeight(chart_size.height_px);
  for (const auto& [name, charts] : pages) {
    Raster raster(chart_size.width_px, chart_size.height_px * per_page, {1, 1, 1});
    for (int i = 0; i < per_page; ++i)  // chart 0 on top
      DrawReportChart(&raster, charts[static_cast<std::size_t>(i)], ChartStyle::Report(),
                      {0, i * chart_size.height_px, chart_size.width_px, chart_size.height_px},
                      fonts);
    WritePng(dir + "/" + name, raster.image());
  }
}

}  // namespace ahcsim
