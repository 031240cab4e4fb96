// The `daveml` references of an aircraft file (aircraft_daveml.hpp): load the model, bind every
// input to a flight quantity or a constant, every needed output to the aircraft's quantity.
#include "aircraft_daveml.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/aircraft_schema.hpp"
#include "flightsim/daveml.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::detail {
namespace {

constexpr std::array<std::string_view, kNumFlightQuantities> kQuantityNames = {
    "airspeed", "alpha", "beta",     "mach",    "altitude", "p",
    "q",        "r",     "elevator", "aileron", "rudder",   "throttle"};

std::string Join(const std::string_view* names, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + std::string(names[i]);
  return s;
}

// The model a `daveml` key names, relative to the aircraft file; a model that cannot be read is
// an error at that key.
std::shared_ptr<const daveml::Model> LoadReferenced(const FileReader& reader, const MapReader& map,
                                                    Aircraft& ac, std::string& named) {
  const std::string key = map.Child("daveml");
  named = reader.ReadString(map.Required("daveml"), key, map.KeyLine("daveml"));
  const std::filesystem::path path =
      std::filesystem::path(reader.file()).parent_path() / std::filesystem::path(named);
  try {
    auto model = std::make_shared<const daveml::Model>(daveml::LoadModel(path.string()));
    if (model->variables.size() > static_cast<std::size_t>(kMaxModelSlots) ||
        model->stack_depth > kMaxModelStack ||
        model->lookups.size() > static_cast<std::size_t>(kMaxModelLookups)) {
      reader.Fail(map.KeyLine("daveml"), key,
                  path.string() + " has " + std::to_string(model->variables.size()) +
                      " variables, " + std::to_string(model->lookups.size()) +
                      " look-ups and a stack depth of " + std::to_string(model->stack_depth) +
                      "; an aircraft evaluates at most " + std::to_string(kMaxModelSlots) + ", " +
                      std::to_string(kMaxModelLookups) + " and " + std::to_string(kMaxModelStack));
    }
    ac.daveml_files.push_back(path.string());
    ac.files_read.push_back(path.string());
    return model;
  } catch (const InputError& e) {
    if (std::string_view(e.what()).rfind(reader.file(), 0) == 0) throw;  // our own message
    reader.Fail(map.KeyLine("daveml"), key, e.what());
  }
}

// The variable a mapping key names: by its name (the AIAA standard name) or its varID.
int VariableOf(const FileReader& reader, const daveml::Model& model, const std::string& file,
               const std::string& path, const YamlNode& key) {
  int slot = model.SlotNamed(key.text);
  if (slot < 0) slot = model.Slot(key.text);
  if (slot < 0) reader.Fail(key.line, path, file + " has no variable named '" + key.text + "'");
  return slot;
}

// A mapping value "name" or "-name" (the sign reversed): the index of name in `names`, or -1.
int Target(const YamlNode& value, const std::string_view* names, std::size_t n, double& sign) {
  if (value.kind != YamlNode::Kind::kScalar || value.number) return -1;
  std::string_view text = value.text;
  sign = 1.0;
  if (!text.empty() && text.front() == '-') {
    sign = -1.0;
    text.remove_prefix(1);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (names[i] == text) return static_cast<int>(i);
  return -1;
}

const YamlNode& MapNode(const FileReader& reader, const MapReader& map, const std::string& name) {
  const YamlNode& node = map.Required(name);
  if (node.kind != YamlNode::Kind::kMap)
    reader.Fail(node.kind == YamlNode::Kind::kNull ? map.KeyLine(name) : node.line, map.Child(name),
                "expected a map from the model's variable names, got " + Describe(node));
  return node;
}

// `inputs`: every input of the model bound, to a flight quantity (`constants_only` false) or to
// a number in the file's units.
BoundModel BindInputs(const FileReader& reader, const MapReader& map,
                      std::shared_ptr<const daveml::Model> model, const std::string& file,
                      bool constants_only) {
  BoundModel bound;
  bound.initial.reserve(model->variables.size());
  for (const daveml::Variable& v : model->variables) bound.initial.push_back(v.initial);
  const YamlNode& inputs = MapNode(reader, map, "inputs");
  std::vector<bool> mapped(model->variables.size(), false);
  for (const YamlNode::Pair& p : inputs.pairs) {
    const std::string path = map.Child("inputs") + "." + p.key->text;
    const int slot = VariableOf(reader, *model, file, path, *p.key);
    const daveml::Variable& v = model->variables[slot];
    if (!v.is_input)
      reader.Fail(p.key->line, path, "'" + p.key->text + "' is not an input of " + file);
    if (mapped[slot]) reader.Fail(p.key->line, path, "input mapped twice");
    mapped[slot] = true;
    if (p.value->kind == YamlNode::Kind::kScalar && p.value->number) {
      bound.initial[slot] = reader.ReadNumber(*p.value, path, p.key->line).value;
      continue;
    }
    double sign = 1.0;
    const int q =
        constants_only ? -1 : Target(*p.value, kQuantityNames.data(), kQuantityNames.size(), sign);
    if (q < 0)
      reader.Fail(p.value->line, path,
                  constants_only
                      ? "expected a number in " + file + "'s units '" + v.units +
                            "' (mass properties are evaluated once, at load), got " +
                            Describe(*p.value)
                      : "expected a number in " + file + "'s units or one of " +
                            Join(kQuantityNames.data(), kQuantityNames.size()) +
                            " (optionally with a leading '-'), got " + Describe(*p.value));
    bound.inputs.push_back({slot, static_cast<FlightQuantity>(q), sign / v.si_scale});
  }
  for (std::size_t i = 0; i < model->variables.size(); ++i) {
    const daveml::Variable& v = model->variables[i];
    if (v.is_input && !mapped[i])
      reader.Fail(inputs.line, map.Child("inputs"),
                  "input '" + v.name + "' of " + file + " (line " + std::to_string(v.line) +
                      ") is not mapped");
  }
  bound.model = std::move(model);
  return bound;
}

// `outputs`: model variable -> one of `names`; the first `needed` names must all be mapped.
template <std::size_t N>
std::array<OutputBinding, N> BindOutputs(const FileReader& reader, const MapReader& map,
                                         const daveml::Model& model, const std::string& file,
                                         const std::array<std::string_view, N>& names,
                                         std::size_t needed) {
  std::array<OutputBinding, N> out{};
  const YamlNode& outputs = MapNode(reader, map, "outputs");
  for (const YamlNode::Pair& p : outputs.pairs) {
    const std::string path = map.Child("outputs") + "." + p.key->text;
    const int slot = VariableOf(reader, model, file, path, *p.key);
    double sign = 1.0;
    const int k = Target(*p.value, names.data(), N, sign);
    if (k < 0)
      reader.Fail(p.value->line, path,
                  "expected one of " + Join(names.data(), N) +
                      " (optionally with a leading '-'), got " + Describe(*p.value));
    if (out[k].slot >= 0)
      reader.Fail(p.value->line, path, std::string(names[k]) + " is mapped twice");
    out[k] = {slot, sign * model.variables[slot].si_scale};
  }
  for (std::size_t k = 0; k < needed; ++k)
    if (out[k].slot < 0)
      reader.Fail(outputs.line, map.Child("outputs"),
                  "the aircraft needs " + std::string(names[k]) + ", which no output of " + file +
                      " is mapped to (needs " + Join(names.data(), needed) + ")");
  return out;
}

}  // namespace

Eigen::Vector3d ReadDavemlMassProperties(const FileReader& reader, const MapReader& map,
                                         Aircraft& ac) {
  static constexpr std::array<std::string_view, 8> kNames = {"mass", "Ixx",  "Iyy",  "Izz",
                                                             "Ixz",  "cg_x", "cg_y", "cg_z"};
  std::string file;
  std::shared_ptr<const daveml::Model> model = LoadReferenced(reader, map, ac, file);
  const BoundModel bound = BindInputs(reader, map, model, file, true);
  const std::array<OutputBinding, 8> out = BindOutputs(reader, map, *model, file, kNames, 4);
  daveml::Workspace<double> w(*model);
  w.slots = bound.initial;
  try {
    daveml::Evaluate(*model, w);
  } catch (const NoSolutionError& e) {
    reader.Fail(map.KeyLine("inputs"), map.Child("inputs"), e.what());
  }
  std::array<double, 8> v{};
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = out[k].slot < 0 ? 0.0 : out[k].scale * w.slots[out[k].slot];
  // Every output finite; the mass, moments of inertia and centre of mass within the file's own
  // ranges for `mass`, `inertia` and a `cg_from_mrc` (the same rules); the inertia's triangle
  // rules are the resolve step's.
  const auto fail = [&](std::size_t k, const std::string& must) {
    reader.Fail(
        map.KeyLine("outputs"), map.Child("outputs"),
        std::string(kNames[k]) + " from " + file + " " + must + ", got " + ExactNumber(v[k]));
  };
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) fail(k, "must be a finite number");
  const KeyRule& cg = SchemaBlock("aerodynamics.tables").Rule("cg_from_mrc");
  const KeyRule* rules[8] = {&SchemaBlock("").Rule("mass"),
                             &SchemaBlock("inertia").Rule("Ixx"),
                             &SchemaBlock("inertia").Rule("Iyy"),
                             &SchemaBlock("inertia").Rule("Izz"),
                             &SchemaBlock("inertia").Rule("Ixz"),
                             &cg,
                             &cg,
                             &cg};
  for (std::size_t k = 0; k < v.size(); ++k)
    for (const NumberCheck& c : rules[k]->checks)
      if (!c.legal.Contains(v[k])) fail(k, CheckMessage(*rules[k], c));
  ac.mass = v[0];
  ac.inertia = Inertia{v[1], v[2], v[3], v[4]};
  return Eigen::Vector3d(v[5], v[6], v[7]);
}

std::shared_ptr<const DavemlAerodynamics> ReadDavemlAerodynamics(const FileReader& reader,
                                                                 const MapReader& map,
                                                                 const Eigen::Vector3d& cg_from_mrc,
                                                                 Aircraft& ac) {
  static constexpr std::array<std::string_view, DavemlAerodynamics::kNumOutputs> kNames = {
      "CX", "CY", "CZ", "Cl", "Cm", "Cn"};
  auto aero = std::make_shared<DavemlAerodynamics>();
  std::shared_ptr<const daveml::Model> model = LoadReferenced(reader, map, ac, aero->file);
  aero->bound = BindInputs(reader, map, model, aero->file, false);
  aero->outputs = BindOutputs(reader, map, *model, aero->file, kNames, kNames.size());
  aero->cg_from_mrc = cg_from_mrc;
  return aero;
}

std::shared_ptr<const DavemlPropulsion> ReadDavemlPropulsion(const FileReader& reader,
                                                             const MapReader& map, Aircraft& ac) {
  static constexpr std::array<std::string_view, DavemlPropulsion::kNumOutputs> kNames = {
      "Fx", "Fy", "Fz", "L", "M", "N"};
  auto prop = std::make_shared<DavemlPropulsion>();
  std::shared_ptr<const daveml::Model> model = LoadReferenced(reader, map, ac, prop->file);
  prop->bound = BindInputs(reader, map, model, prop->file, false);
  prop->outputs = BindOutputs(reader, map, *model, prop->file, kNames, 1);
  return prop;
}

}  // namespace flightsim::detail
