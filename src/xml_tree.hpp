// An XML document read into a small element tree with line numbers (expat; src/xml_tree.cpp is
// the only translation unit that includes it), for the readers of XML model files: DAVE-ML
// (daveml.cpp) and, later, JSBSim. Namespaces are dropped from element and attribute names.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flightsim::xml {

constexpr int kMaxElementDepth = 200;  // deeper nesting is refused (the F-16 needs 17)
constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;
// More elements are refused: about 150 bytes each in the tree, so at most 150 MB (the F-16's
// aerodynamics has 6,000; 16 million `<a/>` fit in 64 MiB and would take 2.4 GB).
constexpr std::size_t kMaxElements = std::size_t{1} << 20;

struct Element {
  std::string name;  // local name, namespace dropped
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<std::unique_ptr<Element>> children;
  std::string text;  // character data directly inside
  int line = 0;

  Element() = default;
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;
  // Frees the subtree with a work list, not a recursion as deep as the tree.
  ~Element();

  const std::string* Attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
  const Element* Child(std::string_view child_name) const {
    for (const auto& c : children)
      if (c->name == child_name) return c.get();
    return nullptr;
  }
};

// Parses `xml` (at most kMaxFileBytes) into its root element. InputError "FILE:LINE: what" when
// it is not well-formed, nests deeper than kMaxElementDepth, has more than kMaxElements, declares
// an entity (`<!ENTITY`: never expanded, so a small file cannot grow into gigabytes) or holds no
// element. A DOCTYPE naming an external DTD is accepted and the DTD never read. std::bad_alloc
// (also expat's own) when the tree does not fit in memory: the caller says what it was reading.
std::unique_ptr<Element> ReadTree(std::string_view xml, const std::string& file);

// `s` without leading and trailing white space.
std::string Trim(std::string_view s);

// A decimal number, the whole token (a leading '+' allowed); nothing otherwise.
std::optional<double> ParseNumber(std::string_view token);

// Why ParseNumber refused `token`, for a message: "is past the largest double (1.8e308)"
// (1e400), "is below the smallest normal double (2.2e-308) and not 0" (1e-400), else "is not a
// number".
std::string NotANumber(std::string_view token);

}  // namespace flightsim::xml
