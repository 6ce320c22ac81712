#include "sweep/scatter.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/number_format.h"
#include "scenario/scenario.h"

namespace ahcsim {

namespace {

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) {
    const auto a = f.find_first_not_of(" \t\r");
    const auto b = f.find_last_not_of(" \t\r");
    fields.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
  }
  return fields;
}

bool ParseDouble(const std::string& text, double* out) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), *out);
  return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size() &&
         std::isfinite(*out);
}

// Class centres must ascend with one width (within 1e-9 of it).
bool EvenlySpaced(const std::vector<double>& v) {
  if (v.size() < 2) return !v.empty();
  const double w = v[1] - v[0];
  if (!(w > 0)) return false;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (std::fabs(v[i] - v[i - 1] - w) > 1e-9 * std::max(1.0, w)) return false;
  return true;
}

}  // namespace

double ScatterTable::Total() const {
  double total = 0;
  for (const double c : counts) total += c;
  return total;
}

ScatterTable LoadScatterCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot read the scatter table");
  ScatterTable t;
  t.name = std::filesystem::path(path).stem().string();
  int line_no = 0;
  bool have_header = false;
  const auto fail = [&](const std::string& problem) {
    throw ScenarioError(path + ": line " + std::to_string(line_no) + ": " + problem);
  };
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (!have_header)
        t.header.push_back(line.size() > 1 && line[1] == ' ' ? line.substr(2) : line.substr(1));
      continue;
    }
    const std::vector<std::string> f = SplitCommas(line);
    if (!have_header) {
      if (f.empty() || f[0] != "Hs_m/Tz_s")
        fail("expected the header \"Hs_m/Tz_s,<Tz class centres>...\"");
      for (std::size_t j = 1; j < f.size(); ++j) {
        double tz = 0;
        if (!ParseDouble(f[j], &tz) || tz <= 0)
          fail("Tz class centre \"" + f[j] + "\" is not a positive number");
        t.Tz_s.push_back(tz);
      }
      if (!EvenlySpaced(t.Tz_s)) fail("Tz class centres must ascend with a constant width");
      have_header = true;
      continue;
    }
    if (f.size() != t.Tz_s.size() + 1)
      fail(std::to_string(f.size()) + " fields, expected " + std::to_string(t.Tz_s.size() + 1));
    double hs = 0;
    if (!ParseDouble(f[0], &hs) || hs <= 0)
      fail("Hs class centre \"" + f[0] + "\" is not a positive number");
    t.Hs_m.push_back(hs);
    for (std::size_t j = 1; j < f.size(); ++j) {
      double c = 0;
      if (!ParseDouble(f[j], &c) || c < 0) fail("count \"" + f[j] + "\" is not a number >= 0");
      t.counts.push_back(c);
    }
  }
  if (!have_header || t.Hs_m.empty()) fail("no scatter rows");
  if (!EvenlySpaced(t.Hs_m)) fail("Hs class centres must ascend with a constant width");
  if (!(t.Total() > 0)) fail("the counts add up to 0");
  return t;
}

}  // namespace ahcsim
