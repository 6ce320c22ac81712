#include "plugins/hydraulic/control/open_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ahcsim {

namespace {

class OpenLoop final : public Controller {
 public:
  explicit OpenLoop(OpenLoopConfig c) : c_(std::move(c)) {}
  std::string name() const override { return "open_loop"; }
  int state_size() const override { return 0; }
  void Reset(const Measurements&, std::span<double>) const override {}
  // (t) => x_v(t); uses only the controller clock.
  double Command(const Measurements& meas, std::span<double>, double) const override {
    const double t = meas.time_s;
    switch (c_.mode) {
      case OpenLoopMode::kConstant:
        return std::clamp(c_.value, -1.0, 1.0);
      case OpenLoopMode::kSine:
        if (t < c_.start_s || t >= c_.stop_s) return 0.0;
        return std::clamp(c_.amplitude * std::sin(2.0 * M_PI * c_.frequency_Hz * t + c_.phase_rad),
                          -1.0, 1.0);
      case OpenLoopMode::kTable:
        return std::clamp(Interpolate(t), -1.0, 1.0);
    }
    return 0.0;
  }

 private:
  double Interpolate(double t) const {
    const auto& tab = c_.table;
    if (t <= tab.front().first) return tab.front().second;
    if (t >= tab.back().first) return tab.back().second;
    const auto hi = std::upper_bound(tab.begin(), tab.end(), t,
                                     [](double v, const auto& row) { return v < row.first; });
    const auto lo = hi - 1;
    const double w = (t - lo->first) / (hi->first - lo->first);
    return lo->second + w * (hi->second - lo->second);
  }
  OpenLoopConfig c_;
};

class Passive final : public Controller {
 public:
  std::string name() const override { return "passive"; }
  int state_size() const override { return 0; }
  void Reset(const Measurements&, std::span<double>) const override {}
  double Command(const Measurements&, std::span<double>, double) const override { return 0.0; }
};

}  // namespace

std::unique_ptr<Controller> MakeOpenLoop(const OpenLoopConfig& c) {
  if (c.mode == OpenLoopMode::kTable) {
    if (c.table.empty()) throw std::invalid_argument("table: needs at least one (t, x_v) row");
    for (std::size_t i = 1; i < c.table.size(); ++i)
      if (!(c.table[i].first > c.table[i - 1].first))
        throw std::invalid_argument("table: times must increase strictly (row " +
                                    std::to_string(i + 1) + ")");
  }
  if (c.mode == OpenLoopMode::kSine && c.frequency_Hz < 0)
    throw std::invalid_argument("frequency_Hz: must be >= 0");
  return std::make_unique<OpenLoop>(c);
}

std::unique_ptr<Controller> MakePassive() {
  return std::make_unique<Passive>();
}

const ParamTable<OpenLoopConfig>& OpenLoopParams() {
  using C = OpenLoopConfig;
  static const ParamTable<C> table(
      "OpenLoopConfig",
      {
          Choice("mode", &C::mode,
                 {{"constant", OpenLoopMode::kConstant},
                  {"sine", OpenLoopMode::kSine},
                  {"table", OpenLoopMode::kTable}},
                 "open-loop command shape"),
          Number("value", "1", &C::value, Closed(-1, 1), "constant spool command"),
          Number("amplitude", "1", &C::amplitude, Closed(0, 1), "sine amplitude"),
          Number("frequency_Hz", "Hz", &C::frequency_Hz, Closed(0, 1e3), "sine frequency"),
          Number("phase_rad", "rad", &C::phase_rad, Closed(-1e3, 1e3), "sine phase"),
          Number("start_s", "s", &C::start_s, Closed(0, 1e6), "sine starts"),
          Number("stop_s", "s", &C::stop_s, Closed(0, 1e9), "sine stops (then 0)"),
          Rows("table", &C::table, "rows [t_s, x_v], linear in between"),
      });
  return table;
}

}  // namespace ahcsim
