#include "sweep/operability.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "scenario/scenario.h"

namespace ahcsim {

namespace {

// Grid values closer than this are the same sea state (they come from the same TOML text).
constexpr double kSameValue = 1e-9;

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

bool Compare(double a, CompareOp op, double b) {
  switch (op) {
    case CompareOp::kLess:
      return a < b;
    case CompareOp::kLessEqual:
      return a <= b;
    case CompareOp::kGreater:
      return a > b;
    case CompareOp::kGreaterEqual:
      return a >= b;
    case CompareOp::kEqual:
      return a == b;
    case CompareOp::kNotEqual:
      return a != b;
  }
  return false;
}

// Index of v in the ascending list `values` (within kSameValue).
std::size_t IndexOf(const std::vector<double>& values, double v) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::fabs(values[i] - v) <= kSameValue * std::max(1.0, std::fabs(v))) return i;
  return values.size();
}

void InsertSorted(std::vector<double>* values, double v) {
  if (IndexOf(*values, v) < values->size()) return;
  values->insert(std::upper_bound(values->begin(), values->end(), v), v);
}

std::string GroupLabel(const std::vector<std::pair<std::string, std::string>>& group) {
  if (group.empty()) return "all cases";
  std::string label;
  for (const auto& [k, v] : group) label += (label.empty() ? "" : ", ") + k + "=" + v;
  return label;
}

void WeightByScatter(const ScatterTable& scatter, OperabilityTable* t) {
  const std::size_t rows = t->Hs_m.size(), cols = t->period_s.size();
  // Limiting Hs of each column: operable from the lowest grid Hs up to it.
  std::vector<std::pair<double, double>> tz_limit;  // (Tz, limiting Hs), ascending Tz
  for (std::size_t j = 0; j < cols; ++j) {
    double limit = 0;
    for (std::size_t i = 0; i < rows && t->At(i, j).Operable(); ++i) limit = t->Hs_m[i];
    tz_limit.emplace_back(t->Tz_s[j], limit);
  }
  std::sort(tz_limit.begin(), tz_limit.end());
  const double Hs_top = t->Hs_m.back();
  const double half = 0.5 * scatter.Hs_width_m();
  double operable = 0, assessed = 0;
  for (std::size_t a = 0; a < scatter.Hs_m.size(); ++a) {
    const double Hs_upper = scatter.Hs_m[a] + half;
    for (std::size_t b = 0; b < scatter.Tz_s.size(); ++b) {
      const double count = scatter.counts[a * scatter.Tz_s.size() + b];
      const double tz = scatter.Tz_s[b];
      if (count <= 0 || tz < tz_limit.front().first - kSameValue ||
          tz > tz_limit.back().first + kSameValue)
        continue;
      std::size_t hi = 0;
      while (hi + 1 < tz_limit.size() && tz_limit[hi].first < tz - kSameValue) ++hi;
      const std::size_t lo = tz_limit[hi].first > tz + kSameValue && hi > 0 ? hi - 1 : hi;
      const double limit = std::min(tz_limit[lo].second, tz_limit[hi].second);
      // Beyond the grid's top Hs only a column that already failed below says anything.
      if (Hs_upper > Hs_top + kSameValue && limit >= Hs_top - kSameValue) continue;
      assessed += count;
      if (Hs_upper <= limit + kSameValue) operable += count;
    }
  }
  const double total = scatter.Total();
  t->scatter_operable = operable / total;
  t->scatter_assessed = assessed / total;
}

}  // namespace

std::string UnknownColumnProblem(const std::string& name, const std::vector<std::string>& columns) {
  std::string problem = "unknown column \"" + name + "\"";
  if (const auto hint = SuggestKey(name, columns)) problem += " (did you mean " + *hint + "?)";
  std::string list;
  for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c;
  return problem + " (valid: " + list + ")";
}

Criterion ParseCriterion(const std::string& text, const std::vector<std::string>& columns) {
  static const std::pair<const char*, CompareOp> kOps[] = {
      {"<=", CompareOp::kLessEqual}, {">=", CompareOp::kGreaterEqual}, {"==", CompareOp::kEqual},
      {"!=", CompareOp::kNotEqual},  {"<", CompareOp::kLess},          {">", CompareOp::kGreater}};
  const std::string form = "\"" + text +
                           "\" is not <column> <op> <number or column> (op: < <= > >= == !=), "
                           "e.g. \"payload_heave_p2p_m <= 0.2\"";
  Criterion c;
  c.text = text;
  std::size_t at = std::string::npos, len = 0;
  for (const auto& [sym, op] : kOps) {
    const auto p = text.find(sym);
    if (p != std::string::npos) {
      at = p;
      len = std::string(sym).size();
      c.op = op;
      break;
    }
  }
  if (at == std::string::npos) throw std::invalid_argument(form);
  c.lhs = Trim(text.substr(0, at));
  const std::string rhs = Trim(text.substr(at + len));
  if (c.lhs.empty() || rhs.empty() || rhs.find_first_of("<>=!") != std::string::npos)
    throw std::invalid_argument(form);
  if (std::find(columns.begin(), columns.end(), c.lhs) == columns.end())
    throw std::invalid_argument(UnknownColumnProblem(c.lhs, columns));
  double v = 0;
  const auto r = std::from_chars(rhs.data(), rhs.data() + rhs.size(), v);
  if (r.ec == std::errc() && r.ptr == rhs.data() + rhs.size()) {
    if (!std::isfinite(v)) throw std::invalid_argument(form);
    c.rhs_value = v;
  } else if (std::find(columns.begin(), columns.end(), rhs) != columns.end()) {
    c.rhs_column = rhs;
  } else {
    throw std::invalid_argument(UnknownColumnProblem(rhs, columns));
  }
  return c;
}

bool CriterionHolds(const Criterion& c, const NumericRow& row) {
  const auto lhs = row.find(c.lhs);
  if (lhs == row.end()) return false;
  double rhs = 0;
  if (c.rhs_value) {
    rhs = *c.rhs_value;
  } else {
    const auto it = row.find(c.rhs_column);
    if (it == row.end()) return false;
    rhs = it->second;
  }
  return Compare(lhs->second, c.op, rhs);
}

std::vector<OperabilityTable> BuildOperabilityTables(const std::vector<OperabilityCase>& cases,
                                                     bool worst_is_max,
                                                     const ScatterTable* scatter) {
  std::vector<std::vector<std::pair<std::string, std::string>>> groups;
  std::vector<std::vector<const OperabilityCase*>> members;
  for (const auto& c : cases) {
    const auto it = std::find(groups.begin(), groups.end(), c.group);
    if (it == groups.end()) {
      groups.push_back(c.group);
      members.push_back({&c});
    } else {
      members[static_cast<std::size_t>(it - groups.begin())].push_back(&c);
    }
  }
  std::vector<OperabilityTable> tables;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    OperabilityTable t;
    t.label = GroupLabel(groups[g]);
    for (const auto* c : members[g]) {
      InsertSorted(&t.Hs_m, c->Hs_m);
      InsertSorted(&t.period_s, c->period_s);
    }
    t.Tz_s.assign(t.period_s.size(), 0.0);
    t.cells.assign(t.Hs_m.size() * t.period_s.size(), {});
    for (const auto* c : members[g]) {
      const std::size_t i = IndexOf(t.Hs_m, c->Hs_m), j = IndexOf(t.period_s, c->period_s);
      t.Tz_s[j] = c->Tz_s;
      OperabilityCell& cell = t.cells[i * t.period_s.size() + j];
      ++cell.cases;
      if (!c->has_result) continue;
      ++cell.results;
      if (!c->ran) ++cell.failed;
      if (c->operable) ++cell.operable;
      if (c->shown_value) {
        const double v = *c->shown_value;
        if (!cell.shown_value || (worst_is_max ? v > *cell.shown_value : v < *cell.shown_value))
          cell.shown_value = v;
      }
    }
    if (scatter) WeightByScatter(*scatter, &t);
    tables.push_back(std::move(t));
  }
  return tables;
}

}  // namespace ahcsim
