// States files of LoadsAt (docs/cli/loads.md) -> LoadsState, through the aircraft loader's
// strict YAML reader (JSON is YAML's flow style) and positioned map access (yaml_reader.hpp,
// aircraft_tree.hpp): one-line errors `FILE:LINE: states[I].KEY: ...`, unknown and duplicate
// keys refused.
#include <cmath>
#include <string>
#include <vector>

#include "aircraft_tree.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "input_file.hpp"
#include "yaml_reader.hpp"

namespace flightsim {
namespace {

using detail::FileReader;
using detail::MapReader;
using detail::YamlNode;

const BlockSchema& TopSchema() {
  static const BlockSchema s{"", {{"states", KeyKind::kList, true}}};
  return s;
}

// Ranges: what any air an aircraft flies in, and any state of its tables, lies inside; the
// models themselves clamp their tables.
const BlockSchema& StateSchema() {
  static const double kPi = std::acos(-1.0);
  static const BlockSchema s{
      "states[]",
      {{"altitude", KeyKind::kNumber, true, "", {RangeCheck(-1e3, 1e5)}, "m"},
       {"density_altitude", KeyKind::kNumber, true, "", {RangeCheck(-1e4, 1e5)}, "m"},
       {"temperature", KeyKind::kNumber, true, "", {RangeCheck(0, 1e3, true)}, "K"},
       {"pressure", KeyKind::kNumber, true, "", {RangeCheck(0, 2e5, true)}, "Pa"},
       {"density", KeyKind::kNumber, true, "", {RangeCheck(0, 10, true)}, "kg/m^3"},
       {"speed_of_sound", KeyKind::kNumber, true, "", {RangeCheck(0, 1e3, true)}, "m/s"},
       {"uvw", KeyKind::kVector3, true, "", {RangeCheck(-1e4, 1e4)}, "m/s"},
       {"pqr", KeyKind::kVector3, true, "", {RangeCheck(-1e2, 1e2)}, "rad/s"},
       {"euler", KeyKind::kVector3, false, "", {RangeCheck(-2 * kPi, 2 * kPi)}, "rad"},
       {"alphadot", KeyKind::kNumber, true, "", {RangeCheck(-1e2, 1e2)}, "rad/s"},
       {"elevator", KeyKind::kNumber, true, "", {RangeCheck(-kPi, kPi)}, "rad"},
       {"aileron", KeyKind::kNumber, true, "", {RangeCheck(-kPi, kPi)}, "rad"},
       {"rudder", KeyKind::kNumber, true, "", {RangeCheck(-kPi, kPi)}, "rad"},
       {"throttle", KeyKind::kNumber, true, "", {RangeCheck(0, 1)}, ""}}};
  return s;
}

}  // namespace

std::vector<LoadsState> LoadLoadsStates(const std::string& path) {
  const std::string text = detail::ReadInputFile(
      path, {"states file", "a", detail::kMaxYamlFileBytes, "a states file is under 1 MB of JSON"});
  const FileReader reader(path);
  const detail::YamlDocument doc = detail::ReadYaml(text, path);
  if (doc.root == nullptr)
    reader.Fail(1, "(top level)", "the file is empty, expected {\"states\": [...]}");
  if (doc.documents > 1)
    reader.Fail(doc.second_document_line, "(top level)",
                "expected one document, got " + std::to_string(doc.documents));
  const MapReader root(reader, *doc.root, "", 0, TopSchema());
  const YamlNode& list = root.Required("states");
  if (list.kind != YamlNode::Kind::kSequence || list.items.empty())
    reader.Fail(root.KeyLine("states"), "states",
                "expected a non-empty list of states, got " + detail::Describe(list));
  const BlockSchema& schema = StateSchema();
  std::vector<LoadsState> states;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const MapReader m(reader, *list.items[i], "states[" + std::to_string(i) + "]", 0, schema);
    const auto number = [&m](const char* key) { return m.RequiredNumber(key).value; };
    const auto vector = [&](const char* key) {
      return reader.ReadVector3(m.Required(key), m.Child(key), m.KeyLine(key), schema.Rule(key));
    };
    LoadsState s;
    s.ambient = {number("altitude"), number("density_altitude"), number("temperature"),
                 number("pressure"), number("density"),          number("speed_of_sound")};
    s.v_B = vector("uvw");
    if (s.v_B.norm() <= 0)
      reader.Fail(m.KeyLine("uvw"), m.Child("uvw"), "must have a nonzero airspeed, got [0, 0, 0]");
    s.w_B = vector("pqr");
    if (m.Has("euler")) s.euler = vector("euler");
    s.u << number("elevator"), number("aileron"), number("rudder"), number("throttle");
    s.alphadot = number("alphadot");
    states.push_back(s);
  }
  return states;
}

}  // namespace flightsim
