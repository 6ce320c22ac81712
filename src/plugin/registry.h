// Engine-plugin registry for MuJoCo 2.2.2, shaped like upstream's mjpPlugin (MuJoCo >= 2.3).
//
// A plugin declares its name, its configuration attributes (unit, default, valid range) and how
// many mjtNum of integrated state each instance needs. Instances are bound in MJCF through
//   <custom><text name="<instance>:plugin" data="<plugin name>"/>
//           <numeric name="<instance>:<key>" data="..."/>
//           <text name="<instance>:<key>" data="..."/></custom>
// Integrated state lives in mjData::userdata (the loader sizes nuserdata), never in C++ members,
// so mj_copyData / mj_resetData and checkpoints stay exact. A PluginRegistry is an ordinary
// object: there is no global mutable state, and each simulation owns its bound instances.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/errors.h"
#include "io/number_format.h"
#include "plugin/energy_ledger.h"

namespace ahcsim {

// One numeric attribute: value must lie in the interval (min, max) with open/closed ends.
struct NumericAttribute {
  std::string key;
  std::string unit;
  double default_value;
  double min;
  double max;
  bool min_inclusive;
  bool max_inclusive;
  std::string description;

  bool InRange(double v) const;
  std::string RangeText() const;  // e.g. "(0, 1e11]"
};

// One text attribute (object names, modes). Empty default means "required".
struct TextAttribute {
  std::string key;
  std::string default_value;
  std::vector<std::string> choices;  // empty: any text
  std::string description;
};

// The configuration of one instance after validation, by key.
class InstanceConfig {
 public:
  InstanceConfig(std::string instance_name, std::map<std::string, double> numeric,
                 std::map<std::string, std::string> text)
      : instance_name_(std::move(instance_name)),
        numeric_(std::move(numeric)),
        text_(std::move(text)) {}
  const std::string& instance_name() const { return instance_name_; }
  double Number(const std::string& key) const;
  const std::string& Text(const std::string& key) const;

 private:
  std::string instance_name_;
  std::map<std::string, double> numeric_;
  std::map<std::string, std::string> text_;
};

// A named scalar an instance publishes each step (for sensors, CSV and metrics).
struct SignalSpec {
  std::string name;  // with SI unit suffix, e.g. "P_i_Pa"
  std::string description;
};

// Most signals an instance may publish (PluginSpec::signals).
inline constexpr std::size_t kMaxPluginSignals = 32;

// The behaviour of one bound instance. Mirrors mjpPlugin's reset/compute/advance; the per-instance
// object is immutable after creation and holds only configuration and resolved model ids.
class PluginInstance {
 public:
  virtual ~PluginInstance() = default;
  // (model, config) => initial state.
  virtual void Reset(const mjModel* m, mjData* d, std::span<mjtNum> state) const = 0;
  // (qpos, qvel, state) => generalised forces added to qfrc_applied. Idempotent; reads state only.
  virtual void Compute(const mjModel* m, mjData* d, std::span<const mjtNum> state) const = 0;
  // (qpos, qvel after mj_step2, state at t) => state at t + dt. Called once per macro step.
  virtual void Advance(const mjModel* m, const mjData* d, std::span<mjtNum> state,
                       double dt_s) const = 0;
  // (qpos, qvel, state) => published signals, in the order of PluginSpec::signals.
  virtual void Signals(const mjModel* m, const mjData* d, std::span<const mjtNum> state,
                       std::span<double> out) const = 0;
  // (qpos, qvel, state) => signal `index` of PluginSpec::signals alone, for callers that need a
  // few of them every step (the sensor truth). The default evaluates all of Signals; instances
  // override it for signals they read directly (joint or state values).
  virtual double Signal(const mjModel* m, const mjData* d, std::span<const mjtNum> state,
                        int index) const;
  // Index of an input slot in the state (e.g. the valve command), or -1.
  virtual int InputIndex(const std::string& input_name) const = 0;
  // (model, data at t = 0, macro step) => why the step is too coarse for this instance, or ""
  // when it is fine. Not part of upstream's mjpPlugin; the default accepts every step.
  virtual std::string TimestepProblem(const mjModel* /*m*/, const mjData* /*d*/,
                                      double /*dt_s*/) const {
    return {};
  }
  // (qpos, qvel, state, M's factor after mj_step1) => the slope −∂F/∂v of this instance's stiff
  // velocity-dependent forces on one DOF, which the master integrates implicitly through
  // MuJoCo's Euler damping, (M + h·D) a = f (docs/hydraulics.md "Stiff elements"). The force
  // Compute adds stays the explicit F(x, v); the implicit part adds −h·D·a. Not part of
  // upstream's mjpPlugin; the default has none.
  struct ImplicitDamping {
    int dof = -1;
    double D_N_s_per_m = 0;
  };
  virtual ImplicitDamping StiffDamping(const mjModel* /*m*/, const mjData* /*d*/,
                                       std::span<const mjtNum> /*state*/) const {
    return {};
  }
  // (data at t = 0, state after Reset, the other forces on the instance's DOF) => the state that
  // holds that DOF in static balance at t = 0 (docs/crane.md "Equilibrium start"): its own forces
  // then cancel `external_N`, or come as close as its limits allow. False when the instance has no
  // such state. Not part of upstream's mjpPlugin.
  virtual bool HoldStatically(const mjModel* /*m*/, const mjData* /*d*/,
                              std::span<mjtNum> /*state*/, double /*external_N*/) const {
    return false;
  }
  // (state after the last step) => the instance's energy account since Reset, or none when it
  // keeps no account. Not part of upstream's mjpPlugin.
  virtual bool Energy(const mjModel* /*m*/, const mjData* /*d*/, std::span<const mjtNum> /*state*/,
                      EnergyLedger* /*out*/) const {
    return false;
  }
};

struct PluginSpec {
  std::string name;  // e.g. "hydraulic.cylinder"
  std::string description;
  std::vector<NumericAttribute> numeric_attributes;
  std::vector<TextAttribute> text_attributes;
  std::vector<SignalSpec> signals;
  int nstate = 0;
  std::function<std::unique_ptr<PluginInstance>(const mjModel*, const InstanceConfig&)> create;

  const NumericAttribute* FindNumeric(const std::string& key) const;
  const TextAttribute* FindText(const std::string& key) const;
};

// An instance bound to a model: where its state sits in userdata and its behaviour.
struct BoundInstance {
  std::string name;
  const PluginSpec* spec;
  int state_adr;  // offset into mjData::userdata
  std::unique_ptr<PluginInstance> impl;

  std::span<mjtNum> State(mjData* d) const { return {d->userdata + state_adr, size()}; }
  std::span<const mjtNum> State(const mjData* d) const { return {d->userdata + state_adr, size()}; }
  std::size_t size() const { return static_cast<std::size_t>(spec->nstate); }
};

class PluginRegistry {
 public:
  void Register(PluginSpec spec);
  const PluginSpec* Find(const std::string& name) const;
  const std::vector<PluginSpec>& specs() const { return specs_; }

 private:
  std::vector<PluginSpec> specs_;
};

// Overrides applied on top of MJCF <custom> values, keyed "<instance>:<key>" (from a scenario).
using ConfigOverrides = std::map<std::string, std::string>;

// Reads every "<instance>:plugin" binding from the model's <custom> section, validates each
// instance's attributes (unknown key, missing required key, out of range), creates the
// instances and assigns each a slice of userdata after `reserved_userdata` leading entries.
// Sets m->nuserdata to the total needed. Throws ConfigError naming instance and key.
std::vector<BoundInstance> BindPlugins(const PluginRegistry& registry, mjModel* m,
                                       const ConfigOverrides& overrides, int reserved_userdata);

}  // namespace ahcsim
