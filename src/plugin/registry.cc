#include "plugin/registry.h"

#include <array>
#include <cmath>
#include <set>

#include "io/suggest.h"

namespace ahcsim {

bool NumericAttribute::InRange(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above_min = min_inclusive ? v >= min : v > min;
  const bool below_max = max_inclusive ? v <= max : v < max;
  return above_min && below_max;
}

std::string NumericAttribute::RangeText() const {
  return std::string(min_inclusive ? "[" : "(") + FormatNumber(min) + ", " + FormatNumber(max) +
         (max_inclusive ? "]" : ")");
}

double PluginInstance::Signal(const mjModel* m, const mjData* d, std::span<const mjtNum> state,
                              int index) const {
  std::array<double, kMaxPluginSignals> all{};
  Signals(m, d, state, all);
  return all[static_cast<std::size_t>(index)];
}

double InstanceConfig::Number(const std::string& key) const {
  auto it = numeric_.find(key);
  if (it == numeric_.end()) throw ConfigError(instance_name_ + ":" + key + ": not configured");
  return it->second;
}

const std::string& InstanceConfig::Text(const std::string& key) const {
  auto it = text_.find(key);
  if (it == text_.end()) throw ConfigError(instance_name_ + ":" + key + ": not configured");
  return it->second;
}

const NumericAttribute* PluginSpec::FindNumeric(const std::string& key) const {
  for (const auto& a : numeric_attributes)
    if (a.key == key) return &a;
  return nullptr;
}

const TextAttribute* PluginSpec::FindText(const std::string& key) const {
  for (const auto& a : text_attributes)
    if (a.key == key) return &a;
  return nullptr;
}

void PluginRegistry::Register(PluginSpec spec) {
  if (Find(spec.name)) throw ConfigError("plugin " + spec.name + " registered twice");
  if (spec.signals.size() > kMaxPluginSignals)
    throw ConfigError("plugin " + spec.name + " publishes more than " +
                      std::to_string(kMaxPluginSignals) + " signals");
  specs_.push_back(std::move(spec));
}

const PluginSpec* PluginRegistry::Find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

struct RawInstance {
  std::string plugin_name;
  std::map<std::string, std::vector<double>> numeric;
  std::map<std::string, std::string> text;
};

// Splits "instance:key"; returns false when the name has no ':' (not a plugin binding).
bool SplitBinding(const std::string& full, std::string* instance, std::string* key) {
  const auto colon = full.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == full.size()) return false;
  *instance = full.substr(0, colon);
  *key = full.substr(colon + 1);
  return true;
}

std::string ValidKeys(const PluginSpec& spec) {
  std::string keys;
  for (const auto& a : spec.numeric_attributes) keys += (keys.empty() ? "" : ", ") + a.key;
  for (const auto& a : spec.text_attributes) keys += (keys.empty() ? "" : ", ") + a.key;
  return keys;
}

std::map<std::string, RawInstance> ReadCustom(const mjModel* m) {
  std::map<std::string, RawInstance> raw;
  std::string instance, key;
  for (int i = 0; i < m->ntext; ++i) {
    const std::string name = m->names + m->name_textadr[i];
    if (!SplitBinding(name, &instance, &key)) continue;
    const std::string value = m->text_data + m->text_adr[i];
    if (key == "plugin")
      raw[instance].plugin_name = value;
    else
      raw[instance].text[key] = value;
  }
  for (int i = 0; i < m->nnumeric; ++i) {
    const std::string name = m->names + m->name_numericadr[i];
    if (!SplitBinding(name, &instance, &key)) continue;
    const mjtNum* data = m->numeric_data + m->numeric_adr[i];
    raw[instance].numeric[key].assign(data, data + m->numeric_size[i]);
  }
  return raw;
}

double ParseOverrideNumber(const std::string& instance, const std::string& key,
                           const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw PluginConfigError(instance, key, "'" + text + "' is not a number");
  }
}

// "unknown attribute of <plugin>", with a did-you-mean and the valid keys.
[[noreturn]] void UnknownAttribute(const std::string& instance, const std::string& key,
                                   const PluginSpec& spec) {
  std::vector<std::string> keys;
  for (const auto& a : spec.numeric_attributes) keys.push_back(a.key);
  for (const auto& a : spec.text_attributes) keys.push_back(a.key);
  std::string problem = "unknown attribute of " + spec.name;
  if (auto hint = Suggest(key, keys)) problem += ", did you mean " + *hint + "?";
  throw PluginConfigError(instance, key, problem + " (valid: " + ValidKeys(spec) + ")");
}

// A value given in the wrong MJCF element: <numeric> for a text attribute or the reverse.
[[noreturn]] void WrongElement(const std::string& instance, const std::string& key,
                               const char* given, const char* expected) {
  throw PluginConfigError(instance, key,
                          std::string("given as <") + given + ">, but it is a " + expected +
                              " attribute (write <" + expected + " name=\"" + instance + ":" + key +
                              "\" data=\"...\"/>)");
}

InstanceConfig Validate(const std::string& instance, const PluginSpec& spec, RawInstance raw,
                        const ConfigOverrides& overrides) {
  for (const auto& [full, value] : overrides) {
    std::string inst, key;
    if (!SplitBinding(full, &inst, &key) || inst != instance) continue;
    if (spec.FindNumeric(key)) {
      raw.numeric[key] = {ParseOverrideNumber(instance, key, value)};
      raw.text.erase(key);
    } else if (spec.FindText(key)) {
      raw.text[key] = value;
      raw.numeric.erase(key);
    } else {
      UnknownAttribute(instance, key, spec);
    }
  }
  std::map<std::string, double> numeric;
  std::map<std::string, std::string> text;
  for (const auto& [key, values] : raw.numeric) {
    const NumericAttribute* attr = spec.FindNumeric(key);
    if (!attr && spec.FindText(key)) WrongElement(instance, key, "numeric", "text");
    if (!attr) UnknownAttribute(instance, key, spec);
    if (values.size() != 1)
      throw PluginConfigError(instance, key,
                              "expects 1 value, got " + std::to_string(values.size()) +
                                  " (valid: one number in " + attr->RangeText() + ")");
    if (!std::isfinite(values[0]))
      throw PluginConfigError(
          instance, key,
          FormatNumber(values[0]) + " is not a finite number (valid: " + attr->RangeText() + ")");
    if (!attr->InRange(values[0]))
      throw PluginConfigError(instance, key,
                              FormatNumber(values[0]) + " is out of range " + attr->RangeText());
    numeric[key] = values[0];
  }
  for (const auto& [key, value] : raw.text) {
    const TextAttribute* attr = spec.FindText(key);
    if (!attr && spec.FindNumeric(key)) WrongElement(instance, key, "text", "numeric");
    if (!attr) UnknownAttribute(instance, key, spec);
    if (!attr->choices.empty()) {
      bool ok = false;
      std::string list;
      for (const auto& c : attr->choices) {
        ok = ok || c == value;
        list += (list.empty() ? "" : ", ") + c;
      }
      if (!ok) throw PluginConfigError(instance, key, "'" + value + "' is not one of: " + list);
    }
    text[key] = value;
  }
  for (const auto& attr : spec.numeric_attributes)
    if (!numeric.count(attr.key)) numeric[attr.key] = attr.default_value;
  for (const auto& attr : spec.text_attributes) {
    if (text.count(attr.key)) continue;
    if (attr.default_value.empty())
      throw PluginConfigError(instance, attr.key,
                              "required attribute of " + spec.name + " is missing");
    text[attr.key] = attr.default_value;
  }
  return InstanceConfig(instance, std::move(numeric), std::move(text));
}

}  // namespace

std::vector<BoundInstance> BindPlugins(const PluginRegistry& registry, mjModel* m,
                                       const ConfigOverrides& overrides, int reserved_userdata) {
  auto raw = ReadCustom(m);
  std::vector<BoundInstance> bound;
  int adr = reserved_userdata;
  for (auto& [instance, r] : raw) {
    if (r.plugin_name.empty())
      throw PluginConfigError(instance, "plugin",
                              "custom values name instance '" + instance +
                                  "' but no <text name=\"" + instance +
                                  ":plugin\"> binds it to a plugin");
    const PluginSpec* spec = registry.Find(r.plugin_name);
    if (!spec) {
      std::string known;
      for (const auto& s : registry.specs()) known += (known.empty() ? "" : ", ") + s.name;
      throw PluginConfigError(instance, "plugin",
                              "unknown plugin '" + r.plugin_name + "' (registered: " + known + ")");
    }
    InstanceConfig config = Validate(instance, *spec, std::move(r), overrides);
    BoundInstance b{instance, spec, adr, spec->create(m, config)};
    adr += spec->nstate;
    bound.push_back(std::move(b));
  }
  for (const auto& [full, value] : overrides) {
    std::string inst, key;
    if (!SplitBinding(full, &inst, &key))
      throw ConfigError(full + ": expected \"<instance>:<attribute>\"");
    if (!raw.count(inst))
      throw PluginConfigError(inst, key, "no plugin instance named '" + inst + "' in the model");
  }
  m->nuserdata = adr;
  return bound;
}

}  // namespace ahcsim
