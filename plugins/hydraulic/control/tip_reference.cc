#include "plugins/hydraulic/control/tip_reference.h"

#include <cmath>

namespace ahcsim {

Measurements ToTipFrame(const Measurements& m, const TipGeometry& g) {
  const auto& r = g.tip_from_mru_m;
  const double sphi = std::sin(m.roll_rad), cphi = std::cos(m.roll_rad);
  const double sth = std::sin(m.pitch_rad), cth = std::cos(m.pitch_rad);
  Measurements out = m;
  out.heave_m = m.heave_m + (-sth * cphi * r[0] + sphi * r[1] + cphi * cth * r[2]) - r[2];
  out.heave_rate_m_per_s =
      m.heave_rate_m_per_s + r[1] * m.roll_rate_rad_per_s - r[0] * m.pitch_rate_rad_per_s;
  out.heave_accel_m_per_s2 =
      m.heave_accel_m_per_s2 + r[1] * m.roll_accel_rad_per_s2 - r[0] * m.pitch_accel_rad_per_s2;
  return out;
}

namespace {

class TipReferenced final : public Controller {
 public:
  TipReferenced(std::shared_ptr<const Controller> inner, TipGeometry g)
      : inner_(std::move(inner)), geometry_(g) {}
  std::string name() const override { return inner_->name(); }
  int state_size() const override { return inner_->state_size(); }
  void Reset(const Measurements& first, std::span<double> state) const override {
    inner_->Reset(ToTipFrame(first, geometry_), state);
  }
  double Command(const Measurements& meas, std::span<double> state, double dt_s) const override {
    return inner_->Command(ToTipFrame(meas, geometry_), state, dt_s);
  }
  std::span<const char* const> DiagnosticNames() const override {
    return inner_->DiagnosticNames();
  }
  void Diagnostics(std::span<const double> state, std::span<double> out) const override {
    inner_->Diagnostics(state, out);
  }
  void Events(std::span<const double> state, std::vector<ControllerEvent>* out) const override {
    inner_->Events(state, out);
  }
  bool BlockingValveClosed(std::span<const double> state) const override {
    return inner_->BlockingValveClosed(state);
  }

 private:
  std::shared_ptr<const Controller> inner_;
  TipGeometry geometry_;
};

}  // namespace

std::unique_ptr<Controller> MakeTipReferenced(std::shared_ptr<const Controller> inner,
                                              const TipGeometry& geometry) {
  return std::make_unique<TipReferenced>(std::move(inner), geometry);
}

}  // namespace ahcsim
