#pragma once
// A tiny XML reader for the XDMF tests: elements, double-quoted attributes, text, the <?xml?>
// prolog and comments. It throws on anything malformed (mismatched or unclosed tags, bad
// attributes, text outside the root), which is the well-formedness check the tests rely on.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace porefrac::test::xml {

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // character data directly inside, trimmed
  std::vector<std::unique_ptr<Element>> children;

  const std::string& attr(const std::string& key) const;  // throws when absent
  std::vector<const Element*> children_named(const std::string& n) const;
  // Every element named n in this subtree, depth first, this one included.
  void collect(const std::string& n, std::vector<const Element*>& out) const;
};

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::unique_ptr<Element> parse(const std::string& text);

}  // namespace porefrac::test::xml
