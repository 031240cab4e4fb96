// The strict YAML reader (yaml_reader.hpp): the only translation unit that sees yaml-cpp. It
// drives yaml-cpp's event parser into its own tree instead of YAML::Load, so the caps on nodes
// and depth stop the parse at the first node past them (YAML::Load builds the whole node graph
// first: 3.8 GB for a 16 MB flow list).
#include "yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <map>
#include <sstream>

#include "flightsim/errors.hpp"

namespace flightsim::detail {
namespace {

std::string Position(const std::string& file_name, int line, int column) {
  return file_name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

// `FILE:LINE:COLUMN: malformed YAML: ...` (yaml-cpp marks are 0-based).
InputError MalformedYaml(const std::string& file_name, const YAML::Mark& mark,
                         const std::string& what) {
  const int line = mark.line >= 0 ? mark.line + 1 : 1;
  const int column = mark.column >= 0 ? mark.column + 1 : 1;
  return InputError(Position(file_name, line, column) + "malformed YAML: " + what);
}

std::string Hex(unsigned char c) {
  char shown[8];
  std::snprintf(shown, sizeof shown, "\\x%02x", c);
  return shown;
}

// Length of the UTF-8 sequence starting at text[i] (1..4), or 0 where it is not valid UTF-8
// (overlong forms, surrogates and code points past U+10FFFF included).
std::size_t Utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}

bool IsControl(unsigned char c) { return c < 0x20 || c == 0x7F; }

// YAML's character set (YAML 1.2 §5.1) in UTF-8: tab, LF, CR and printable text. A NUL would
// otherwise make yaml-cpp guess UTF-16 and report nonsense ("unknown escape character: g").
void CheckCharacters(const std::string& text, const std::string& file_name) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = Utf8Length(text, i);
    if (n == 0) {
      throw InputError(Position(file_name, line, column) + "malformed YAML: byte " + Hex(c) +
                       " is not UTF-8 text (an aircraft file is UTF-8)");
    }
    if (n == 1 && IsControl(c) && c != '\t' && c != '\n' && c != '\r') {
      throw InputError(Position(file_name, line, column) + "malformed YAML: control character " +
                       Hex(c) + " is not allowed in YAML");
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

// yaml-cpp's spelling of a tag back to what the file wrote.
std::string TagAsWritten(const std::string& tag) {
  const std::string core = "tag:yaml.org,2002:";
  if (tag.rfind(core, 0) == 0) return "!!" + tag.substr(core.size());
  return tag;
}

// Builds the first document's tree from parser events; counts the nodes of every document.
class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(YamlDocument& doc, const std::string& text, const std::string& file_name)
      : doc_(doc), text_(text), file_(file_name) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    // yaml-cpp 0.7 reports a new empty document at the same place again and again on a token
    // that cannot start a node (a lone `,`: jbeder/yaml-cpp#1040, fixed upstream after 0.8).
    if (doc_.documents > 0 && mark.pos == last_document_pos_) {
      const std::size_t pos = static_cast<std::size_t>(mark.pos < 0 ? 0 : mark.pos);
      const unsigned char c = pos < text_.size() ? static_cast<unsigned char>(text_[pos]) : '?';
      const std::string shown =
          IsControl(c) || c >= 0x80 ? Hex(c) : std::string("'") + static_cast<char>(c) + "'";
      throw MalformedYaml(file_, mark, "unexpected " + shown + " where a value should start");
    }
    last_document_pos_ = mark.pos;
    ++doc_.documents;
    root_seen_ = false;
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Add(mark, YamlNode::Kind::kNull, "?", anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    CountNode(mark);
    if (!Building()) return;
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) throw MalformedYaml(file_, mark, "alias to an unknown anchor");
    for (const Frame& f : frames_) {
      if (f.node == it->second) {
        throw MalformedYaml(file_, mark, "alias inside the collection it names (a cycle)");
      }
    }
    Attach(it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    YamlNode* node = Add(mark, YamlNode::Kind::kScalar, tag, anchor, value);
    if (node == nullptr) return;
    node->quoted = tag == "!";
    if (!node->quoted) {
      const YAML::Node scalar(value);
      double number = 0;
      bool boolean = false;
      if (YAML::convert<double>::decode(scalar, number)) node->number = number;
      if (YAML::convert<bool>::decode(scalar, boolean)) node->boolean = boolean;
    }
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(Add(mark, YamlNode::Kind::kSequence, tag, anchor), mark);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(Add(mark, YamlNode::Kind::kMap, tag, anchor), mark);
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Frame {
    YamlNode* node;  // nullptr outside the first document
    std::string path;
    bool at_key = true;  // maps: the next node is a key
    std::string key;     // maps: the last key read
  };

  bool Building() const { return doc_.documents == 1; }

  void CountNode(const YAML::Mark& mark) {
    if (++nodes_ > kMaxYamlNodes) {
      throw InputError(Position(file_, mark.line + 1, mark.column + 1) +
                       "YAML too large: more than " + std::to_string(kMaxYamlNodes) +
                       " nodes (an aircraft file has a few hundred)");
    }
    if (!root_seen_ && doc_.documents == 2) doc_.second_document_line = mark.line + 1;
    root_seen_ = true;
  }

  // Where the next node goes, as a key path for messages.
  std::string NextPath() const {
    if (frames_.empty()) return "(top level)";
    const Frame& f = frames_.back();
    if (f.node == nullptr) return "(top level)";
    if (f.node->kind == YamlNode::Kind::kSequence) {
      return f.path + "[" + std::to_string(f.node->items.size()) + "]";
    }
    const std::string parent = f.path == "(top level)" ? "" : f.path;
    if (f.at_key) return f.path;
    return parent.empty() ? f.key : parent + "." + f.key;
  }

  // The format has no tags: `!!str 1247.379` is not a number and `!!python/...` is refused
  // before anything reads it. yaml-cpp gives "?" for no tag and "!" for a quoted scalar or the
  // non-specific tag `!`, which is told apart by the `!` at the node's position.
  void CheckTag(const YAML::Mark& mark, const std::string& tag) const {
    const std::size_t pos = static_cast<std::size_t>(mark.pos < 0 ? 0 : mark.pos);
    const bool written = pos < text_.size() && text_[pos] == '!';
    if (tag == "?" || (tag == "!" && !written)) return;
    throw InputError(file_ + ":" + std::to_string(mark.line + 1) + ": " + NextPath() +
                     ": explicit YAML tag '" + Printable(TagAsWritten(tag)) +
                     "' is not accepted (the format has no tags; write the value plainly)");
  }

  YamlNode* Add(const YAML::Mark& mark, YamlNode::Kind kind, const std::string& tag,
                YAML::anchor_t anchor, const std::string& text = "") {
    CountNode(mark);
    CheckTag(mark, tag);
    if (!Building()) return nullptr;
    YamlNode& node = doc_.nodes.emplace_back();
    node.kind = kind;
    node.text = text;  // before Attach, which takes a key's name from it
    node.line = mark.line >= 0 ? mark.line + 1 : 1;
    if (anchor != YAML::NullAnchor) anchors_[anchor] = &node;
    Attach(&node);
    return &node;
  }

  void Attach(const YamlNode* node) {
    if (frames_.empty()) {
      if (doc_.root == nullptr) doc_.root = node;
      return;
    }
    Frame& f = frames_.back();
    if (f.node == nullptr) return;
    if (f.node->kind == YamlNode::Kind::kSequence) {
      f.node->items.push_back(node);
    } else if (f.at_key) {
      f.node->pairs.push_back({node, nullptr});
      f.key = node->kind == YamlNode::Kind::kScalar ? node->text : "?";
      f.at_key = false;
    } else {
      f.node->pairs.back().value = node;
      f.at_key = true;
    }
  }

  void Open(YamlNode* node, const YAML::Mark& mark) {
    const std::string path = NextPathForOpen(node);
    frames_.push_back(Frame{node, path, true, ""});
    if (static_cast<int>(frames_.size()) > kMaxYamlDepth) {
      throw MalformedYaml(file_, mark,
                          "collections nested too deeply (more than " +
                              std::to_string(kMaxYamlDepth) + " levels; an aircraft file nests 4)");
    }
  }
  // The path of a collection just attached (Attach has moved the parent past it).
  std::string NextPathForOpen(const YamlNode* node) const {
    if (node == nullptr || frames_.empty()) return "(top level)";
    const Frame& f = frames_.back();
    if (f.node == nullptr) return "(top level)";
    const std::string parent = f.path == "(top level)" ? "" : f.path;
    if (f.node->kind == YamlNode::Kind::kSequence) {
      return f.path + "[" + std::to_string(f.node->items.size() - 1) + "]";
    }
    if (f.at_key) return parent.empty() ? f.key : parent + "." + f.key;  // a value
    return f.path;                                                       // a key
  }
  void Close() { frames_.pop_back(); }

  YamlDocument& doc_;
  const std::string& text_;
  const std::string& file_;
  std::vector<Frame> frames_;
  std::map<YAML::anchor_t, const YamlNode*> anchors_;
  std::size_t nodes_ = 0;
  long last_document_pos_ = -1;
  bool root_seen_ = false;
};

}  // namespace

YamlDocument ReadYaml(const std::string& text, const std::string& file_name) {
  CheckCharacters(text, file_name);
  YamlDocument doc;
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    TreeBuilder builder(doc, text, file_name);
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::DeepRecursion& e) {
    throw MalformedYaml(file_name, e.mark,
                        "collections nested too deeply (yaml-cpp's recursion limit)");
  } catch (const YAML::Exception& e) {
    throw MalformedYaml(file_name, e.mark, e.msg);
  }
  return doc;
}

std::string Printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (out.size() >= max_chars) return out + "...";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = Utf8Length(text, i);
    const bool c1 = n == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0;
    if (n == 0 || (n == 1 && IsControl(c))) {
      out += Hex(c);
      ++i;
    } else if (c1) {  // U+0080..U+009F, the C1 controls (0x9B starts a terminal sequence)
      out += Hex(c) + Hex(static_cast<unsigned char>(text[i + 1]));
      i += 2;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace flightsim::detail
