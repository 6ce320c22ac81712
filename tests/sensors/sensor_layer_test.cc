#include "sensors/sensor_layer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/plugins/hydraulic/control/expect_refused.h"
#include "tests/sensors/sensor_test_signals.h"

namespace ahcsim {
namespace {

using sensor_test::Fields;
using sensor_test::kDt_s;
using sensor_test::Wavy;

// Ramps with different slopes: value 20 steps ago is an exact, distinct number.
PlantTruth Ramp(std::int64_t k) {
  const double s = static_cast<double>(k);
  return {0.001 * s, 0.002 * s, 0.003 * s, 0.0005 * s, 0.5, 1e6 + 1e3 * s, 2e6 - 5e2 * s};
}

std::vector<double> Fields(const PlantTruth& t) {
  return {t.heave_m,  t.heave_rate_m_per_s,  t.heave_accel_m_per_s2,
          t.stroke_m, t.stroke_rate_m_per_s, t.P_i_Pa,
          t.P_o_Pa};
}

// (layer, truth(k), steps) => the measurement sequence from a fresh Reset.
std::vector<Measurements> MeasureSequence(const SensorLayer& layer,
                                          const std::function<PlantTruth(std::int64_t)>& truth,
                                          std::int64_t steps) {
  std::vector<double> state(static_cast<std::size_t>(layer.state_size()));
  layer.Reset(truth(0), state);
  std::vector<Measurements> out;
  out.reserve(static_cast<std::size_t>(steps));
  for (std::int64_t k = 0; k < steps; ++k) out.push_back(layer.Measure(k, truth(k), state));
  return out;
}

TEST(SensorLayer, IdealConfigPassesTruthExactly) {
  const std::vector<Measurements> m =
      MeasureSequence(SensorLayer(SensorLayerConfig{}, kDt_s), Wavy, 3000);
  for (std::int64_t k = 0; k < 3000; ++k) {
    const Measurements& mk = m[static_cast<std::size_t>(k)];
    EXPECT_EQ(mk.time_s, static_cast<double>(k) * kDt_s);
    EXPECT_EQ(Fields(mk), Fields(Wavy(k))) << "k = " << k;
  }
}

TEST(SensorLayer, TwentyMsDelayIsExactlyTwentyStepsOnARamp) {
  SensorLayerConfig config;
  config.mru.delay_s = config.stroke.delay_s = config.pressure.delay_s = 0.020;
  const std::vector<Measurements> m = MeasureSequence(SensorLayer(config, kDt_s), Ramp, 500);
  for (std::int64_t k = 0; k < 500; ++k) {
    // Before t = 20 ms the history holds the initial truth.
    const std::int64_t source = k >= 20 ? k - 20 : 0;
    EXPECT_EQ(Fields(m[static_cast<std::size_t>(k)]), Fields(Ramp(source))) << "k = " << k;
  }
}

TEST(SensorLayer, FractionalDelayInterpolatesLinearly) {
  SensorLayerConfig config;
  config.stroke.delay_s = 0.0205;  // 20.5 steps
  const std::vector<Measurements> m = MeasureSequence(SensorLayer(config, kDt_s), Ramp, 200);
  for (std::int64_t k = 21; k < 200; ++k) {
    EXPECT_NEAR(m[static_cast<std::size_t>(k)].stroke_m, 0.0005 * (static_cast<double>(k) - 20.5),
                1e-15);
  }
}

TEST(SensorLayer, HundredHzAtOneMsHoldsTenSteps) {
  SensorLayerConfig config;
  config.mru.rate_hz = config.stroke.rate_hz = config.pressure.rate_hz = 100.0;
  const std::vector<Measurements> m = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 1000);
  for (std::int64_t k = 0; k < 1000; ++k) {
    EXPECT_EQ(Fields(m[static_cast<std::size_t>(k)]), Fields(Wavy(k / 10 * 10))) << "k = " << k;
    EXPECT_EQ(m[static_cast<std::size_t>(k)].time_s, static_cast<double>(k) * kDt_s);
  }
}

TEST(SensorLayer, BiasShiftsByExactlyTheBias) {
  SensorLayerConfig config;
  config.mru.bias = 0.05;
  config.stroke.bias = -0.003;
  config.pressure.bias = 2.5e4;
  const std::vector<Measurements> m = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 500);
  for (std::int64_t k = 0; k < 500; ++k) {
    const Measurements& mk = m[static_cast<std::size_t>(k)];
    const PlantTruth t = Wavy(k);
    EXPECT_EQ(mk.heave_m, t.heave_m + 0.05);
    EXPECT_EQ(mk.stroke_m, t.stroke_m + -0.003);
    EXPECT_EQ(mk.P_i_Pa, t.P_i_Pa + 2.5e4);
    EXPECT_EQ(mk.P_o_Pa, t.P_o_Pa + 2.5e4);
    // MRU bias is the heave channel's; a measured stroke rate carries none.
    EXPECT_EQ(mk.heave_rate_m_per_s, t.heave_rate_m_per_s);
    EXPECT_EQ(mk.stroke_rate_m_per_s, t.stroke_rate_m_per_s);
  }
}

TEST(SensorLayer, QuantisationGivesMultiplesOfTheQuantum) {
  SensorLayerConfig config;
  config.mru.quantisation = 0.01;
  config.stroke.quantisation = 1e-4;
  config.pressure.quantisation = 1e4;
  config.stroke.noise_std = 1e-3;  // quantisation comes after noise
  const std::vector<Measurements> m = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 5000);
  const auto expect_multiple = [](double v, double q) {
    const double n = v / q;
    EXPECT_NEAR(n, std::round(n), 1e-6) << v << " / " << q;
  };
  for (std::int64_t k = 0; k < 5000; ++k) {
    const Measurements& mk = m[static_cast<std::size_t>(k)];
    expect_multiple(mk.heave_m, 0.01);
    expect_multiple(mk.stroke_m, 1e-4);
    expect_multiple(mk.P_i_Pa, 1e4);
    expect_multiple(mk.P_o_Pa, 1e4);
    // Round to nearest: never more than half a quantum from the (noise-free) truth.
    EXPECT_LE(std::fabs(mk.heave_m - Wavy(k).heave_m), 0.005 + 1e-12);
  }
}

TEST(SensorLayer, NoiseHasTheConfiguredSigmaAndZeroMean) {
  // σ of the sample standard deviation over N = 1e5 is σ/√(2N) = 0.22%, so 2% is ~9 standard
  // errors; the mean's standard error is σ/√N, bounded at 5 of them.
  constexpr std::int64_t kN = 100000;
  SensorLayerConfig config;
  config.mru.noise_std = 0.02;
  config.mru_rate_noise_std_m_per_s = 0.01;
  config.mru_accel_noise_std_m_per_s2 = 0.05;
  config.stroke.noise_std = 1e-3;
  config.pressure.noise_std = 5e4;
  config.seed = 42;
  const std::vector<Measurements> m = MeasureSequence(SensorLayer(config, kDt_s), Wavy, kN);
  const double sigma[7] = {0.02, 0.01, 0.05, 1e-3, 0.0, 5e4, 5e4};
  double sum[7] = {}, sum2[7] = {}, cross_pressure = 0.0;
  for (std::int64_t k = 0; k < kN; ++k) {
    const std::vector<double> e_meas = Fields(m[static_cast<std::size_t>(k)]);
    const std::vector<double> e_true = Fields(Wavy(k));
    for (int c = 0; c < 7; ++c) {
      const double e = e_meas[c] - e_true[c];
      sum[c] += e;
      sum2[c] += e * e;
    }
    cross_pressure += (e_meas[5] - e_true[5]) * (e_meas[6] - e_true[6]);
  }
  const char* names[7] = {"heave",       "heave_rate", "heave_accel", "stroke",
                          "stroke_rate", "P_i",        "P_o"};
  for (int c = 0; c < 7; ++c) {
    const double mean = sum[c] / kN;
    const double sd = std::sqrt(sum2[c] / kN - mean * mean);
    if (sigma[c] == 0.0) {
      EXPECT_EQ(sd, 0.0) << names[c];
      continue;
    }
    std::printf("noise %-11s sigma ratio %.4f, mean/sigma %+.4f\n", names[c], sd / sigma[c],
                mean / sigma[c]);
    EXPECT_NEAR(sd / sigma[c], 1.0, 0.02) << names[c];
    EXPECT_LT(std::fabs(mean), 5.0 * sigma[c] / std::sqrt(static_cast<double>(kN))) << names[c];
  }
  // The two transducers' noises are independent (standard error of ρ is 1/√N = 0.003).
  const double rho = cross_pressure / kN / (5e4 * 5e4);
  std::printf("noise P_i/P_o correlation %+.4f\n", rho);
  EXPECT_LT(std::fabs(rho), 0.02);
}

TEST(SensorLayer, SameSeedSameSequenceDifferentSeedDifferent) {
  SensorLayerConfig config;
  config.mru.noise_std = 0.02;
  config.stroke.noise_std = 1e-3;
  config.pressure.noise_std = 5e4;
  config.seed = 1;
  const std::vector<Measurements> a = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 2000);
  const std::vector<Measurements> b = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 2000);
  config.seed = 2;
  const std::vector<Measurements> c = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 2000);
  int differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(Fields(a[k]), Fields(b[k]));
    differing += a[k].heave_m != c[k].heave_m && a[k].stroke_m != c[k].stroke_m &&
                 a[k].P_i_Pa != c[k].P_i_Pa;
  }
  EXPECT_EQ(differing, 2000);
}

TEST(SensorLayer, CopiedStateContinuesIdentically) {
  SensorLayerConfig config;
  config.mru = {200.0, 0.0123, 0.02, 0.01, 0.001};
  config.mru_rate_noise_std_m_per_s = 0.01;
  config.stroke = {500.0, 0.0047, 1e-3, 0.0, 1e-4};
  config.stroke_rate_source = StrokeRateSource::kDifferentiated;
  config.pressure = {1000.0, 0.002, 5e4, 1e3, 1e3};
  config.seed = 9;
  sensor_test::ExpectCopiedStateContinuesIdentically(SensorLayer(config, kDt_s), 777, 2000);
}

TEST(SensorLayer, MeasuredStrokeRateGetsTheStrokeDelayOnly) {
  SensorLayerConfig config;
  config.stroke = {0.0, 0.005, 1e-3, 0.01, 1e-4};
  const std::vector<Measurements> m = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 500);
  for (std::int64_t k = 5; k < 500; ++k) {
    EXPECT_EQ(m[static_cast<std::size_t>(k)].stroke_rate_m_per_s, Wavy(k - 5).stroke_rate_m_per_s);
  }
}

TEST(SensorLayer, DifferentiatedStrokeRateIsBackwardDifference) {
  SensorLayerConfig config;
  config.stroke.rate_hz = 100.0;
  config.stroke.bias = 0.2;  // cancels in the difference, also at the first sample
  config.stroke_rate_source = StrokeRateSource::kDifferentiated;
  const SensorLayer layer(config, kDt_s);
  const std::vector<Measurements> ramp =
      MeasureSequence(layer, Ramp, 1000);       // stroke slope 0.5 m/s
  EXPECT_EQ(ramp[0].stroke_rate_m_per_s, 0.0);  // history before t = 0 is the initial truth
  for (std::size_t k = 10; k < ramp.size(); ++k) {
    EXPECT_NEAR(ramp[k].stroke_rate_m_per_s, 0.5, 1e-9) << "k = " << k;
  }
  // White noise σ on the stroke gives rate noise √2·σ/T with T = 10 ms.
  config.stroke.bias = 0.0;
  config.stroke.noise_std = 1e-4;
  config.seed = 3;
  const std::vector<Measurements> noisy = MeasureSequence(SensorLayer(config, kDt_s), Wavy, 200000);
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t k = 10; k < noisy.size(); k += 10, ++n) {
    const double truth_rate = (Wavy(static_cast<std::int64_t>(k)).stroke_m -
                               Wavy(static_cast<std::int64_t>(k) - 10).stroke_m) /
                              0.01;
    const double e = noisy[k].stroke_rate_m_per_s - truth_rate;
    sum2 += e * e;
  }
  const double ratio = std::sqrt(sum2 / n) / (std::sqrt(2.0) * 1e-4 / 0.01);
  std::printf("differentiated stroke-rate noise / (sqrt2 sigma/T) = %.4f over %d samples\n", ratio,
              n);
  EXPECT_NEAR(ratio, 1.0, 0.05);  // 20k samples: standard error 0.5%
}

void ExpectRefused(const SensorLayerConfig& config, const std::string& field) {
  ExpectRefusedNaming([&] { SensorLayer layer(config, kDt_s); }, field);
}

TEST(SensorLayer, RefusesBadConfigNamingTheField) {
  SensorLayerConfig c;
  c.stroke.noise_std = -1e-3;
  ExpectRefused(c, "sensors.stroke.noise_std");
  c = {};
  c.mru.rate_hz = 2000.0;  // above the 1 kHz step rate
  ExpectRefused(c, "sensors.mru.rate_hz");
  c = {};
  c.pressure.rate_hz = 300.0;  // 3.33 steps per sample
  ExpectRefused(c, "sensors.pressure.rate_hz");
  c = {};
  c.mru.delay_s = -0.01;
  ExpectRefused(c, "sensors.mru.delay_s");
  c = {};
  c.pressure.quantisation = -1.0;
  ExpectRefused(c, "sensors.pressure.quantisation");
  c = {};
  c.mru_accel_noise_std_m_per_s2 = NAN;
  ExpectRefused(c, "sensors.mru.accel_noise_std");
  // 250 Hz at 1 ms is 4 steps: accepted.
  c = {};
  c.mru.rate_hz = 250.0;
  EXPECT_NO_THROW(SensorLayer(c, kDt_s));
  EXPECT_THROW(SensorLayer(SensorLayerConfig{}, 0.0), std::invalid_argument);
}

TEST(SensorLayer, RefusesOutOfOrderStepsAndWrongSpan) {
  const SensorLayer layer(SensorLayerConfig{}, kDt_s);
  std::vector<double> state(static_cast<std::size_t>(layer.state_size()));
  layer.Reset(Wavy(0), state);
  layer.Measure(0, Wavy(0), state);
  EXPECT_THROW(layer.Measure(2, Wavy(2), state), std::logic_error);
  std::vector<double> small(state.size() - 1);
  EXPECT_THROW(layer.Reset(Wavy(0), small), std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

namespace ahcsim {
namespace {

TEST(SensorLayer, LoadCellSamplesDelaysAndAddsItsOwnNoise) {
  // 100 Hz, 10 ms delay, σ = 500 N on a tension ramp 4e5 + 100·k N: each sample is the ramp 10
  // steps earlier plus noise, held for 10 steps; the noise is the load cell's own (channel 13),
  // so the other channels stay ideal, and its sample standard deviation is σ within 10 % (2000
  // samples: the estimate's own spread is 1.6 %).
  SensorLayerConfig config;
  config.load_cell.rate_hz = 100;
  config.load_cell.delay_s = 0.010;
  config.load_cell.noise_std = 500;
  const SensorLayer layer(config, kDt_s);
  auto truth = [](std::int64_t k) {
    PlantTruth t = Ramp(k);
    t.line_tension_N = 4e5 + 100.0 * static_cast<double>(k);
    return t;
  };
  const std::vector<Measurements> m = MeasureSequence(layer, truth, 20000);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::int64_t k = 0; k < 20000; ++k) {
    const Measurements& mk = m[static_cast<std::size_t>(k)];
    EXPECT_EQ(Fields(mk), Fields(Ramp(k))) << "k = " << k;
    const std::int64_t sample = (k / 10) * 10;
    const std::int64_t source = sample >= 10 ? sample - 10 : 0;
    const double e = mk.line_tension_N - truth(source).line_tension_N;
    if (k % 10 == 0) {
      sum += e;
      sum2 += e * e;
      ++n;
    } else {
      EXPECT_EQ(mk.line_tension_N, m[static_cast<std::size_t>(k - 1)].line_tension_N);
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 500.0, 50.0);
  EXPECT_NEAR(mean, 0.0, 50.0);
}

}  // namespace
}  // namespace ahcsim
