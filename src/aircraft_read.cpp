// Step 2 of the loader (aircraft_read.hpp): every block of the file through its schema table.
// Key names, defaults and ranges live in src/aircraft_schema.cpp; what is here is the shape
// of the blocks (lists, sub-blocks, choices), read in the file format's order.
#include "aircraft_read.hpp"

#include <initializer_list>

#include "aircraft_daveml.hpp"
#include "aircraft_tables.hpp"
#include "jsbsim_aircraft_read.hpp"

namespace flightsim::detail {
namespace {

// A block that takes its numbers from a model (`daveml`, `tables`) refuses the keys that would
// give them twice.
void RefuseWith(const FileReader& reader, const MapReader& map, const char* model,
                std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (map.Has(key))
      reader.Fail(map.KeyLine(key), map.Child(key),
                  "not allowed with " + map.Child(model) + " (the model gives it)");
}

// The engines list of a propulsion block.
std::vector<Engine> ReadEngines(const FileReader& reader, const MapReader& map) {
  std::vector<Engine> out;
  const YamlNode& engines = map.Required("engines");
  const int engines_line =
      engines.kind == YamlNode::Kind::kNull ? map.KeyLine("engines") : engines.line;
  if (engines.kind != YamlNode::Kind::kSequence) {
    reader.Fail(
        engines_line, "propulsion.engines",
        "expected a list of engines {max_thrust, position, angle}, got " + Describe(engines));
  }
  const BlockSchema& engine_block = SchemaBlock("propulsion.engines[]");
  for (std::size_t i = 0; i < engines.items.size(); ++i) {
    const MapReader e(reader, *engines.items[i], "propulsion.engines[" + std::to_string(i) + "]", 0,
                      engine_block);
    Engine engine;
    e.ReadNumbers(engine);
    engine.position = reader.ReadVector3(e.Required("position"), e.Child("position"),
                                         e.KeyLine("position"), engine_block.Rule("position"));
    out.push_back(engine);
  }
  return out;
}

// Keys of a DAVE-ML reference given without its `daveml`.
void RefuseMappingWithoutDaveml(const FileReader& reader, const MapReader& map) {
  for (const char* key : {"inputs", "outputs"})
    if (map.Has(key))
      reader.Fail(map.KeyLine(key), map.Child(key),
                  "needs " + map.Child("daveml") + " (the model whose variables it maps)");
}

Propulsion ReadPropulsion(const FileReader& reader, const MapReader& root, Aircraft& ac) {
  const MapReader map = root.SubMap("propulsion");
  Propulsion prop;
  if (map.Has("daveml")) {
    RefuseWith(reader, map, "daveml",
               {"engines", "density_exponent", "speed_exponent", "reference_speed"});
    prop.daveml = ReadDavemlPropulsion(reader, map, ac);
  } else {
    RefuseMappingWithoutDaveml(reader, map);
    prop.engines = ReadEngines(reader, map);
    map.ReadNumbers(prop);
  }
  if (const YamlNode* h = map.Find("angular_momentum")) {
    prop.angular_momentum =
        reader.ReadVector3(*h, "propulsion.angular_momentum", map.KeyLine("angular_momentum"),
                           map.block().Rule("angular_momentum"));
  }
  return prop;
}

Aerodynamics ReadAerodynamics(const FileReader& reader, const MapReader& root,
                              const Eigen::Vector3d& cg_from_mrc, Aircraft& ac) {
  const MapReader map = root.SubMap("aerodynamics");
  Aerodynamics aero;
  if (map.Has("tables")) {
    RefuseWith(reader, map, "tables",
               {"daveml", "inputs", "outputs", "reference_mach", "from_configuration", "lift",
                "drag", "pitch", "side", "roll", "yaw"});
    aero.tables = ReadAerodynamicTables(reader, map);
  } else if (map.Has("daveml")) {
    RefuseWith(
        reader, map, "daveml",
        {"reference_mach", "from_configuration", "lift", "drag", "pitch", "side", "roll", "yaw"});
    aero.daveml = ReadDavemlAerodynamics(reader, map, cg_from_mrc, ac);
  } else {
    RefuseMappingWithoutDaveml(reader, map);
  }
  ReadAerodynamicTerms(map, aero);
  map.ReadNumbers(aero);
  if (const YamlNode* flag = map.Find("from_configuration")) {
    reader.ReadBool(*flag, map.Child("from_configuration"), map.KeyLine("from_configuration"));
  }
  return aero;
}

Configuration ReadConfiguration(const MapReader& root) {
  const MapReader map = root.SubMap("configuration");
  Configuration k;
  map.ReadNumbers(k);
  map.SubMap("wing_body").ReadNumbers(k.wing_body);
  map.SubMap("horizontal_tail").ReadNumbers(k.horizontal_tail);
  if (map.Has("vertical_tail")) {
    VerticalTail vt;
    map.SubMap("vertical_tail").ReadNumbers(vt);
    k.vertical_tail = vt;
  }
  if (map.Has("propulsion")) map.SubMap("propulsion").ReadNumbers(k.propulsion);
  // A drag or Mach block given replaces the aerodynamics' terms: what it leaves out is 0.
  if (map.Has("drag")) {
    k.CDa = 0.0;
    k.K = 0.0;
    map.SubMap("drag").ReadNumbers(k);
  }
  if (map.Has("mach")) {
    k.CLM = k.CDM = k.CmM = 0.0;
    map.SubMap("mach").ReadNumbers(k);
  }
  return k;
}

ControlLimits ReadControls(const MapReader& root) {
  ControlLimits limits;
  const MapReader map = root.SubMap("controls");
  const struct {
    const char* name;
    ControlLimit* limit;
  } controls[] = {{"elevator", &limits.elevator},
                  {"aileron", &limits.aileron},
                  {"rudder", &limits.rudder},
                  {"throttle", &limits.throttle}};
  for (const auto& c : controls) {
    if (map.Has(c.name)) map.SubMap(c.name).ReadNumbers(*c.limit);
  }
  return limits;
}

FlyingQualities ReadFlyingQualities(const FileReader& reader, const MapReader& root) {
  const MapReader map = root.SubMap("flying_qualities");
  FlyingQualities fq;
  fq.aircraft_class =
      1 + static_cast<int>(ReadChoice(reader, map, "class", {"I", "II", "III", "IV"},
                                      "I, II, III, IV (MIL-F-8785C)"));
  const std::vector<std::string> categories = {"A", "B", "C"};
  fq.category = categories[ReadChoice(reader, map, "category", categories,
                                      "A, B, C (MIL-F-8785C flight phase)")][0];
  return fq;
}

Condition ReadCondition(const MapReader& root) {
  Condition cond;
  root.SubMap("condition").ReadNumbers(cond);
  return cond;
}

StabilityDerivatives ReadStabilityDerivatives(const MapReader& root) {
  const MapReader map = root.SubMap("stability_derivatives");
  StabilityDerivatives sd;
  map.SubMap("condition").ReadNumbers(sd);
  map.ReadNumbers(sd);
  for (const char* block : {"longitudinal", "lateral", "control"}) {
    if (map.Has(block)) map.SubMap(block).ReadNumbers(sd);
  }
  return sd;
}

}  // namespace

std::size_t ReadChoice(const FileReader& reader, const MapReader& map, const std::string& key,
                       const std::vector<std::string>& choices, const std::string& what) {
  const YamlNode& node = map.Required(key);
  const std::string value = reader.ReadString(node, map.Child(key), map.KeyLine(key));
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (value == choices[i]) return i;
  }
  const int line = node.kind == YamlNode::Kind::kNull ? map.KeyLine(key) : node.line;
  reader.Fail(line, map.Child(key), "must be one of " + what + ", got " + Printable(value));
}

void ReadAerodynamicTerms(const MapReader& aerodynamics, Aerodynamics& out) {
  for (const char* block : {"lift", "drag", "pitch", "side", "roll", "yaw"}) {
    if (aerodynamics.Has(block)) aerodynamics.SubMap(block).ReadNumbers(out);
  }
}

Aircraft ReadAircraftBlocks(const FileReader& reader, const MapReader& root,
                            std::vector<std::string>& warnings) {
  Aircraft ac;
  if (root.Has("jsbsim")) {
    // The JSBSim file gives the airframe; the YAML file names it and adds the rest.
    for (const char* key : {"mass", "inertia", "mass_properties", "geometry", "propulsion",
                            "aerodynamics", "configuration", "stability_derivatives"})
      if (root.Has(key))
        reader.Fail(root.KeyLine(key), key, "not allowed with jsbsim (the JSBSim file gives it)");
    LoadedAircraft loaded = ReadJsbsimReference(reader, root.SubMap("jsbsim"));
    ac = std::move(loaded.aircraft);
    warnings = std::move(loaded.warnings);
  }
  ac.name = reader.ReadString(root.Required("name"), "name", root.KeyLine("name"));
  if (const YamlNode* source = root.Find("source")) {
    ac.source = reader.ReadString(*source, "source", root.KeyLine("source"));
  }
  if (root.Has("jsbsim")) {
    if (root.Has("controls")) ac.controls = ReadControls(root);
    if (root.Has("flying_qualities")) ac.flying_qualities = ReadFlyingQualities(reader, root);
    if (root.Has("condition")) ac.condition = ReadCondition(root);
    return ac;
  }
  root.ReadNumbers(ac);
  // mass and inertia, or mass_properties from a DAVE-ML model.
  Eigen::Vector3d cg_from_mrc = Eigen::Vector3d::Zero();
  if (root.Has("mass_properties")) {
    for (const char* key : {"mass", "inertia"})
      if (root.Has(key))
        reader.Fail(root.KeyLine(key), key,
                    "not allowed with mass_properties (the model gives it)");
    cg_from_mrc = ReadDavemlMassProperties(reader, root.SubMap("mass_properties"), ac);
  } else {
    if (!root.Has("mass")) root.FailMissing("mass");
    root.SubMap("inertia").ReadNumbers(ac.inertia);
  }
  root.SubMap("geometry").ReadNumbers(ac.geometry);
  if (root.Has("propulsion")) ac.propulsion = ReadPropulsion(reader, root, ac);
  if (root.Has("configuration")) ac.configuration = ReadConfiguration(root);
  if (root.Has("aerodynamics")) ac.aerodynamics = ReadAerodynamics(reader, root, cg_from_mrc, ac);
  if (root.Has("controls")) ac.controls = ReadControls(root);
  if (root.Has("flying_qualities")) ac.flying_qualities = ReadFlyingQualities(reader, root);
  if (root.Has("stability_derivatives")) ac.stability_derivatives = ReadStabilityDerivatives(root);
  if (root.Has("condition")) ac.condition = ReadCondition(root);
  return ac;
}

}  // namespace flightsim::detail
