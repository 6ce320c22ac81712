#include "sweep/sweep_file.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <system_error>

#include "io/number_format.h"
#include "sweep/case_id.h"
#include "sweep/operability.h"
#include "sweep/results_table.h"
#include "sweep/sweep_text.h"

namespace ahcsim {

namespace {

constexpr std::size_t kMaxCases = 1000000;
const std::vector<std::string> kTopKeys = {"base",  "name",        "timeseries", "set",   "grid",
                                           "cases", "operability", "plot",       "sample"};
const std::vector<std::string> kSampleKeys = {"count", "method", "seed",   "pool",
                                              "cdf",   "keys",   "factors"};
const std::vector<std::string> kDistributions = {"uniform", "normal", "lognormal", "truncated",
                                                 "choice"};
const std::vector<std::string> kDefaultCdf = {"max_tracking_error_m",
                                              "compensation_efficiency_rms"};
constexpr std::size_t kMaxSamples = 100000;
const std::vector<std::string> kOperabilityKeys = {"criteria", "combine", "scatter"};
const std::vector<std::string> kPlotKeys = {"x", "y", "title"};
// One colour per line (app/sweep_plot.cc).
constexpr std::size_t kMaxPlotLines = 6;

struct Leaf {
  std::string key;  // dotted, relative to the table it came from
  const toml::node* node;
};

[[noreturn]] void Fail(const std::string& file, const std::string& key,
                       const std::string& problem) {
  std::string text = file + ": " + key + ": " + problem;
  std::replace(text.begin(), text.end(), '\n', ' ');
  throw ScenarioError(text);
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string Hint(const std::string& given, const std::vector<std::string>& candidates) {
  const auto s = SuggestKey(given, candidates);
  return s ? " (did you mean " + *s + "?)" : "";
}

// Leaves of a table in file order; a non-empty sub-table is descended into unless
// `is_leaf_table` says it is one leaf.
template <class IsLeafTable>
std::vector<Leaf> LeavesWhere(const toml::table& table, IsLeafTable is_leaf_table) {
  std::vector<Leaf> out;
  const auto walk = [&out, &is_leaf_table](const auto& self, const toml::table& t,
                                           const std::string& prefix) -> void {
    for (const auto& [k, v] : t) {
      const std::string key =
          prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      const toml::table* sub = v.as_table();
      if (sub && !sub->empty() && !is_leaf_table(*sub))
        self(self, *sub, key);
      else
        out.push_back({key, &v});
    }
  };
  walk(walk, table, "");
  std::stable_sort(out.begin(), out.end(), [](const Leaf& a, const Leaf& b) {
    const auto& pa = a.node->source().begin;
    const auto& pb = b.node->source().begin;
    return std::pair(pa.line, pa.column) < std::pair(pb.line, pb.column);
  });
  return out;
}

std::vector<Leaf> Leaves(const toml::table& table) {
  return LeavesWhere(table, [](const toml::table&) { return false; });
}

// The node as a TOML value; empty for dates and times, which no scenario key takes.
std::string TomlText(const toml::node& n) {
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return ShortestNumber(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = n.as_string()) return TomlQuoted(s->get());
  if (const auto* a = n.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string item = TomlText((*a)[i]);
      if (item.empty()) return {};
      text += (i ? ", " : "") + item;
    }
    return text + "]";
  }
  if (const auto* t = n.as_table()) {
    std::string text = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      const std::string item = TomlText(v);
      if (item.empty()) return {};
      text += (first ? "" : ", ") + TomlQuoted(k.str()) + " = " + item;
      first = false;
    }
    return text + "}";
  }
  return {};
}

// "a.b.c" => "\"a\".\"b\".\"c\"", so any segment text survives as one TOML key.
std::string QuotedDotted(const std::string& key) {
  std::string out;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    out += TomlQuoted(key.substr(start, dot - start));
    if (dot == std::string::npos) return out;
    out += ".";
    start = dot + 1;
  }
}

class Loader {
 public:
  Loader(std::string file, const ScenarioSchema& schema) : file_(std::move(file)), schema_(schema) {
    for (const auto& spec : schema.keys()) all_keys_.push_back(spec.key);
  }

  // Checks `node` as the value of scenario key `key`; `where` names it in the sweep file.
  SweepParameter Parameter(const std::string& key, const std::string& where,
                           const toml::node& node) {
    const KeySpec* spec = schema_.Find(key);
    if (!spec) Fail(file_, where, "unknown scenario key" + Hint(key, all_keys_));
    const std::string toml = TomlText(node);
    if (toml.empty()) Fail(file_, where, "dates and times are not scenario values");
    // The scenario loader's own checks and messages, with the key named as in this file.
    KeySpec located = *spec;
    located.key = where;
    ScenarioSchema one;
    one.Add(located);
    ParseScenario(QuotedDotted(where) + " = " + toml + "\n", file_, one, {});
    const auto* s = node.as_string();
    return {key, s ? s->get() : toml, toml};
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  const ScenarioSchema& schema_;
  std::vector<std::string> all_keys_;
};

std::string ResolvePath(const std::string& source, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  const std::filesystem::path dir = std::filesystem::path(source).parent_path();
  return (dir / p).lexically_normal().string();
}

const toml::table& TableOrFail(const std::string& file, const toml::node& node,
                               const std::string& key, const std::string& what) {
  const toml::table* t = node.as_table();
  if (!t) Fail(file, key, "expected a table of " + what);
  return *t;
}

std::vector<std::string> StringList(const std::string& file, const toml::node& node,
                                    const std::string& key, const std::string& what) {
  const toml::array* a = node.as_array();
  if (!a) Fail(file, key, "expected an array of strings (" + what + ")");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* s = (*a)[i].as_string();
    if (!s) Fail(file, key + "[" + std::to_string(i) + "]", "expected a string (" + what + ")");
    out.push_back(s->get());
  }
  return out;
}

bool IsNumber(const std::string& text) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size() &&
         std::isfinite(v);
}

// [plot]: x the sweep's only parameter key, with numeric values; y results.csv columns.
PlotSpec ParsePlot(const std::string& file, const toml::node& node, const SweepDefinition& sweep) {
  const toml::table& t = TableOrFail(file, node, "plot", "x, y and title");
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(kPlotKeys.begin(), kPlotKeys.end(), key) == kPlotKeys.end())
      Fail(file, "plot." + key,
           "unknown key" + Hint(key, kPlotKeys) + " (valid: " + JoinNames(kPlotKeys) + ")");
  }
  PlotSpec spec;
  const toml::node* x = t.get("x");
  if (!x)
    Fail(file, "plot.x", "missing: the grid or case key along x, e.g. x = \"sea.heading_deg\"");
  if (!x->is_string()) Fail(file, "plot.x", "expected a string: a grid or case key");
  spec.x = x->as_string()->get();
  const auto& keys = sweep.parameter_keys;
  if (std::find(keys.begin(), keys.end(), spec.x) == keys.end())
    Fail(file, "plot.x",
         "\"" + spec.x + "\" is not a grid or case key" + Hint(spec.x, keys) +
             " (valid: " + JoinNames(keys) + ")");
  if (keys.size() != 1)
    Fail(file, "plot.x",
         "a plot needs a one-dimensional sweep, but this one varies " + JoinNames(keys));
  for (const SweepCase& c : sweep.cases) {
    if (c.params.empty())
      Fail(file, "plot.x", "case " + std::to_string(c.index) + " does not set \"" + spec.x + "\"");
    if (!IsNumber(c.params.front().text))
      Fail(file, "plot.x",
           "\"" + spec.x + "\" = " + c.params.front().toml + " is not a number (x needs numbers)");
  }
  const toml::node* y = t.get("y");
  if (!y)
    Fail(file, "plot.y",
         "missing: an array of results.csv columns, e.g. [\"tip_heave_significant_m\"]");
  spec.y = StringList(file, *y, "plot.y", "results.csv columns");
  if (spec.y.empty() || spec.y.size() > kMaxPlotLines)
    Fail(file, "plot.y",
         "expected 1 to " + std::to_string(kMaxPlotLines) + " columns, got " +
             std::to_string(spec.y.size()));
  const std::vector<std::string> columns = CriterionColumns({});
  for (std::size_t i = 0; i < spec.y.size(); ++i) {
    const std::string where = "plot.y[" + std::to_string(i) + "]";
    if (std::find(columns.begin(), columns.end(), spec.y[i]) == columns.end())
      Fail(file, where, UnknownColumnProblem(spec.y[i], columns));
    if (std::find(spec.y.begin(), spec.y.begin() + static_cast<long>(i), spec.y[i]) !=
        spec.y.begin() + static_cast<long>(i))
      Fail(file, where, "\"" + spec.y[i] + "\" given twice");
  }
  if (const toml::node* title = t.get("title")) {
    const auto* text = title->as_string();
    // MuJoCo's chart fonts are ASCII only.
    if (!text || !std::all_of(text->get().begin(), text->get().end(),
                              [](char c) { return c >= ' ' && c <= '~'; }))
      Fail(file, "plot.title", "expected a string of printable ASCII characters");
    spec.title = text->get();
  }
  return spec;
}

// One sampled dimension: a distribution and the scenario keys it sets (one under
// [sample.keys]; under [sample.factors] each listed key's base value times the draw).
struct SampledDimension {
  std::string where;
  Distribution dist;
  std::vector<const toml::node*> choices;  // choice: the values
  std::vector<std::string> keys;
  std::vector<double> base;  // factors: the base value of each key; empty for keys
};

// Leaves of [sample.keys] / [sample.factors]: a table holding "dist" is one leaf.
std::vector<Leaf> DistributionLeaves(const toml::table& table) {
  return LeavesWhere(table, [](const toml::table& t) { return t.contains("dist"); });
}

double NumberField(const std::string& file, const std::string& where, const toml::table& t,
                   const std::string& name) {
  const toml::node* n = t.get(name);
  if (!n) Fail(file, where + "." + name, "missing (a number)");
  double v = 0;
  if (const auto* i = n->as_integer())
    v = static_cast<double>(i->get());
  else if (const auto* f = n->as_floating_point())
    v = f->get();
  else
    Fail(file, where + "." + name, "expected a number");
  if (!std::isfinite(v)) Fail(file, where + "." + name, "expected a finite number");
  return v;
}

Distribution ParseDistribution(const std::string& file, const std::string& where,
                               const toml::table& t, bool factor,
                               std::vector<const toml::node*>* choices) {
  const toml::node* dist = t.get("dist");
  if (!dist || !dist->is_string())
    Fail(file, where + ".dist",
         "missing: a string, one of " + JoinNames(kDistributions) +
             " (e.g. { dist = \"uniform\", min = 0.9, max = 1.1 })");
  const std::string name = dist->as_string()->get();
  std::vector<std::string> fields;
  Distribution d;
  if (name == "uniform") {
    d.kind = DistributionKind::kUniform;
    fields = {"min", "max"};
  } else if (name == "normal") {
    d.kind = DistributionKind::kNormal;
    fields = {"mean", "sd"};
  } else if (name == "lognormal") {
    d.kind = DistributionKind::kLognormal;
    fields = {"median", "sigma"};
  } else if (name == "truncated") {
    d.kind = DistributionKind::kTruncatedNormal;
    fields = {"mean", "sd", "min", "max"};
  } else if (name == "choice") {
    d.kind = DistributionKind::kChoice;
    fields = {"values"};
  } else {
    Fail(file, where + ".dist",
         "unknown distribution \"" + name + "\"" + Hint(name, kDistributions) +
             " (valid: " + JoinNames(kDistributions) + ")");
  }
  std::vector<std::string> allowed = fields;
  allowed.push_back("dist");
  if (factor) allowed.push_back("keys");
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      Fail(file, where + "." + key,
           "unknown field for dist = \"" + name + "\"" + Hint(key, allowed) +
               " (valid: " + JoinNames(allowed) + ")");
  }
  if (d.kind == DistributionKind::kChoice) {
    const toml::array* values = t.get("values") ? t.get("values")->as_array() : nullptr;
    if (!values || values->empty())
      Fail(file, where + ".values", "expected a non-empty array of values");
    for (const auto& v : *values) choices->push_back(&v);
    d.choices = values->size();
    return d;
  }
  const auto get = [&](const std::string& f) { return NumberField(file, where, t, f); };
  if (d.kind == DistributionKind::kUniform || d.kind == DistributionKind::kTruncatedNormal) {
    d.min = get("min");
    d.max = get("max");
    if (!(d.min < d.max)) Fail(file, where + ".max", "must be greater than min");
  }
  if (d.kind == DistributionKind::kNormal || d.kind == DistributionKind::kTruncatedNormal) {
    d.mean = get("mean");
    d.sd = get("sd");
    if (!(d.sd > 0)) Fail(file, where + ".sd", "must be positive");
  }
  if (d.kind == DistributionKind::kLognormal) {
    d.median = get("median");
    d.sigma = get("sigma");
    if (!(d.median > 0)) Fail(file, where + ".median", "must be positive");
    if (!(d.sigma > 0)) Fail(file, where + ".sigma", "must be positive");
  }
  return d;
}

bool FileSafeName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

struct SampleDesign {
  SampleSpec spec;
  std::vector<std::vector<SweepParameter>> params;  // per sample, in spec.keys order
};

std::vector<SampledDimension> SampledDimensions(const std::string& file, const toml::table& t,
                                                const std::string& section, bool factor) {
  std::vector<SampledDimension> out;
  const toml::node* node = t.get(section);
  if (!node) return out;
  const toml::table& table =
      TableOrFail(file, *node, "sample." + section, "distributions, e.g. { dist = \"uniform\" }");
  for (const Leaf& leaf : DistributionLeaves(table)) {
    SampledDimension dim;
    dim.where = "sample." + section + "." + leaf.key;
    const toml::table* entry = leaf.node->as_table();
    if (!entry)
      Fail(file, dim.where,
           "expected a distribution table, e.g. { dist = \"uniform\", min = 0.9, max = 1.1 }");
    dim.dist = ParseDistribution(file, dim.where, *entry, factor, &dim.choices);
    if (factor) {
      const toml::node* keys = entry->get("keys");
      if (!keys)
        Fail(file, dim.where + ".keys", "missing: the scenario keys the factor multiplies");
      dim.keys = StringList(file, *keys, dim.where + ".keys", "scenario keys");
      if (dim.keys.empty()) Fail(file, dim.where + ".keys", "expected at least one key");
      if (dim.dist.kind == DistributionKind::kChoice)
        for (const toml::node* c : dim.choices)
          if (!c->is_number()) Fail(file, dim.where + ".values", "a factor takes numbers only");
    } else {
      dim.keys = {leaf.key};
    }
    out.push_back(std::move(dim));
  }
  return out;
}

// [sample]'s count, seed, method, pool and cdf (the keys and factors are read apart).
SampleSpec ParseSampleSpec(const std::string& file, const toml::table& t,
                           const SweepDefinition& sweep) {
  SampleSpec spec;
  const toml::node* count = t.get("count");
  if (!count || !count->is_integer() || count->as_integer()->get() < 1 ||
      count->as_integer()->get() > static_cast<std::int64_t>(kMaxSamples))
    Fail(file, "sample.count",
         "expected an integer in [1, " + std::to_string(kMaxSamples) + "] (the number of samples)");
  spec.count = static_cast<std::size_t>(count->as_integer()->get());
  const toml::node* seed = t.get("seed");
  if (!seed || !seed->is_integer() || seed->as_integer()->get() < 0)
    Fail(file, "sample.seed", "expected a non-negative integer (the design's own seed)");
  spec.seed = static_cast<std::uint64_t>(seed->as_integer()->get());
  if (const toml::node* method = t.get("method")) {
    const std::string text = method->is_string() ? method->as_string()->get() : "";
    if (text == "lhs")
      spec.method = SampleMethod::kLatinHypercube;
    else if (text == "random")
      spec.method = SampleMethod::kRandom;
    else
      Fail(file, "sample.method", "expected \"lhs\" (Latin hypercube) or \"random\"");
  }
  if (const toml::node* pool = t.get("pool")) {
    spec.pool = StringList(file, *pool, "sample.pool", "grid or case keys");
    for (std::size_t i = 0; i < spec.pool.size(); ++i)
      if (std::find(sweep.parameter_keys.begin(), sweep.parameter_keys.end(), spec.pool[i]) ==
          sweep.parameter_keys.end())
        Fail(file, "sample.pool[" + std::to_string(i) + "]",
             "\"" + spec.pool[i] + "\" is not a grid or case key" +
                 Hint(spec.pool[i], sweep.parameter_keys) +
                 " (valid: " + JoinNames(sweep.parameter_keys) + ")");
  }
  spec.cdf = kDefaultCdf;
  if (const toml::node* cdf = t.get("cdf")) {
    spec.cdf = StringList(file, *cdf, "sample.cdf", "results.csv columns");
    const std::vector<std::string> columns = CriterionColumns({});
    for (std::size_t i = 0; i < spec.cdf.size(); ++i)
      if (std::find(columns.begin(), columns.end(), spec.cdf[i]) == columns.end())
        Fail(file, "sample.cdf[" + std::to_string(i) + "]",
             UnknownColumnProblem(spec.cdf[i], columns));
  }
  return spec;
}

// Each factor's base values: the value each key has in the base scenario with [set] applied;
// the factor's value replaces the [set] one in every case, so it is dropped from [set].
void ReadFactorBases(const std::string& file, const ScenarioSchema& schema, SweepDefinition& sweep,
                     std::vector<SampledDimension>& factors) {
  const Scenario base = LoadScenario(sweep.base_file, schema, sweep.set_overrides);
  for (SampledDimension& f : factors)
    for (std::size_t i = 0; i < f.keys.size(); ++i) {
      const std::string where = f.where + ".keys[" + std::to_string(i) + "]";
      const KeySpec* key = schema.Find(f.keys[i]);
      if (!key) Fail(file, where, "unknown scenario key \"" + f.keys[i] + "\"");
      if (!base.Has(f.keys[i]))
        Fail(file, where,
             f.keys[i] + " has no value to scale in the base scenario; give it in [set]");
      try {
        f.base.push_back(base.Number(f.keys[i]));
      } catch (const std::exception&) {
        Fail(file, where, f.keys[i] + " is not a number");
      }
    }
  for (const SampledDimension& f : factors)
    for (const std::string& key : f.keys)
      sweep.set_overrides.erase(
          std::remove_if(sweep.set_overrides.begin(), sweep.set_overrides.end(),
                         [&](const std::string& o) { return o.rfind(key + "=", 0) == 0; }),
          sweep.set_overrides.end());
}

// Every sampled key once, a scenario key, and neither in [set] (unless a factor scales it) nor a
// grid or case key: spec.keys in the dimensions' order.
void CheckSampledKeys(const std::string& file, const std::vector<SampledDimension>& dims,
                      const ScenarioSchema& schema, const SweepDefinition& sweep,
                      const std::set<std::string>& set_keys, SampleSpec& spec) {
  if (dims.empty())
    Fail(file, "sample", "no sampled parameters: give [sample.keys] or [sample.factors]");
  for (const SampledDimension& d : dims)
    for (const std::string& key : d.keys) {
      if (!schema.Find(key)) Fail(file, d.where, "unknown scenario key" + Hint(key, {}));
      if (d.base.empty() && set_keys.count(key))  // a factor may scale a [set] value
        Fail(file, d.where, key + " is also given in [set]");
      if (std::find(sweep.parameter_keys.begin(), sweep.parameter_keys.end(), key) !=
          sweep.parameter_keys.end())
        Fail(file, d.where, key + " is also a grid or case key");
      if (std::find(spec.keys.begin(), spec.keys.end(), key) != spec.keys.end())
        Fail(file, d.where, key + " is sampled twice");
      spec.keys.push_back(key);
    }
}

// The parameters of every sample: dimension d's unit sample mapped through its distribution, a
// factor's times each key's base value; the scenario loader's checks, with the sample number.
std::vector<std::vector<SweepParameter>> SampleParameters(const SampleSpec& spec,
                                                          const std::vector<SampledDimension>& dims,
                                                          Loader& loader) {
  const std::vector<std::vector<double>> u =
      UnitSamples(spec.method, spec.count, dims.size(), spec.seed);
  std::vector<std::vector<SweepParameter>> params(spec.count);
  for (std::size_t s = 0; s < spec.count; ++s)
    for (std::size_t j = 0; j < dims.size(); ++j) {
      const SampledDimension& d = dims[j];
      const double x = InverseCdf(d.dist, u[s][j]);
      const auto parameter = [&](const std::string& key, const toml::node& value) {
        try {
          params[s].push_back(loader.Parameter(key, d.where, value));
        } catch (const ScenarioError& e) {
          throw ScenarioError(std::string(e.what()) + " (sample " + std::to_string(s) + ")");
        }
      };
      if (d.base.empty()) {
        if (d.dist.kind == DistributionKind::kChoice)
          parameter(d.keys[0], *d.choices[static_cast<std::size_t>(x)]);
        else
          parameter(d.keys[0], toml::value<double>(x));
        continue;
      }
      double factor = x;
      if (d.dist.kind == DistributionKind::kChoice) {
        const toml::node* c = d.choices[static_cast<std::size_t>(x)];
        factor = c->is_integer() ? static_cast<double>(c->as_integer()->get())
                                 : c->as_floating_point()->get();
      }
      for (std::size_t i = 0; i < d.keys.size(); ++i)
        parameter(d.keys[i], toml::value<double>(factor * d.base[i]));
    }
  return params;
}

SampleDesign ParseSample(const std::string& file, const toml::node& node, Loader& loader,
                         const ScenarioSchema& schema, SweepDefinition& sweep,
                         const std::set<std::string>& set_keys) {
  const toml::table& t = TableOrFail(file, node, "sample", "count, method, seed, keys, factors");
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(kSampleKeys.begin(), kSampleKeys.end(), key) == kSampleKeys.end())
      Fail(file, "sample." + key,
           "unknown key" + Hint(key, kSampleKeys) + " (valid: " + JoinNames(kSampleKeys) + ")");
  }
  SampleDesign design;
  design.spec = ParseSampleSpec(file, t, sweep);
  std::vector<SampledDimension> dims = SampledDimensions(file, t, "keys", false);
  std::vector<SampledDimension> factors = SampledDimensions(file, t, "factors", true);
  if (!factors.empty()) {
    ReadFactorBases(file, schema, sweep, factors);
    dims.insert(dims.end(), std::make_move_iterator(factors.begin()),
                std::make_move_iterator(factors.end()));
  }
  CheckSampledKeys(file, dims, schema, sweep, set_keys, design.spec);
  design.params = SampleParameters(design.spec, dims, loader);
  return design;
}

// The sweep file's TOML; a syntax error as "file:line:column: problem" on one line.
toml::table ParseSweepToml(const std::string& toml_text, const std::string& source_name) {
  try {
    return toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& p = e.source().begin;
    std::string text = source_name + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) +
                       ": " + std::string(e.description());
    std::replace(text.begin(), text.end(), '\n', ' ');
    throw ScenarioError(text);
  }
}

void CheckTopKeys(const std::string& file, const toml::table& root) {
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(kTopKeys.begin(), kTopKeys.end(), key) == kTopKeys.end())
      Fail(file, key,
           "unknown sweep key" + Hint(key, kTopKeys) + " (valid: " + JoinNames(kTopKeys) + ")");
  }
}

// base, name and timeseries => *sweep (its source file already set).
void ParseHeader(const std::string& file, const toml::table& root, SweepDefinition* sweep) {
  sweep->name = std::filesystem::path(file).stem().string();
  const toml::node* base = root.get("base");
  if (!base)
    Fail(file, "base",
         "missing: the base scenario file, relative to this file (e.g. base = "
         "\"crane_jonswap.toml\")");
  if (!base->is_string()) Fail(file, "base", "expected a string: the base scenario file");
  sweep->base_file = ResolvePath(file, base->as_string()->get());
  if (const toml::node* name = root.get("name")) {
    if (!name->is_string() || !FileSafeName(name->as_string()->get()))
      Fail(file, "name",
           "expected a non-empty string of letters, digits, '.', '_', '-' (it names "
           "the output folder)");
    sweep->name = name->as_string()->get();
  }
  if (const toml::node* ts = root.get("timeseries")) {
    if (!ts->is_boolean()) Fail(file, "timeseries", "expected a boolean (true or false)");
    sweep->timeseries = ts->as_boolean()->get();
  }
}

// [set] => sweep->set_overrides; returns its keys.
std::set<std::string> ParseSet(const std::string& file, const toml::table& root, Loader& loader,
                               SweepDefinition* sweep) {
  std::set<std::string> set_keys;
  if (const toml::node* set = root.get("set")) {
    for (const Leaf& leaf : Leaves(TableOrFail(file, *set, "set", "scenario keys"))) {
      const SweepParameter p = loader.Parameter(leaf.key, "set." + leaf.key, *leaf.node);
      sweep->set_overrides.push_back(p.key + "=" + p.toml);
      set_keys.insert(p.key);
    }
  }
  return set_keys;
}

using ParameterLists = std::vector<std::vector<SweepParameter>>;

// [grid]: one list of values per key (appended to sweep->parameter_keys); the cases are their
// product, first key slowest.
ParameterLists ParseGrid(const std::string& file, const toml::table& root, Loader& loader,
                         const std::set<std::string>& set_keys, SweepDefinition* sweep) {
  ParameterLists axes;
  if (const toml::node* grid = root.get("grid")) {
    for (const Leaf& leaf : Leaves(TableOrFail(file, *grid, "grid", "scenario keys"))) {
      const std::string where = "grid." + leaf.key;
      const toml::array* values = leaf.node->as_array();
      if (!values || values->empty())
        Fail(file, where, "expected a non-empty array of values (e.g. [1.0, 2.0])");
      if (set_keys.count(leaf.key)) Fail(file, where, "also given in [set]");
      std::vector<SweepParameter> axis;
      std::set<std::string> seen;
      for (const auto& v : *values) {
        SweepParameter p = loader.Parameter(leaf.key, where, v);
        if (!seen.insert(p.text).second) Fail(file, where, "value " + p.toml + " given twice");
        axis.push_back(std::move(p));
      }
      sweep->parameter_keys.push_back(leaf.key);
      axes.push_back(std::move(axis));
    }
  }
  return axes;
}

// [[cases]]: the parameters of each explicit case; keys new to sweep->parameter_keys (whose first
// `grid_keys` are the grid's) are appended.
ParameterLists ParseExplicitCases(const std::string& file, const toml::table& root, Loader& loader,
                                  const std::set<std::string>& set_keys, std::size_t grid_keys,
                                  SweepDefinition* sweep) {
  ParameterLists explicit_cases;
  const toml::node* cases = root.get("cases");
  if (!cases) return explicit_cases;
  const toml::array* list = cases->as_array();
  if (!list || list->empty())
    Fail(file, "cases", "expected a non-empty array of tables ([[cases]] sections)");
  std::vector<std::string>& keys = sweep->parameter_keys;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string where = "cases[" + std::to_string(i) + "]";
    std::vector<SweepParameter> params;
    for (const Leaf& leaf : Leaves(TableOrFail(file, (*list)[i], where, "scenario keys"))) {
      const std::string key_where = where + "." + leaf.key;
      const auto grid_end = keys.begin() + static_cast<long>(grid_keys);
      if (std::find(keys.begin(), grid_end, leaf.key) != grid_end)
        Fail(file, key_where, "also a grid key (a case may not override the grid)");
      if (set_keys.count(leaf.key)) Fail(file, key_where, "also given in [set]");
      params.push_back(loader.Parameter(leaf.key, key_where, *leaf.node));
      if (std::find(keys.begin(), keys.end(), leaf.key) == keys.end()) keys.push_back(leaf.key);
    }
    explicit_cases.push_back(std::move(params));
  }
  return explicit_cases;
}

// The number of grid cells; fails when grid × cases × samples exceeds kMaxCases.
std::size_t CheckedGridCells(const std::string& file, const ParameterLists& axes,
                             std::size_t per_grid, std::size_t per_sample) {
  std::size_t grid_cases = 1;
  for (const auto& axis : axes) {
    if (grid_cases > kMaxCases / axis.size())
      Fail(file, "grid", "more than " + std::to_string(kMaxCases) + " cases");
    grid_cases *= axis.size();
  }
  if (grid_cases > kMaxCases / per_grid)
    Fail(file, "cases", "more than " + std::to_string(kMaxCases) + " cases");
  if (grid_cases * per_grid > kMaxCases / per_sample)
    Fail(file, "sample.count", "more than " + std::to_string(kMaxCases) + " cases");
  return grid_cases;
}

// The grid cell g's parameters: axis a's value (g / Π_{b>a} |axis b|) mod |axis a|.
std::vector<SweepParameter> GridCell(const ParameterLists& axes, std::size_t g) {
  std::vector<SweepParameter> grid_params;
  std::size_t rest = g;
  for (std::size_t a = axes.size(); a-- > 0;) {
    grid_params.insert(grid_params.begin(), axes[a][rest % axes[a].size()]);
    rest /= axes[a].size();
  }
  return grid_params;
}

// grid × explicit cases × samples => sweep->cases, with their ids; fails on two equal cases.
void ExpandCases(const std::string& file, const ParameterLists& axes,
                 const ParameterLists& explicit_cases, const std::optional<SampleDesign>& design,
                 SweepDefinition* sweep) {
  const std::size_t per_sample = design ? design->spec.count : 1;
  const std::size_t per_grid = std::max<std::size_t>(1, explicit_cases.size());
  const std::size_t grid_cases = CheckedGridCells(file, axes, per_grid, per_sample);
  std::map<std::string, std::size_t> ids;
  for (std::size_t g = 0; g < grid_cases; ++g) {
    const std::vector<SweepParameter> grid_params = GridCell(axes, g);
    for (std::size_t e = 0; e < per_grid * per_sample; ++e) {
      SweepCase c;
      c.index = sweep->cases.size();
      std::vector<SweepParameter> params = grid_params;
      if (!explicit_cases.empty())
        params.insert(params.end(), explicit_cases[e / per_sample].begin(),
                      explicit_cases[e / per_sample].end());
      for (const auto& key : sweep->parameter_keys)  // parameter_keys order
        for (const auto& p : params)
          if (p.key == key) c.params.push_back(p);
      if (design) {
        c.sample = e % per_sample;
        const std::vector<SweepParameter> cell(c.params.begin(), c.params.end());
        const auto& drawn = design->params[*c.sample];
        c.params.insert(c.params.end(), drawn.begin(), drawn.end());
        c.id = SampleCaseId(*c.sample, cell, c.params);
      } else {
        c.id = CaseId(c.params);
      }
      if (const auto [it, fresh] = ids.emplace(c.id, c.index); !fresh)
        Fail(file,
             explicit_cases.empty() ? "grid" : "cases[" + std::to_string(e / per_sample) + "]",
             "case " + std::to_string(c.index) + " has the same parameters as case " +
                 std::to_string(it->second) + " (id " + c.id + ")");
      sweep->cases.push_back(std::move(c));
    }
  }
}

// [operability]: criteria over the results columns, the keys to combine, the scatter table.
OperabilitySpec ParseOperability(const std::string& file, const toml::node& node,
                                 const SweepDefinition& sweep) {
  const toml::table& t = TableOrFail(file, node, "operability", "criteria, combine and scatter");
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(kOperabilityKeys.begin(), kOperabilityKeys.end(), key) == kOperabilityKeys.end())
      Fail(file, "operability." + key,
           "unknown key" + Hint(key, kOperabilityKeys) + " (valid: " + JoinNames(kOperabilityKeys) +
               ")");
  }
  OperabilitySpec spec;
  const toml::node* criteria = t.get("criteria");
  if (!criteria)
    Fail(file, "operability.criteria",
         "missing: an array of conditions, e.g. [\"payload_heave_p2p_m <= 0.2\"]");
  spec.criteria = StringList(file, *criteria, "operability.criteria", "conditions");
  if (spec.criteria.empty()) Fail(file, "operability.criteria", "expected at least one condition");
  const std::vector<std::string> columns = CriterionColumns(sweep.parameter_keys);
  for (std::size_t i = 0; i < spec.criteria.size(); ++i) {
    try {
      ParseCriterion(spec.criteria[i], columns);
    } catch (const std::invalid_argument& e) {
      Fail(file, "operability.criteria[" + std::to_string(i) + "]", e.what());
    }
  }
  if (const toml::node* combine = t.get("combine")) {
    spec.combine_keys = StringList(file, *combine, "operability.combine", "parameter keys");
    for (std::size_t i = 0; i < spec.combine_keys.size(); ++i) {
      const std::string& key = spec.combine_keys[i];
      if (std::find(sweep.parameter_keys.begin(), sweep.parameter_keys.end(), key) ==
          sweep.parameter_keys.end())
        Fail(file, "operability.combine[" + std::to_string(i) + "]",
             "\"" + key + "\" is not a grid or case key" + Hint(key, sweep.parameter_keys) +
                 " (valid: " + JoinNames(sweep.parameter_keys) + ")");
    }
  }
  if (const toml::node* scatter = t.get("scatter")) {
    if (!scatter->is_string())
      Fail(file, "operability.scatter",
           "expected a string: a scatter table CSV, relative to this file");
    spec.scatter_path = ResolvePath(file, scatter->as_string()->get());
  }
  return spec;
}

}  // namespace

std::vector<std::string> CaseOverrides(const SweepDefinition& sweep, const SweepCase& c) {
  std::vector<std::string> out = sweep.set_overrides;
  for (const auto& p : c.params) out.push_back(p.key + "=" + p.toml);
  return out;
}

SweepDefinition ParseSweep(const std::string& toml_text, const std::string& source_name,
                           const ScenarioSchema& schema) {
  const toml::table root = ParseSweepToml(toml_text, source_name);
  const std::string& file = source_name;
  Loader loader(file, schema);
  CheckTopKeys(file, root);
  SweepDefinition sweep;
  sweep.source_file = file;
  ParseHeader(file, root, &sweep);
  const std::set<std::string> set_keys = ParseSet(file, root, loader, &sweep);
  const ParameterLists axes = ParseGrid(file, root, loader, set_keys, &sweep);
  const ParameterLists explicit_cases =
      ParseExplicitCases(file, root, loader, set_keys, axes.size(), &sweep);
  std::optional<SampleDesign> design;
  if (const toml::node* sample = root.get("sample")) {
    design = ParseSample(file, *sample, loader, schema, sweep, set_keys);
    sweep.sample = design->spec;
    sweep.parameter_keys.insert(sweep.parameter_keys.end(), design->spec.keys.begin(),
                                design->spec.keys.end());
  }
  ExpandCases(file, axes, explicit_cases, design, &sweep);
  if (const toml::node* op = root.get("operability"))
    sweep.operability = ParseOperability(file, *op, sweep);
  if (const toml::node* plot = root.get("plot")) sweep.plot = ParsePlot(file, *plot, sweep);
  return sweep;
}

SweepDefinition LoadSweepFile(const std::string& path, const ScenarioSchema& schema) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError(
        path + ": cannot read sweep: " + std::make_error_code(std::errc::is_a_directory).message());
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ScenarioError(path + ": cannot read sweep: " +
                        std::system_category().message(errno != 0 ? errno : ENOENT));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseSweep(text, path, schema);
}

}  // namespace ahcsim
