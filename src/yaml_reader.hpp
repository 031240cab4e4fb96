// The strict YAML reader of the aircraft-file loader (private to src/): text -> a plain tree of
// maps, lists and scalars with their positions. yaml-cpp is seen only by yaml_reader.cpp.
//
// What it refuses, each as an InputError `FILE:LINE:COLUMN: ...` (one line):
// - bytes YAML does not allow (NUL and the other C0 controls but tab/LF/CR, DEL) and text that
//   is not UTF-8 (the byte is named, never echoed);
// - more than one document, an empty file (reported by the caller from `documents`);
// - more than kMaxYamlNodes nodes or nesting deeper than kMaxYamlDepth: the reader stops at the
//   first node past the cap, so a 16 MB flow list costs what the cap costs, not gigabytes;
// - any explicit tag (`!!str`, `!!python/...`, `!local`): the format has no tags.
// Duplicate keys are kept (in file order) for the schema to report with both lines; an alias
// is the node it names (shared, not copied, so aliases cannot multiply the size).
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::detail {

inline constexpr std::size_t kMaxYamlNodes = 20000;  // an aircraft file has a few hundred
inline constexpr int kMaxYamlDepth = 32;             // an aircraft file nests 4 deep

struct YamlNode {
  enum class Kind { kNull, kScalar, kSequence, kMap };
  Kind kind = Kind::kNull;
  int line = 1;                        // 1-based
  std::string text;                    // scalar text as parsed (escapes resolved)
  bool quoted = false;                 // a quoted scalar: a string, never a number or a bool
  std::optional<double> number;        // the scalar read as a YAML number (plain scalars only)
  std::optional<bool> boolean;         // the scalar read as a YAML bool (plain scalars only)
  std::vector<const YamlNode*> items;  // sequence items
  struct Pair {
    const YamlNode* key;
    const YamlNode* value;
  };
  std::vector<Pair> pairs;  // map entries in file order, duplicates included
};

struct YamlDocument {
  std::deque<YamlNode> nodes;      // every node of the first document (stable addresses)
  const YamlNode* root = nullptr;  // nullptr: the text holds no document
  int documents = 0;               // how many documents the text holds
  int second_document_line = 0;    // line of the second document's root, where there is one
};

// The cap of a YAML file (an aircraft file, a loop spec), for input_file.hpp's reader.
inline constexpr std::size_t kMaxYamlFileBytes = std::size_t{16} << 20;  // 16 MiB

// Reads `text`; `file_name` starts every message. Throws InputError.
YamlDocument ReadYaml(const std::string& text, const std::string& file_name);

// `text` as a message may echo it: control characters and bytes that are not UTF-8 as \xNN,
// cut to `max_chars` bytes with "..." (so a message stays one short line and sends no escape
// sequence to a terminal). Printable UTF-8 passes unchanged.
std::string Printable(std::string_view text, std::size_t max_chars = 80);

}  // namespace flightsim::detail
