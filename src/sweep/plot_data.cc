#include "sweep/plot_data.h"

#include <algorithm>
#include <numeric>

#include "sweep/results_table.h"

namespace ahcsim {

std::optional<PlotData> BuildPlotData(const Manifest& m,
                                      const std::map<std::size_t, CaseResult>& results) {
  if (!m.plot || m.cases.empty() || results.size() != m.cases.size()) return std::nullopt;
  PlotData data;
  data.title = m.plot->title.empty() ? m.name : m.plot->title;
  data.x_key = m.plot->x;
  std::vector<NumericRow> rows;
  for (const auto& c : m.cases) rows.push_back(MakeResultsRow(m, c, results.at(c.index)).numbers);
  // Cases in x order: the grid may list its values in any order.
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rows[a].at(data.x_key) < rows[b].at(data.x_key);
  });
  for (const auto& column : m.plot->y) {
    PlotLine line;
    line.column = column;
    for (const std::size_t i : order) {
      const auto it = rows[i].find(column);
      if (results.at(m.cases[i].index).status != "ok" || it == rows[i].end()) continue;
      line.x.push_back(rows[i].at(data.x_key));
      line.y.push_back(it->second);
    }
    data.lines.push_back(std::move(line));
  }
  return data;
}

}  // namespace ahcsim
