#include "render/report_chart.h"

#include <algorithm>
#include <cmath>

namespace ahcsim {

namespace {

Rgb Opaque(const std::array<float, 4>& rgba) {
  return {rgba[0], rgba[1], rgba[2]};
}

int MaxTickLabelWidth(const ChartAxis& axis, const Font& font) {
  int w = 0;
  for (int i = 0; i < axis.lines; ++i) w = std::max(w, font.TextWidth(axis.Label(i)));
  return w;
}

// Pixel position of value `v` on an axis drawn from `from_px` (at lo) over `length_px` (to hi).
float AxisPixel(const ChartAxis& axis, double v, int from_px, double length_px) {
  return static_cast<float>(from_px + (v - axis.lo) / (axis.hi - axis.lo) * length_px);
}

void DrawGridAndTicks(Raster* raster, const ChartAxes& axes, const ChartStyle& style,
                      PixelRect pane, const Font& font) {
  const int gap = font.LineHeight() / 3;
  for (int i = 0; i < axes.x.lines; ++i) {
    const int x = static_cast<int>(
        std::lround(AxisPixel(axes.x, axes.x.lo + i * axes.x.step, pane.x, pane.width - 1)));
    raster->FillRect({x, pane.y, 1, pane.height}, style.grid_rgb);
    const std::string label = axes.x.Label(i);
    font.Draw(raster, x - font.TextWidth(label) / 2, pane.y + pane.height + gap, label,
              style.text_rgb);
  }
  for (int i = 0; i < axes.y.lines; ++i) {
    const int y = static_cast<int>(std::lround(AxisPixel(
        axes.y, axes.y.lo + i * axes.y.step, pane.y + pane.height - 1, -(pane.height - 1))));
    raster->FillRect({pane.x, y, pane.width, 1}, style.grid_rgb);
    const std::string label = axes.y.Label(i);
    font.Draw(raster, pane.x - gap - font.TextWidth(label), y - font.LineHeight() / 2, label,
              style.text_rgb);
  }
}

void DrawSeries(Raster* raster, const LineChart& chart, const ChartAxes& axes,
                const ChartStyle& style, PixelRect pane) {
  raster->SetClip(pane);
  std::vector<float> px, py;
  for (auto s = chart.series.rbegin(); s != chart.series.rend(); ++s) {
    const std::size_t n = std::min(s->x.size(), s->y.size());
    px.resize(n);
    py.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      px[i] = AxisPixel(axes.x, s->x[i], pane.x, pane.width);
      py[i] = AxisPixel(axes.y, s->y[i], pane.y + pane.height, -pane.height);
    }
    raster->Polyline(px, py, s->rgb, style.line_width_px);
  }
  raster->ResetClip();
}

void DrawLegend(Raster* raster, const LineChart& chart, const ChartStyle& style, PixelRect pane,
                const Font& font) {
  if (chart.series.empty()) return;
  const int pad = font.LineHeight() / 2;
  int names_w = 0;
  for (const auto& s : chart.series) names_w = std::max(names_w, font.TextWidth(s.name));
  const int n = static_cast<int>(chart.series.size());
  const PixelRect box{pane.x + pane.width - names_w - 3 * pad, pane.y + pad, names_w + 2 * pad,
                      n * font.LineHeight() + pad};
  raster->FillRect(box, Opaque(style.legend_rgba), style.legend_rgba[3]);
  for (int i = 0; i < n; ++i) {
    const ChartSeries& s = chart.series[static_cast<std::size_t>(i)];
    font.Draw(raster, box.x + box.width - pad - font.TextWidth(s.name),
              box.y + pad / 2 + i * font.LineHeight(), s.name, s.rgb);
  }
}

}  // namespace

ChartFonts ChartFonts::ForHeight(int height_px) {
  const int text_px = std::clamp(static_cast<int>(std::lround(12.0 * height_px / 450.0)), 9, 24);
  return {Font(text_px), Font(text_px + 2)};
}

PixelRect ChartPane(const LineChart& chart, const ChartFonts& fonts, PixelRect area) {
  const ChartAxes axes = ResolveAxes(chart);
  const int line = fonts.text.LineHeight(), pad = line / 2;
  const int left = area.x + pad + MaxTickLabelWidth(axes.y, fonts.text) + line / 3;
  const int top = area.y + pad + fonts.title.LineHeight() + pad / 2;
  const int right = area.x + area.width - pad - MaxTickLabelWidth(axes.x, fonts.text) / 2;
  const int bottom = area.y + area.height - pad - 2 * line - line / 3;
  return {left, top, std::max(1, right - left), std::max(1, bottom - top)};
}

void DrawReportChart(Raster* raster, const LineChart& chart, const ChartStyle& style,
                     PixelRect area, const ChartFonts& fonts) {
  const ChartAxes axes = ResolveAxes(chart);
  const PixelRect pane = ChartPane(chart, fonts, area);
  const Font& text = fonts.text;
  raster->FillRect(area, Opaque(style.figure_rgba), style.figure_rgba[3]);
  raster->FillRect(pane, Opaque(style.pane_rgba), style.pane_rgba[3]);
  DrawGridAndTicks(raster, axes, style, pane, text);
  DrawSeries(raster, chart, axes, style, pane);
  DrawLegend(raster, chart, style, pane, text);
  const int title_x = pane.x + (pane.width - fonts.title.TextWidth(chart.title)) / 2;
  fonts.title.Draw(raster, title_x, area.y + text.LineHeight() / 2, chart.title, style.text_rgb);
  const int label_x = pane.x + (pane.width - text.TextWidth(chart.x_label)) / 2;
  text.Draw(raster, label_x, pane.y + pane.height + text.LineHeight() + text.LineHeight() / 3,
            chart.x_label, style.text_rgb);
}

}  // namespace ahcsim
