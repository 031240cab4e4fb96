// Loop spec files (docs/cli/loop-spec.md) -> LoopSpec, through the aircraft loader's strict
// YAML reader and positioned map access (yaml_reader.hpp, aircraft_tree.hpp): one-line errors
// `FILE:LINE: KEY: ...`, unknown and duplicate keys refused, no tags.
#include <algorithm>
#include <iterator>
#include <string>

#include "aircraft_tree.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "flightsim/loop_spec.hpp"
#include "input_file.hpp"
#include "yaml_reader.hpp"

namespace flightsim {
namespace {

using detail::FileReader;
using detail::MapReader;
using detail::YamlNode;

const BlockSchema& TopSchema() {
  static const BlockSchema s{"",
                             {{"controls", KeyKind::kList, true},
                              {"outputs", KeyKind::kList, true},
                              {"feedback", KeyKind::kList, true},
                              {"controller", KeyKind::kList, true},
                              {"gusts", KeyKind::kList},
                              {"step", KeyKind::kMap}}};
  return s;
}

const BlockSchema& FeedbackSchema() {
  static const BlockSchema s{
      "feedback[]",
      {{"name", KeyKind::kString, true},
       {"gains", KeyKind::kMap, true},
       {"lag", KeyKind::kNumber, false, "0", {RangeCheck(0, 1e4)}, "s"},
       {"washout", KeyKind::kNumber, false, "0", {RangeCheck(0, 1e4)}, "s"}}};
  return s;
}

const BlockSchema& ElementSchema() {
  static const NumberCheck gain = RangeCheck(-kMaxLoopGain, kMaxLoopGain);
  static const BlockSchema s{"controller[]",
                             {{"control", KeyKind::kString, true},
                              {"feedback", KeyKind::kString, true},
                              {"kp", KeyKind::kNumber, false, "0", {gain}, "per unit of error"},
                              {"ki", KeyKind::kNumber, false, "0", {gain}, "per unit of error s"},
                              {"kd", KeyKind::kNumber, false, "0", {gain}, "s per unit of error"},
                              {"derivative_filter",
                               KeyKind::kNumber,
                               false,
                               "0.01",
                               {RangeCheck(kMinSpecTimeConstant, 1e4)},
                               "s"}}};
  return s;
}

// A lag or a washout: 0 (none), or no shorter than kMinSpecTimeConstant (the schema has checked
// [0, 1e4]).
double TimeConstant(const FileReader& reader, const MapReader& map, const std::string& key) {
  const std::optional<detail::Number> n = map.OptionalNumber(key);
  if (!n) return 0;
  if (n->value > 0 && n->value < kMinSpecTimeConstant)
    reader.Fail(map.KeyLine(key), map.Child(key),
                "must be 0 (none) or in [" + FormatNumber(kMinSpecTimeConstant) +
                    ", 10000] s, got " + FormatNumber(n->value) +
                    " (a shorter time constant is no dynamics, and makes the loop stiff)");
  return n->value;
}

// The items of a list key as (string, line), each checked against `legal` (empty: any name)
// and for repeats.
std::vector<std::string> ReadNames(const FileReader& reader, const MapReader& map,
                                   const std::string& key, const std::vector<std::string>& legal) {
  const YamlNode& node = map.Required(key);
  const int line = map.KeyLine(key);
  if (node.kind != YamlNode::Kind::kSequence || node.items.empty())
    reader.Fail(line, key, "expected a non-empty list of names, got " + detail::Describe(node));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < node.items.size(); ++i) {
    const std::string path = key + "[" + std::to_string(i) + "]";
    const YamlNode& item = *node.items[i];
    const std::string name = reader.ReadString(item, path, line);
    const int item_line = item.line > 0 ? item.line : line;
    if (!legal.empty() && std::find(legal.begin(), legal.end(), name) == legal.end()) {
      std::string list;
      for (const std::string& l : legal) list += (list.empty() ? "" : ", ") + l;
      reader.Fail(item_line, path,
                  "unknown name '" + detail::Printable(name) + "'; legal: " + list);
    }
    if (std::find(names.begin(), names.end(), name) != names.end())
      reader.Fail(item_line, path, "'" + detail::Printable(name) + "' is listed twice");
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> Legal(const char* const* begin, const char* const* end) {
  return std::vector<std::string>(begin, end);
}

}  // namespace

LoopSpec ParseLoopSpec(const std::string& text, const std::string& file_name) {
  const FileReader reader(file_name);
  const detail::YamlDocument doc = detail::ReadYaml(text, file_name);
  if (doc.root == nullptr) reader.Fail(1, "(top level)", "the file is empty, expected a loop map");
  if (doc.documents > 1)
    reader.Fail(doc.second_document_line, "(top level)",
                "expected one YAML document (one loop), got " + std::to_string(doc.documents));
  const MapReader root(reader, *doc.root, "", 0, TopSchema());
  LoopSpec spec;
  std::vector<std::string> controls =
      Legal(std::begin(kLongitudinalInputs), std::end(kLongitudinalInputs));
  controls.insert(controls.end(), std::begin(kLateralInputs), std::end(kLateralInputs));
  spec.controls = ReadNames(reader, root, "controls", controls);
  std::vector<std::string> outputs =
      Legal(std::begin(kLongitudinalOutputs), std::end(kLongitudinalOutputs));
  for (const char* s : kLateralOutputs)
    if (std::find(outputs.begin(), outputs.end(), s) == outputs.end()) outputs.push_back(s);
  spec.outputs = ReadNames(reader, root, "outputs", outputs);

  // feedback: the rows of H.
  const YamlNode& feedback = root.Required("feedback");
  if (feedback.kind != YamlNode::Kind::kSequence || feedback.items.empty())
    reader.Fail(
        root.KeyLine("feedback"), "feedback",
        "expected a non-empty list of {name, gains, lag}, got " + detail::Describe(feedback));
  if (feedback.items.size() > static_cast<std::size_t>(kMaxSpecFeedback))
    reader.Fail(root.KeyLine("feedback"), "feedback",
                std::to_string(feedback.items.size()) + " rows, more than " +
                    std::to_string(kMaxSpecFeedback) +
                    ", the cap of a spec (a flight-control loop has a handful)");
  BlockSchema gains_schema{"feedback[].gains", {}};
  for (const std::string& y : spec.outputs)
    gains_schema.keys.push_back(
        {y, KeyKind::kNumber, false, "0", {RangeCheck(-kMaxLoopGain, kMaxLoopGain)}});
  for (std::size_t i = 0; i < feedback.items.size(); ++i) {
    const std::string path = "feedback[" + std::to_string(i) + "]";
    const MapReader f(reader, *feedback.items[i], path, 0, FeedbackSchema());
    SpecFeedback row;
    row.name = reader.ReadString(f.Required("name"), f.Child("name"), f.KeyLine("name"));
    for (const SpecFeedback& other : spec.feedback)
      if (other.name == row.name)
        reader.Fail(f.KeyLine("name"), f.Child("name"),
                    "'" + detail::Printable(row.name) + "' names two feedback signals");
    const MapReader g(reader, f.Required("gains"), f.Child("gains"), f.KeyLine("gains"),
                      gains_schema);
    for (const std::string& y : spec.outputs)
      if (const std::optional<detail::Number> n = g.OptionalNumber(y))
        row.gains.push_back({y, n->value});
    if (row.gains.empty())
      reader.Fail(f.KeyLine("gains"), f.Child("gains"),
                  "needs at least one output with its gain (outputs: the list of `outputs`)");
    row.lag = TimeConstant(reader, f, "lag");
    row.washout = TimeConstant(reader, f, "washout");
    spec.feedback.push_back(row);
  }

  // controller: the nonzero elements of J.
  const YamlNode& controller = root.Required("controller");
  if (controller.kind != YamlNode::Kind::kSequence || controller.items.empty())
    reader.Fail(root.KeyLine("controller"), "controller",
                "expected a non-empty list of {control, feedback, kp, ki, kd, derivative_filter}, "
                "got " +
                    detail::Describe(controller));
  for (std::size_t i = 0; i < controller.items.size(); ++i) {
    const std::string path = "controller[" + std::to_string(i) + "]";
    const MapReader e(reader, *controller.items[i], path, 0, ElementSchema());
    SpecElement el;
    el.control = reader.ReadString(e.Required("control"), e.Child("control"), e.KeyLine("control"));
    if (std::find(spec.controls.begin(), spec.controls.end(), el.control) == spec.controls.end())
      reader.Fail(e.KeyLine("control"), e.Child("control"),
                  "'" + detail::Printable(el.control) + "' is not one of `controls`");
    el.feedback =
        reader.ReadString(e.Required("feedback"), e.Child("feedback"), e.KeyLine("feedback"));
    if (std::none_of(spec.feedback.begin(), spec.feedback.end(),
                     [&](const SpecFeedback& f) { return f.name == el.feedback; }))
      reader.Fail(e.KeyLine("feedback"), e.Child("feedback"),
                  "'" + detail::Printable(el.feedback) + "' is not the name of a `feedback` row");
    for (const SpecElement& other : spec.controller)
      if (other.control == el.control && other.feedback == el.feedback)
        reader.Fail(e.line(), path,
                    "a second element for " + el.control + " <- " + el.feedback +
                        " (give each element of J once)");
    for (auto [key, member] : {std::pair{"kp", &SpecElement::kp}, std::pair{"ki", &SpecElement::ki},
                               std::pair{"kd", &SpecElement::kd},
                               std::pair{"derivative_filter", &SpecElement::derivative_filter}})
      if (const std::optional<detail::Number> n = e.OptionalNumber(key)) el.*member = n->value;
    spec.controller.push_back(el);
  }
  for (const std::string& c : spec.controls)
    if (std::none_of(spec.controller.begin(), spec.controller.end(),
                     [&](const SpecElement& e) { return e.control == c; }))
      reader.Fail(root.KeyLine("controller"), "controller",
                  "no element drives control '" + c + "' of `controls`");

  if (root.Has("gusts")) spec.gusts = ReadNames(reader, root, "gusts", {"w_g", "v_g"});

  // step: the reference step of each feedback signal, by name.
  spec.step.assign(spec.feedback.size(), 0.0);
  if (root.Has("step")) {
    BlockSchema step_schema{"step", {}};
    for (const SpecFeedback& f : spec.feedback)
      step_schema.keys.push_back({f.name, KeyKind::kNumber, false, "0", {RangeCheck(-1e3, 1e3)}});
    const MapReader step(reader, root.Required("step"), "step", root.KeyLine("step"), step_schema);
    for (std::size_t i = 0; i < spec.feedback.size(); ++i)
      if (const std::optional<detail::Number> n = step.OptionalNumber(spec.feedback[i].name))
        spec.step[i] = n->value;
  }
  return spec;
}

LoopSpec LoadLoopSpec(const std::string& path) {
  LoopSpec spec =
      ParseLoopSpec(detail::ReadInputFile(path, {"loop spec file", "a", detail::kMaxYamlFileBytes,
                                                 "a loop spec is a few kB of YAML"}),
                    path);
  spec.files_read = {path};
  return spec;
}

}  // namespace flightsim
