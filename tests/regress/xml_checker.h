// A small XML 1.0 well-formedness checker for the tests: prolog, comments, elements with
// attributes, character data, the five predefined entities and character references. It builds
// a tree so tests can count elements and read attributes. Not a validating parser; DTDs,
// CDATA sections and namespaces are refused rather than understood.
#pragma once

#include <cctype>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ahcsim::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;  // character data directly inside, entities decoded

  std::vector<const XmlElement*> Children(const std::string& child_name) const {
    std::vector<const XmlElement*> out;
    for (const auto& c : children)
      if (c->name == child_name) out.push_back(c.get());
    return out;
  }
  std::string Attr(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

class XmlChecker {
 public:
  // Parses `text`; throws std::runtime_error("offset N: problem") if it is not well-formed.
  static std::unique_ptr<XmlElement> Parse(const std::string& text) {
    XmlChecker p(text);
    return p.Document();
  }

 private:
  explicit XmlChecker(const std::string& text) : s_(text) {}

  [[noreturn]] void Fail(const std::string& problem) const {
    throw std::runtime_error("offset " + std::to_string(i_) + ": " + problem);
  }
  bool At(const char* lit) const {
    return s_.compare(i_, std::char_traits<char>::length(lit), lit) == 0;
  }
  void Expect(const char* lit) {
    if (!At(lit)) Fail(std::string("expected '") + lit + "'");
    i_ += std::char_traits<char>::length(lit);
  }
  void SkipSpace() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r'))
      ++i_;
  }
  static bool NameStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' ||
           static_cast<unsigned char>(c) >= 0x80;
  }
  static bool NameChar(char c) {
    return NameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  }
  std::string Name() {
    if (i_ >= s_.size() || !NameStart(s_[i_])) Fail("expected a name");
    const std::size_t start = i_;
    while (i_ < s_.size() && NameChar(s_[i_])) ++i_;
    return s_.substr(start, i_ - start);
  }
  static void AppendUtf8(std::uint32_t cp, std::string* out) {
    if (cp < 0x80) {
      *out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      *out += static_cast<char>(0xC0 | (cp >> 6));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      *out += static_cast<char>(0xE0 | (cp >> 12));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      *out += static_cast<char>(0xF0 | (cp >> 18));
      *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  void Reference(std::string* out) {
    Expect("&");
    const std::size_t semi = s_.find(';', i_);
    if (semi == std::string::npos || semi - i_ > 10) Fail("unterminated entity reference");
    const std::string ref = s_.substr(i_, semi - i_);
    i_ = semi + 1;
    if (ref == "amp")
      *out += '&';
    else if (ref == "lt")
      *out += '<';
    else if (ref == "gt")
      *out += '>';
    else if (ref == "quot")
      *out += '"';
    else if (ref == "apos")
      *out += '\'';
    else if (ref.size() > 1 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      const std::string digits = ref.substr(hex ? 2 : 1);
      if (digits.empty()) Fail("empty character reference");
      for (char c : digits)
        if (!(hex ? std::isxdigit(static_cast<unsigned char>(c))
                  : std::isdigit(static_cast<unsigned char>(c))))
          Fail("bad character reference &" + ref + ";");
      const unsigned long cp = std::stoul(digits, nullptr, hex ? 16 : 10);
      const bool allowed = cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
                           (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
      if (!allowed) Fail("character reference to a character XML does not allow");
      AppendUtf8(static_cast<std::uint32_t>(cp), out);
    } else {
      Fail("unknown entity &" + ref + ";");
    }
  }
  void CheckChar(char c) const {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') Fail("control character in the document");
  }
  void Misc() {  // comments and whitespace between top-level constructs
    while (true) {
      SkipSpace();
      if (At("<!--")) {
        const std::size_t end = s_.find("-->", i_ + 4);
        if (end == std::string::npos) Fail("unterminated comment");
        i_ = end + 3;
      } else if (At("<!")) {
        Fail("DTDs and CDATA are not supported");
      } else {
        return;
      }
    }
  }
  std::unique_ptr<XmlElement> Document() {
    if (At("<?xml")) {
      const std::size_t end = s_.find("?>", i_);
      if (end == std::string::npos) Fail("unterminated XML declaration");
      i_ = end + 2;
    }
    Misc();
    if (!At("<")) Fail("expected the root element");
    auto root = Element();
    Misc();
    if (i_ != s_.size()) Fail("content after the root element");
    return root;
  }
  std::unique_ptr<XmlElement> Element() {
    Expect("<");
    auto e = std::make_unique<XmlElement>();
    e->name = Name();
    while (true) {
      const std::size_t before = i_;
      SkipSpace();
      if (At("/>")) {
        i_ += 2;
        return e;
      }
      if (At(">")) {
        ++i_;
        break;
      }
      if (i_ == before) Fail("expected whitespace before an attribute");
      const std::string key = Name();
      SkipSpace();
      Expect("=");
      SkipSpace();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) Fail("expected a quoted value");
      const char quote = s_[i_++];
      std::string value;
      while (i_ < s_.size() && s_[i_] != quote) {
        if (s_[i_] == '<') Fail("'<' in an attribute value");
        if (s_[i_] == '&') {
          Reference(&value);
          continue;
        }
        CheckChar(s_[i_]);
        value += s_[i_++];
      }
      if (i_ >= s_.size()) Fail("unterminated attribute value");
      ++i_;
      if (!e->attributes.emplace(key, value).second) Fail("duplicate attribute " + key);
    }
    while (true) {  // content
      if (i_ >= s_.size()) Fail("unterminated element <" + e->name + ">");
      if (At("</")) {
        i_ += 2;
        if (Name() != e->name) Fail("mismatched end tag for <" + e->name + ">");
        SkipSpace();
        Expect(">");
        return e;
      }
      if (At("<!--")) {
        const std::size_t end = s_.find("-->", i_ + 4);
        if (end == std::string::npos) Fail("unterminated comment");
        i_ = end + 3;
      } else if (At("<!") || At("<?")) {
        Fail("CDATA and processing instructions are not supported");
      } else if (At("<")) {
        e->children.push_back(Element());
      } else if (At("&")) {
        Reference(&e->text);
      } else {
        if (At("]]>")) Fail("']]>' in character data");
        CheckChar(s_[i_]);
        e->text += s_[i_++];
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace ahcsim::testing
