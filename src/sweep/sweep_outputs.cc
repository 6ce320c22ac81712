#include "sweep/sweep_outputs.h"

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/number_format.h"
#include "sweep/results_table.h"
#include "sweep/sweep_text.h"

namespace ahcsim {

namespace {

std::vector<Criterion> ParsedCriteria(const Manifest& m) {
  std::vector<Criterion> out;
  if (!m.operability) return out;
  const std::vector<std::string> columns = CriterionColumns(m.parameter_keys);
  for (const auto& text : m.operability->criteria) out.push_back(ParseCriterion(text, columns));
  return out;
}

std::string Optional(const std::optional<double>& v) {
  return v ? ShortestNumber(*v) : "";
}

}  // namespace

std::map<std::size_t, CaseResult> ReadCaseResults(const std::string& dir, const Manifest& m) {
  std::map<std::size_t, CaseResult> results;
  for (const auto& c : m.cases) {
    std::optional<CaseResult> r = ReadCaseResult(CaseResultPath(dir, c.id));
    if (r && r->id == c.id) {
      r->index = c.index;  // the index of this sweep (a grid extended later renumbers cases)
      results.emplace(c.index, std::move(*r));
    }
  }
  return results;
}

std::string OperabilityAxesProblem(const Manifest& m) {
  std::string period_key;
  for (const auto& c : m.cases) {
    if (c.sea.period_key.empty())
      return "case " + c.id + ": sea.type \"" + c.sea.type +
             "\" has no Hs and period (operability needs sea.type ittc or jonswap)";
    if (period_key.empty()) period_key = c.sea.period_key;
    if (c.sea.period_key != period_key)
      return "case " + c.id + ": sea.type \"" + c.sea.type +
             "\" differs from the other cases (operability needs one sea type)";
  }
  return {};
}

SweepTables BuildSweepTables(const Manifest& m, const std::map<std::size_t, CaseResult>& results) {
  const std::vector<Criterion> criteria = ParsedCriteria(m);
  SweepTables t;
  t.results_csv = ResultsCsv(m, results, criteria);
  if (!m.operability || results.size() != m.cases.size() || m.cases.empty() ||
      !OperabilityAxesProblem(m).empty())
    return t;
  OperabilityReport report;
  report.criteria = m.operability->criteria;
  report.period_key = m.cases.front().sea.period_key;
  report.shown_column = criteria.front().lhs;
  const bool worst_is_max =
      criteria.front().op != CompareOp::kGreater && criteria.front().op != CompareOp::kGreaterEqual;
  std::vector<OperabilityCase> cases;
  for (const auto& c : m.cases) {
    OperabilityCase oc;
    for (const auto& [key, text] : c.params) {
      const auto& combine = m.operability->combine_keys;
      if (key == "sea.Hs_m" || key == c.sea.period_key ||
          std::find(combine.begin(), combine.end(), key) != combine.end())
        continue;
      oc.group.emplace_back(key, text);
    }
    oc.Hs_m = c.sea.Hs_m;
    oc.period_s = c.sea.period_s;
    oc.Tz_s = c.sea.Tz_s;
    const CaseResult& r = results.at(c.index);
    const ResultsRow row = MakeResultsRow(m, c, r);
    oc.has_result = true;
    oc.ran = r.status == "ok";
    oc.operable = CaseOperable(r, row.numbers, criteria);
    if (const auto it = row.numbers.find(report.shown_column); it != row.numbers.end())
      oc.shown_value = it->second;
    cases.push_back(std::move(oc));
  }
  const ScatterTable* scatter = m.scatter ? &*m.scatter : nullptr;
  if (scatter) report.scatter_name = scatter->name;
  report.tables = BuildOperabilityTables(cases, worst_is_max, scatter);
  t.operability = std::move(report);
  return t;
}

std::string OperabilityCsv(const OperabilityReport& r) {
  std::string out = "group,Hs_m," + r.period_key + ",Tz_s,cases,failed_cases,operable_cases," +
                    "operable," + r.shown_column + "_worst\n";
  for (const auto& t : r.tables)
    for (std::size_t i = 0; i < t.Hs_m.size(); ++i)
      for (std::size_t j = 0; j < t.period_s.size(); ++j) {
        const OperabilityCell& c = t.At(i, j);
        out += CsvField(t.label) + "," + ShortestNumber(t.Hs_m[i]) + "," +
               ShortestNumber(t.period_s[j]) + "," + ShortestNumber(t.Tz_s[j]) + "," +
               std::to_string(c.cases) + "," + std::to_string(c.failed) + "," +
               std::to_string(c.operable) + "," +
               (c.cases == 0   ? ""
                : c.Operable() ? "true"
                               : "false") +
               "," + Optional(c.shown_value) + "\n";
      }
  return out;
}

std::string OperabilityJsonText(const OperabilityReport& r) {
  nlohmann::ordered_json j;
  j["criteria"] = r.criteria;
  j["period_key"] = r.period_key;
  j["shown_column"] = r.shown_column;
  j["scatter"] = r.scatter_name.empty() ? nlohmann::ordered_json(nullptr)
                                        : nlohmann::ordered_json(r.scatter_name);
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  for (const auto& t : r.tables) {
    int cells = 0, operable = 0;
    for (const auto& c : t.cells) {
      cells += c.cases > 0;
      operable += c.Operable();
    }
    nlohmann::ordered_json g;
    g["group"] = t.label;
    g["cells"] = cells;
    g["operable_cells"] = operable;
    if (t.scatter_operable) {
      g["scatter_operable_probability"] = *t.scatter_operable;
      g["scatter_assessed_probability"] = *t.scatter_assessed;
    }
    groups.push_back(g);
  }
  j["groups"] = groups;
  return j.dump(2) + "\n";
}

void WriteSweepTables(const std::string& dir, const SweepTables& t) {
  WriteFileAtomically(dir + "/results.csv", t.results_csv);
  if (!t.operability) return;
  WriteFileAtomically(dir + "/operability.csv", OperabilityCsv(*t.operability));
  WriteFileAtomically(dir + "/operability.json", OperabilityJsonText(*t.operability));
}

}  // namespace ahcsim
