#include "mini_xml.hpp"

#include <cctype>

namespace porefrac::test::xml {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  std::unique_ptr<Element> document() {
    skip_misc();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      skip_past("?>");
      skip_misc();
    }
    auto root = element();
    skip_misc();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw ParseError(why + " at offset " + std::to_string(i_));
  }
  bool name_char(char c) const {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' ||
           c == '.';
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_past(const std::string& end) {
    const auto at = s_.find(end, i_);
    if (at == std::string::npos) fail("missing " + end);
    i_ = at + end.size();
  }
  void skip_misc() {  // whitespace and comments between elements
    for (skip_space(); s_.compare(i_, 4, "<!--") == 0; skip_space()) skip_past("-->");
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && name_char(s_[i_])) ++i_;
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  void expect(char c) {
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }

  std::unique_ptr<Element> element() {
    expect('<');
    auto e = std::make_unique<Element>();
    e->name = name();
    for (skip_space(); i_ < s_.size() && name_char(s_[i_]); skip_space()) {
      const std::string key = name();
      skip_space();
      expect('=');
      skip_space();
      expect('"');
      const auto close = s_.find('"', i_);
      if (close == std::string::npos) fail("unterminated attribute " + key);
      const std::string value = s_.substr(i_, close - i_);
      if (value.find('<') != std::string::npos) fail("'<' in attribute " + key);
      if (!e->attributes.emplace(key, value).second) fail("duplicate attribute " + key);
      i_ = close + 1;
    }
    if (s_.compare(i_, 2, "/>") == 0) {
      i_ += 2;
      return e;
    }
    expect('>');
    while (true) {
      const auto lt = s_.find('<', i_);
      if (lt == std::string::npos) fail("unclosed <" + e->name + ">");
      e->text += s_.substr(i_, lt - i_);
      i_ = lt;
      if (s_.compare(i_, 4, "<!--") == 0) {
        skip_past("-->");
      } else if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (name() != e->name) fail("mismatched end tag for <" + e->name + ">");
        skip_space();
        expect('>');
        break;
      } else {
        e->children.push_back(element());
      }
    }
    const auto first = e->text.find_first_not_of(" \t\r\n");
    e->text = first == std::string::npos
                  ? ""
                  : e->text.substr(first, e->text.find_last_not_of(" \t\r\n") - first + 1);
    return e;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

const std::string& Element::attr(const std::string& key) const {
  auto it = attributes.find(key);
  if (it == attributes.end()) throw ParseError("<" + name + "> has no attribute " + key);
  return it->second;
}

std::vector<const Element*> Element::children_named(const std::string& n) const {
  std::vector<const Element*> out;
  for (const auto& c : children)
    if (c->name == n) out.push_back(c.get());
  return out;
}

void Element::collect(const std::string& n, std::vector<const Element*>& out) const {
  if (name == n) out.push_back(this);
  for (const auto& c : children) c->collect(n, out);
}

std::unique_ptr<Element> parse(const std::string& text) {
  return Parser(text).document();
}

}  // namespace porefrac::test::xml
