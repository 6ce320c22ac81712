#include "regress/junit.h"

#include <cstdint>
#include <cstdio>

namespace ahcsim::regress {
namespace {

// Length of the valid UTF-8 sequence at s[i] and its code point; 0 if invalid.
std::size_t DecodeUtf8(std::string_view s, std::size_t i, std::uint32_t* cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  std::size_t n = 0;
  std::uint32_t min = 0;
  if (b0 < 0x80) {
    *cp = b0;
    return 1;
  } else if ((b0 & 0xE0) == 0xC0) {
    n = 2, *cp = b0 & 0x1F, min = 0x80;
  } else if ((b0 & 0xF0) == 0xE0) {
    n = 3, *cp = b0 & 0x0F, min = 0x800;
  } else if ((b0 & 0xF8) == 0xF0) {
    n = 4, *cp = b0 & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    *cp = (*cp << 6) | (byte(i + k) & 0x3F);
  }
  if (*cp < min || *cp > 0x10FFFF || (*cp >= 0xD800 && *cp <= 0xDFFF)) return 0;
  return n;
}

// XML 1.0 Char production.
bool AllowedInXml(std::uint32_t cp) {
  if (cp < 0x20) return cp == 0x9 || cp == 0xA || cp == 0xD;
  return cp != 0xFFFE && cp != 0xFFFF;
}

std::string Seconds(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t_s);
  return buf;
}

struct Counts {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  void Add(const Counts& o) {
    tests += o.tests, failures += o.failures, errors += o.errors, skipped += o.skipped;
  }
};

Counts Count(const JUnitSuite& s) {
  Counts c;
  for (const auto& t : s.cases) {
    ++c.tests;
    c.failures += t.outcome == JUnitCase::Outcome::kFailure;
    c.errors += t.outcome == JUnitCase::Outcome::kError;
    c.skipped += t.outcome == JUnitCase::Outcome::kSkipped;
  }
  return c;
}

std::string CountAttributes(const Counts& c) {
  return " tests=\"" + std::to_string(c.tests) + "\" failures=\"" + std::to_string(c.failures) +
         "\" errors=\"" + std::to_string(c.errors) + "\" skipped=\"" + std::to_string(c.skipped) +
         "\"";
}

// The text XML writes for cp (text content, or an attribute value), or nullptr where cp stands for
// itself. Quotes, tab and newline stay literal in text content and become entities in attributes
// (where a parser would normalise whitespace); CR is always an entity.
const char* Entity(std::uint32_t cp, bool attribute) {
  struct Escape {
    std::uint32_t cp;
    const char* in_text;
    const char* in_attribute;
  };
  static constexpr Escape kEscapes[] = {{'&', "&amp;", "&amp;"}, {'<', "&lt;", "&lt;"},
                                        {'>', "&gt;", "&gt;"},   {'"', "\"", "&quot;"},
                                        {'\'', "'", "&apos;"},   {'\t', "\t", "&#9;"},
                                        {'\n', "\n", "&#10;"},   {'\r', "&#13;", "&#13;"}};
  for (const Escape& e : kEscapes)
    if (e.cp == cp) return attribute ? e.in_attribute : e.in_text;
  return nullptr;
}

std::string Attr(const std::string& name, std::string_view value) {
  return " " + name + "=\"" + XmlEscape(value, true) + "\"";
}

}  // namespace

std::string XmlEscape(std::string_view text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t cp = 0;
    const std::size_t n = DecodeUtf8(text, i, &cp);
    if (n == 0) {  // not UTF-8: a visible stand-in keeps the document well-formed
      out += '?';
      ++i;
      continue;
    }
    if (!AllowedInXml(cp)) {
      i += n;
      continue;
    }
    const char* entity = Entity(cp, attribute);
    if (entity)
      out += entity;
    else
      out.append(text.substr(i, n));
    i += n;
  }
  return out;
}

std::string FormatJUnit(const std::string& name, const std::vector<JUnitSuite>& suites) {
  Counts total;
  double time_s = 0;
  for (const auto& s : suites) total.Add(Count(s)), time_s += s.time_s;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites" + Attr("name", name) + CountAttributes(total) +
         Attr("time", Seconds(time_s)) + ">\n";
  for (const auto& s : suites) {
    out += "  <testsuite" + Attr("name", s.name) + CountAttributes(Count(s)) +
           Attr("time", Seconds(s.time_s));
    if (!s.timestamp.empty()) out += Attr("timestamp", s.timestamp);
    if (!s.hostname.empty()) out += Attr("hostname", s.hostname);
    out += ">\n";
    if (s.properties.empty()) {
      out += "    <properties/>\n";
    } else {
      out += "    <properties>\n";
      for (const auto& [k, v] : s.properties)
        out += "      <property" + Attr("name", k) + Attr("value", v) + "/>\n";
      out += "    </properties>\n";
    }
    for (const auto& t : s.cases) {
      out += "    <testcase" + Attr("classname", t.classname) + Attr("name", t.name) +
             Attr("time", Seconds(t.time_s));
      const char* element = nullptr;
      switch (t.outcome) {
        case JUnitCase::Outcome::kPassed:
          break;
        case JUnitCase::Outcome::kFailure:
          element = "failure";
          break;
        case JUnitCase::Outcome::kError:
          element = "error";
          break;
        case JUnitCase::Outcome::kSkipped:
          element = "skipped";
          break;
      }
      if (!element) {
        out += "/>\n";
        continue;
      }
      out += ">\n      <" + std::string(element) + Attr("message", t.message);
      if (t.outcome != JUnitCase::Outcome::kSkipped)
        out += Attr("type", t.outcome == JUnitCase::Outcome::kError ? "error" : "tolerance");
      if (t.details.empty())
        out += "/>\n";
      else
        out.append(">")
            .append(XmlEscape(t.details, false))
            .append("</")
            .append(element)
            .append(">\n");
      out += "    </testcase>\n";
    }
    out += s.system_out.empty()
               ? "    <system-out/>\n"
               : "    <system-out>" + XmlEscape(s.system_out, false) + "</system-out>\n";
    out += "    <system-err/>\n";
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

}  // namespace ahcsim::regress
