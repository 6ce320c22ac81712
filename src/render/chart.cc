#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace ahcsim {

namespace {

void CopyText(char* dest, std::size_t size, const std::string& text) {
  std::snprintf(dest, size, "%s", text.c_str());
}

// Number of decimals that shows a tick step exactly (0.05 => 2, 20 => 0).
int DecimalsFor(double step) {
  return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

// [lo, hi] widened to whole steps; returns the grid-point count.
int NiceRange(double* lo, double* hi, int ticks, double* step) {
  if (!(*hi > *lo)) {
    const double pad = std::max(1e-3, std::abs(*lo) * 0.1);
    *lo -= pad;
    *hi += pad;
  }
  *step = NiceTickStep(*hi - *lo, ticks);
  *lo = std::floor(*lo / *step + 1e-9) * *step;
  *hi = std::ceil(*hi / *step - 1e-9) * *step;
  return static_cast<int>(std::lround((*hi - *lo) / *step)) + 1;
}

}  // namespace

double MaxAbsFinite(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v)
    if (std::isfinite(x)) m = std::max(m, std::fabs(x));
  return m;
}

double NiceTickStep(double span, int ticks) {
  const double raw = span / std::max(1, ticks);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw * (1 - 1e-9)) return m * decade;
  return 10.0 * decade;
}

ChartStyle ChartStyle::Report() {
  return {{1.0f, 1.0f, 1.0f, 1.0f}, {0.97f, 0.97f, 0.98f, 1.0f}, {0.25f, 0.27f, 0.3f, 0.9f},
          {0.1f, 0.1f, 0.12f},      {0.8f, 0.8f, 0.82f},         2.0f};
}

ChartStyle ChartStyle::Overlay() {
  return {{0.05f, 0.07f, 0.1f, 0.72f}, {0.0f, 0.0f, 0.0f, 0.35f}, {0.1f, 0.12f, 0.15f, 0.8f},
          {0.92f, 0.94f, 0.96f},       {0.35f, 0.38f, 0.42f},     2.0f};
}

std::string ChartAxis::Label(int i) const {
  char text[32];
  const double v = lo + step * i;
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(v) < 1e-9 * step ? 0.0 : v);
  return text;
}

ChartAxes ResolveAxes(const LineChart& chart) {
  double x_lo = chart.x_lo, x_hi = chart.x_hi, y_lo = chart.y_lo, y_hi = chart.y_hi;
  const bool auto_x = !(x_hi > x_lo), auto_y = !(y_hi > y_lo);
  if (auto_x || auto_y) {
    double dx_lo = 1e300, dx_hi = -1e300, dy_lo = 1e300, dy_hi = -1e300;
    for (const auto& s : chart.series)
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        dx_lo = std::min<double>(dx_lo, s.x[i]);
        dx_hi = std::max<double>(dx_hi, s.x[i]);
        dy_lo = std::min<double>(dy_lo, s.y[i]);
        dy_hi = std::max<double>(dy_hi, s.y[i]);
      }
    if (dx_lo > dx_hi) dx_lo = dx_hi = dy_lo = dy_hi = 0;  // no data
    if (auto_x) x_lo = dx_lo, x_hi = dx_hi;
    if (auto_y) y_lo = dy_lo, y_hi = dy_hi + chart.legend_headroom * (dy_hi - dy_lo);
  }
  const auto axis = [](bool automatic, double lo, double hi, int ticks) {
    ChartAxis a;
    if (automatic) {
      a.lines = NiceRange(&lo, &hi, ticks, &a.step);
    } else {
      a.lines = ticks + 1;
      a.step = (hi - lo) / ticks;
    }
    a.lo = lo, a.hi = hi;
    a.decimals = DecimalsFor(a.step);
    return a;
  };
  return {axis(auto_x, x_lo, x_hi, chart.x_ticks), axis(auto_y, y_lo, y_hi, chart.y_ticks)};
}

ChartRenderer::ChartRenderer() : figure_(std::make_unique<mjvFigure>()) {}
ChartRenderer::~ChartRenderer() = default;

void ChartRenderer::Draw(const LineChart& chart, const ChartStyle& style, mjrRect viewport,
                         const mjrContext* context) {
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  f.flg_legend = 1;
  f.flg_ticklabel[0] = f.flg_ticklabel[1] = 1;
  f.flg_extend = 0;
  f.linewidth = style.line_width_px;
  f.gridwidth = 1.0f;
  std::copy(style.figure_rgba.begin(), style.figure_rgba.end(), f.figurergba);
  std::copy(style.pane_rgba.begin(), style.pane_rgba.end(), f.panergba);
  std::copy(style.legend_rgba.begin(), style.legend_rgba.end(), f.legendrgba);
  std::copy(style.text_rgb.begin(), style.text_rgb.end(), f.textrgb);
  std::copy(style.grid_rgb.begin(), style.grid_rgb.end(), f.gridrgb);
  CopyText(f.title, sizeof f.title, chart.title);
  CopyText(f.xlabel, sizeof f.xlabel, chart.x_label);

  const ChartAxes axes = ResolveAxes(chart);
  f.gridsize[0] = axes.x.lines;
  f.gridsize[1] = axes.y.lines;
  f.range[0][0] = static_cast<float>(axes.x.lo);
  f.range[0][1] = static_cast<float>(axes.x.hi);
  f.range[1][0] = static_cast<float>(axes.y.lo);
  f.range[1][1] = static_cast<float>(axes.y.hi);
  std::snprintf(f.xformat, sizeof f.xformat, "%%.%df", axes.x.decimals);
  std::snprintf(f.yformat, sizeof f.yformat, "%%.%df", axes.y.decimals);
  std::snprintf(f.minwidth, sizeof f.minwidth, "%s", "-00.00");

  const std::size_t lines = std::min<std::size_t>(chart.series.size(), mjMAXLINE);
  for (std::size_t l = 0; l < lines; ++l) {
    const ChartSeries& s = chart.series[l];
    CopyText(f.linename[l], sizeof f.linename[l], s.name);
    std::copy(s.rgb.begin(), s.rgb.end(), f.linergb[l]);
    const std::size_t n = std::min({s.x.size(), s.y.size(), std::size_t{mjMAXLINEPNT}});
    for (std::size_t i = 0; i < n; ++i) {
      f.linedata[l][2 * i] = s.x[i];
      f.linedata[l][2 * i + 1] = s.y[i];
    }
    f.linepnt[l] = static_cast<int>(n);
  }
  mjr_figure(viewport, &f, context);
}

MinMaxEnvelope::MinMaxEnvelope(double t0_s, double t1_s, int buckets)
    : t0_s_(t0_s),
      bin_width_s_((t1_s > t0_s ? t1_s - t0_s : 1.0) / std::max(1, buckets)),
      bins_(static_cast<std::size_t>(std::max(1, buckets))) {}

void MinMaxEnvelope::Add(double t_s, double value) {
  const double pos = std::floor((t_s - t0_s_) / bin_width_s_);
  const auto i =
      static_cast<std::size_t>(std::clamp(pos, 0.0, static_cast<double>(bins_.size() - 1)));
  Bin& b = bins_[i];
  if (!b.used) {
    b = {t_s, value, t_s, value, true};
    return;
  }
  if (value < b.v_min) b.t_min = t_s, b.v_min = value;
  if (value > b.v_max) b.t_max = t_s, b.v_max = value;
}

void MinMaxEnvelope::Points(std::vector<float>* x, std::vector<float>* y, double y_scale) const {
  x->clear();
  y->clear();
  const auto push = [&](double t, double v) {
    x->push_back(static_cast<float>(t));
    y->push_back(static_cast<float>(v * y_scale));
  };
  for (const Bin& b : bins_) {
    if (!b.used) continue;
    if (b.t_min <= b.t_max) {
      push(b.t_min, b.v_min);
      if (b.t_max > b.t_min) push(b.t_max, b.v_max);
    } else {
      push(b.t_max, b.v_max);
      push(b.t_min, b.v_min);
    }
  }
}

double EngineeringScale(double max_abs) {
  if (!(max_abs > 0) || !std::isfinite(max_abs)) return 1.0;
  const double n = std::floor(std::log10(max_abs) / 3.0);
  return std::pow(10.0, 3.0 * n);
}

std::string EngineeringScaleText(double scale) {
  if (scale == 1.0) return "";
  return " [x 1e" + std::to_string(static_cast<int>(std::lround(std::log10(scale)))) + "]";
}

ChartSeries EnvelopeSeries(const std::string& name, std::array<float, 3> rgb,
                           const std::vector<double>& t, const std::vector<double>& v, double t0,
                           double t1, double scale, int bins) {
  MinMaxEnvelope env(t0, t1, bins);
  for (std::size_t k = 0; k < t.size() && k < v.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1 && std::isfinite(v[k])) env.Add(t[k], v[k]);
  ChartSeries s{name, rgb, {}, {}};
  env.Points(&s.x, &s.y, 1.0 / scale);
  return s;
}

}  // namespace ahcsim
