// The XML element tree of src/xml_tree.hpp: expat's callbacks build it with line numbers.
#include "xml_tree.hpp"

#include <expat.h>

#include <charconv>
#include <cstring>
#include <exception>
#include <new>

#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"

namespace flightsim::xml {
namespace {

std::string LocalName(const char* qualified) {
  const char* bar = std::strrchr(qualified, '|');
  return bar ? bar + 1 : qualified;
}

struct TreeBuilder {
  XML_Parser parser = nullptr;
  std::unique_ptr<Element> root;
  std::vector<Element*> open;
  std::size_t elements = 0;
  // Why a callback stopped the parser, and where (set without allocating: nothing may throw
  // through expat).
  enum class Refusal { kNone, kTooDeep, kTooMany, kEntity } refusal = Refusal::kNone;
  int refusal_line = 0;
  std::exception_ptr error;  // an exception caught in a callback (nothing throws through expat)
};

void Stop(TreeBuilder* b, TreeBuilder::Refusal why) {
  b->refusal = why;
  b->refusal_line = static_cast<int>(XML_GetCurrentLineNumber(b->parser));
  XML_StopParser(b->parser, XML_FALSE);
}

void XMLCALL OnStart(void* data, const char* name, const char** attributes) {
  auto* b = static_cast<TreeBuilder*>(data);
  if (static_cast<int>(b->open.size()) >= kMaxElementDepth)
    return Stop(b, TreeBuilder::Refusal::kTooDeep);
  if (++b->elements > kMaxElements) return Stop(b, TreeBuilder::Refusal::kTooMany);
  try {
    auto e = std::make_unique<Element>();
    e->name = LocalName(name);
    e->line = static_cast<int>(XML_GetCurrentLineNumber(b->parser));
    for (int i = 0; attributes[i] != nullptr; i += 2)
      e->attributes.emplace_back(LocalName(attributes[i]), attributes[i + 1]);
    Element* raw = e.get();
    if (b->open.empty())
      b->root = std::move(e);
    else
      b->open.back()->children.push_back(std::move(e));
    b->open.push_back(raw);
  } catch (...) {
    b->error = std::current_exception();
    XML_StopParser(b->parser, XML_FALSE);
  }
}

// expat may still report the end of an element whose start stopped the parser: nothing to close.
void XMLCALL OnEnd(void* data, const char*) {
  auto* b = static_cast<TreeBuilder*>(data);
  if (b->refusal == TreeBuilder::Refusal::kNone && !b->error) b->open.pop_back();
}

void XMLCALL OnText(void* data, const char* text, int length) {
  auto* b = static_cast<TreeBuilder*>(data);
  if (b->open.empty()) return;
  try {
    b->open.back()->text.append(text, static_cast<std::size_t>(length));
  } catch (...) {
    b->error = std::current_exception();
    XML_StopParser(b->parser, XML_FALSE);
  }
}

// Any <!ENTITY> of the internal subset, general or parameter, internal or external: refused
// before it can be referenced (expat calls this at the end of the declaration).
void XMLCALL OnEntityDeclaration(void* data, const char*, int, const char*, int, const char*,
                                 const char*, const char*, const char*) {
  Stop(static_cast<TreeBuilder*>(data), TreeBuilder::Refusal::kEntity);
}

}  // namespace

Element::~Element() {
  std::vector<std::unique_ptr<Element>> pending = std::move(children);
  while (!pending.empty()) {
    std::unique_ptr<Element> e = std::move(pending.back());
    pending.pop_back();
    for (std::unique_ptr<Element>& c : e->children) pending.push_back(std::move(c));
    e->children.clear();
  }  // each element is freed with no children left
}

std::unique_ptr<Element> ReadTree(std::string_view xml, const std::string& file) {
  if (xml.size() > kMaxFileBytes)
    throw InputError(file + ": larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB");
  TreeBuilder b;
  std::unique_ptr<XML_ParserStruct, void (*)(XML_Parser)> parser(XML_ParserCreateNS(nullptr, '|'),
                                                                 XML_ParserFree);
  if (!parser) throw InputError(file + ": cannot create the XML parser");
  b.parser = parser.get();
  XML_SetUserData(b.parser, &b);
  XML_SetElementHandler(b.parser, OnStart, OnEnd);
  XML_SetCharacterDataHandler(b.parser, OnText);
  XML_SetEntityDeclHandler(b.parser, OnEntityDeclaration);
  const XML_Status status = XML_Parse(b.parser, xml.data(), static_cast<int>(xml.size()), 1);
  if (b.error) std::rethrow_exception(b.error);  // std::bad_alloc: the caller names what
  if (status != XML_STATUS_OK && XML_GetErrorCode(b.parser) == XML_ERROR_NO_MEMORY)
    throw std::bad_alloc();
  const std::string where = file + ":" + std::to_string(b.refusal_line) + ": ";
  switch (b.refusal) {
    case TreeBuilder::Refusal::kTooDeep:
      throw InputError(where + "elements nested deeper than " + std::to_string(kMaxElementDepth));
    case TreeBuilder::Refusal::kTooMany:
      throw InputError(where + "more than " + std::to_string(kMaxElements) + " elements");
    case TreeBuilder::Refusal::kEntity:
      throw InputError(where + "entity declarations are not read");
    case TreeBuilder::Refusal::kNone:
      break;
  }
  if (status != XML_STATUS_OK)
    throw InputError(file + ":" + std::to_string(XML_GetCurrentLineNumber(b.parser)) +
                     ": not well-formed XML: " + XML_ErrorString(XML_GetErrorCode(b.parser)));
  if (!b.root) throw InputError(file + ": no XML element");
  return std::move(b.root);
}

std::string Trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const std::size_t last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

std::string NotANumber(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const DecimalFit fit = ReadDecimal(token).fit;
  return fit == DecimalFit::kTooLarge || fit == DecimalFit::kTooSmall ? DecimalFitText(fit)
                                                                      : "is not a number";
}

std::optional<double> ParseNumber(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

}  // namespace flightsim::xml
