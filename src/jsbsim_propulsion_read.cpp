// JSBSim's <propulsion> block: engines, thrusters and tanks (src/jsbsim_propulsion_read.hpp).
#include "jsbsim_propulsion_read.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "flightsim/errors.hpp"
#include "jsbsim_units.hpp"

namespace flightsim::jsbsim {
namespace {

namespace fs = std::filesystem;

constexpr double kDefaultTankCapacityLbs = 0.00001;  // FGTank's default capacity

[[noreturn]] void Fail(const std::string& file, const xml::Element& e, const std::string& what) {
  throw InputError(file + ":" + std::to_string(e.line) + ": " + e.name + ": " + what);
}

struct Document {
  std::string path;
  std::unique_ptr<xml::Element> root;
};

Document ReadDocument(const std::string& path, const std::string& file, const xml::Element& at) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(file, at, "cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) Fail(file, at, "cannot read '" + path + "'");
  return {path, xml::ReadTree(text.str(), path)};
}

// The definition an <engine> or <thruster> element names: its file (found in `folders`) or, with
// no file attribute, the element itself (FGModelLoader::Open). `what` names it in messages.
struct Definition {
  Document document;                   // empty when inline
  const xml::Element* root = nullptr;  // the definition's element (turbine_engine, direct, ...)
  std::string file;                    // the file `root` is in, for messages
};

Definition Resolve(const xml::Element& e, const std::string& file,
                   const std::vector<std::string>& folders, const char* const* kinds,
                   const char* what) {
  Definition d;
  const std::string* name = e.Attribute("file");
  if (name == nullptr) {
    for (const char* const* k = kinds; *k != nullptr; ++k)
      if (const xml::Element* c = e.Child(*k)) {
        d.root = c;
        d.file = file;
        return d;
      }
    Fail(file, e, std::string("no file attribute and no ") + what + " definition inside");
  }
  const std::optional<std::string> path = FindEngineFile(*name, folders);
  if (!path) {
    std::string looked;
    for (const std::string& f : folders) looked += (looked.empty() ? "" : ", ") + f;
    Fail(file, e, std::string(what) + " file '" + *name + "' not found (looked in " + looked + ")");
  }
  d.document = ReadDocument(*path, file, e);
  d.root = d.document.root.get();
  d.file = *path;
  return d;
}

std::vector<double> Numbers(const std::string& text, const std::string& file,
                            const xml::Element& e) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    const std::optional<double> v = xml::ParseNumber(token);
    if (!v) Fail(file, e, "'" + token + "' is not a number");
    out.push_back(*v);
  }
  return out;
}

// A <function name=NAME> of an engine file holding one <table> of velocities/mach and
// atmosphere/density-altitude (every turbine of JSBSim 1.3.3's fleet but two); FGTable's lookup.
EngineTable ReadEngineTable(const xml::Element& function, const std::string& file) {
  const xml::Element* table = nullptr;
  for (const auto& c : function.children) {
    if (c->name == "description") continue;
    if (c->name != "table" || table != nullptr)
      Fail(file, *c,
           "flightsim reads an engine function that is one <table> of velocities/mach and "
           "atmosphere/density-altitude, not <" +
               c->name + ">");
    table = c.get();
  }
  if (table == nullptr) Fail(file, function, "holds no <table>");
  EngineTable t;
  t.table.name = file + ":" + std::to_string(table->line) + " " +
                 (function.Attribute("name") ? *function.Attribute("name") : "table");
  const xml::Element* row = nullptr;
  const xml::Element* column = nullptr;
  const xml::Element* data = nullptr;
  for (const auto& c : table->children) {
    if (c->name == "independentVar") {
      const std::string* lookup = c->Attribute("lookup");
      const std::string l = lookup ? *lookup : "row";
      if (l == "row" && row == nullptr) {
        row = c.get();
      } else if (l == "column" && column == nullptr) {
        column = c.get();
      } else {
        Fail(file, *c,
             "lookup '" + l +
                 "': flightsim reads engine tables of one or two variables (row, "
                 "column)");
      }
    } else if (c->name == "tableData") {
      if (data != nullptr) Fail(file, *c, "a second tableData (3-D engine tables not read)");
      data = c.get();
    }
  }
  if (row == nullptr || data == nullptr)
    Fail(file, *table, "needs an independentVar and tableData");
  for (const xml::Element* v : {row, column}) {
    if (v == nullptr) continue;
    const std::string property = xml::Trim(v->text);
    if (property == "velocities/mach") {
      t.inputs.push_back(EngineTableInput::kMach);
    } else if (property == "atmosphere/density-altitude") {
      t.inputs.push_back(EngineTableInput::kDensityAltitudeFt);
    } else {
      Fail(file, *v,
           "property '" + property +
               "': flightsim's engine tables read velocities/mach and "
               "atmosphere/density-altitude only");
    }
    t.table.axes.push_back({property, {}, Extrapolation::kHold, Extrapolation::kHold});
  }
  // tableData: 1-D "x y" per line; 2-D a first line of column breakpoints, then "row v1 v2 ...".
  std::istringstream lines(data->text);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(lines, line)) {
    std::vector<double> numbers = Numbers(line, file, *data);
    if (!numbers.empty()) rows.push_back(std::move(numbers));
  }
  std::size_t first = 0;
  if (column != nullptr) {
    if (rows.empty()) Fail(file, *data, "is empty");
    t.table.axes[1].breakpoints = rows[0];
    first = 1;
  }
  const std::size_t width = column != nullptr ? t.table.axes[1].breakpoints.size() + 1 : 2;
  for (std::size_t r = first; r < rows.size(); ++r) {
    if (rows[r].size() != width)
      Fail(file, *data,
           "row " + std::to_string(r + 1) + " has " + std::to_string(rows[r].size()) +
               " numbers, its breakpoints need " + std::to_string(width));
    t.table.axes[0].breakpoints.push_back(rows[r][0]);
    t.table.values.insert(t.table.values.end(), rows[r].begin() + 1, rows[r].end());
  }
  const std::string problem = TableProblem(t.table);
  if (!problem.empty()) Fail(file, *data, problem);
  return t;
}

double Plain(const xml::Element& parent, const char* child, double fallback,
             const std::string& file) {
  const xml::Element* c = parent.Child(child);
  if (c == nullptr) return fallback;
  const std::optional<double> v = xml::ParseNumber(xml::Trim(c->text));
  if (!v) Fail(file, *c, "expected one number, got '" + xml::Trim(c->text) + "'");
  return *v;
}

// FGTurbine::Load (src/models/propulsion/FGTurbine.cpp).
TurbineEngine ReadTurbine(const xml::Element& e, const std::string& file) {
  TurbineEngine t;
  t.mil_thrust = ChildValueInSi(e, "milthrust", Quantity::kForce, t.mil_thrust, file);
  t.max_thrust = ChildValueInSi(e, "maxthrust", Quantity::kForce, t.max_thrust, file);
  t.bleed = Plain(e, "bleed", 0.0, file);
  t.idle_n2 = Plain(e, "idlen2", t.idle_n2, file);
  t.max_n2 = Plain(e, "maxn2", t.max_n2, file);
  const int augmented = static_cast<int>(Plain(e, "augmented", 0.0, file));
  const int aug_method = static_cast<int>(Plain(e, "augmethod", 0.0, file));
  t.augments_at_full_throttle = augmented == 1 && aug_method == 1;
  const xml::Element* idle = nullptr;
  const xml::Element* mil = nullptr;
  const xml::Element* aug = nullptr;
  for (const auto& c : e.children) {
    if (c->name != "function") continue;
    const std::string* name = c->Attribute("name");
    if (name == nullptr) continue;
    if (*name == "IdleThrust") idle = c.get();
    if (*name == "MilThrust") mil = c.get();
    if (*name == "AugThrust") aug = c.get();
  }
  // JSBSim dereferences these lookups without a check (FGTurbine::Run): a file without them
  // cannot run there either.
  if (idle == nullptr) Fail(file, e, "no <function name=\"IdleThrust\">");
  if (mil == nullptr) Fail(file, e, "no <function name=\"MilThrust\">");
  t.idle_thrust = ReadEngineTable(*idle, file);
  t.mil_thrust_table = ReadEngineTable(*mil, file);
  if (t.augments_at_full_throttle) {
    if (aug == nullptr)
      Fail(file, e, "augmented with augmethod 1 but no <function name=\"AugThrust\">");
    t.aug_thrust = ReadEngineTable(*aug, file);
  }
  return t;
}

// FGThruster's constructor: location and orient (or pointing) of the <thruster> element.
Thruster ReadThrusterPlacement(const xml::Element& thruster, const std::string& file) {
  Thruster t;
  if (const xml::Element* loc = thruster.Child("location")) {
    t.location_S = LocationInSi(*loc, file);
  } else {
    Fail(file, thruster, "no <location> (JSBSim: \"No thruster location found\")");
  }
  if (const xml::Element* pointing = thruster.Child("pointing")) {
    const Vector3<double> p = TripletInSi(*pointing, Quantity::kAngleRad, file);
    if (!(p.norm() > 0.0)) Fail(file, *pointing, "is the zero vector");
    t.direction_B = p;  // FGThruster: mT's first column, taken as given
  } else if (const xml::Element* orient = thruster.Child("orient")) {
    // FGForce::UpdateCustomTransformMatrix: the first column of mT.
    const Vector3<double> a = TripletInSi(*orient, Quantity::kAngleRad, file);  // roll, pitch, yaw
    t.direction_B = Vector3<double>(std::cos(a.y()) * std::cos(a.z()),
                                    std::cos(a.y()) * std::sin(a.z()), -std::sin(a.y()));
  }
  return t;
}

constexpr const char* kEngineKinds[] = {"piston_engine", "turbine_engine",  "turboprop_engine",
                                        "rocket_engine", "electric_engine", "brushless_dc_motor",
                                        nullptr};
constexpr const char* kThrusterKinds[] = {"propeller", "nozzle", "rotor", "direct", nullptr};

bool IsOneOf(const std::string& name, const char* const* kinds) {
  for (const char* const* k = kinds; *k != nullptr; ++k)
    if (name == *k) return true;
  return false;
}

TankMass ReadTank(const xml::Element& e, const std::string& file, std::optional<double> fuel) {
  const std::string* type = e.Attribute("type");
  if (type == nullptr || (*type != "FUEL" && *type != "OXIDIZER"))
    Fail(file, e, "type '" + (type ? *type : std::string()) + "': legal FUEL, OXIDIZER");
  if (const xml::Element* grain = e.Child("grain_config"))
    Fail(file, *grain, "solid-propellant tanks are not modelled by flightsim");
  TankMass t;
  t.line = e.line;
  if (const std::string* name = e.Attribute("name")) t.name = *name;
  const xml::Element* loc = e.Child("location");
  if (loc == nullptr) Fail(file, e, "no <location>");
  t.location_S = LocationInSi(*loc, file);
  const double lbs = SiPerInternalUnit(Quantity::kWeight);
  t.capacity =
      ChildValueInSi(e, "capacity", Quantity::kWeight, kDefaultTankCapacityLbs * lbs, file);
  t.mass = ChildValueInSi(e, "contents", Quantity::kWeight, 0.0, file);
  if (t.capacity == 0.0) {  // FGTank: "Tank capacity must not be zero", reset, emptied
    t.capacity = kDefaultTankCapacityLbs * lbs;
    t.mass = 0.0;
  }
  if (!(t.capacity > 0.0)) Fail(file, e, "capacity must be > 0");
  if (!(t.mass >= 0.0) || t.mass > t.capacity)
    Fail(file, e,
         "contents " + FormatNumber(t.mass / lbs) + " LBS outside [0, capacity " +
             FormatNumber(t.capacity / lbs) + " LBS]");
  if (fuel) t.mass = *fuel * t.capacity;
  return t;
}

}  // namespace

std::vector<std::string> EngineSearchFolders(const std::string& aircraft_file,
                                             const std::string& engine_dir) {
  const fs::path aircraft_dir = fs::path(aircraft_file).parent_path();
  std::vector<std::string> folders;
  for (const char* d : {"Engines", "engines", "Engine", "engine"})
    folders.push_back((aircraft_dir / d).string());
  folders.push_back(engine_dir.empty()
                        ? (aircraft_dir / ".." / ".." / "engine").lexically_normal().string()
                        : engine_dir);
  return folders;
}

std::optional<std::string> FindEngineFile(const std::string& name,
                                          const std::vector<std::string>& folders) {
  if (fs::path(name).is_absolute()) {
    std::string full = name;
    if (fs::path(full).extension() != ".xml") full += ".xml";
    if (fs::is_regular_file(full)) return full;
    return std::nullopt;
  }
  for (const std::string& folder : folders) {
    fs::path full = fs::path(folder) / name;
    if (full.extension() != ".xml") full += ".xml";  // CheckPathName
    std::error_code ec;
    if (fs::is_regular_file(full, ec)) return full.string();
  }
  return std::nullopt;
}

PropulsionRead ReadPropulsion(const xml::Element& propulsion, const std::string& aircraft_file,
                              std::optional<double> fuel, const std::string& engine_dir) {
  if (fuel && !(*fuel >= 0.0 && *fuel <= 1.0))
    throw InputError(aircraft_file + ": fuel: " + FormatNumber(*fuel) + " outside [0, 1]");
  const std::vector<std::string> folders = EngineSearchFolders(aircraft_file, engine_dir);
  PropulsionRead out;
  for (const auto& c : propulsion.children) {
    if (c->name == "tank") out.tanks.push_back(ReadTank(*c, aircraft_file, fuel));
    if (c->name != "engine") continue;
    const xml::Element& e = *c;
    EngineSource source;
    source.line = e.line;
    for (const auto& f : e.children) {
      if (f->name != "feed") continue;
      const std::optional<double> tank = xml::ParseNumber(xml::Trim(f->text));
      if (!tank || *tank < 0 || *tank != std::floor(*tank))
        Fail(aircraft_file, *f,
             "expected a tank number (0, 1, ...), got '" + xml::Trim(f->text) + "'");
      source.feed.push_back(static_cast<int>(*tank));
    }
    const xml::Element* thruster = e.Child("thruster");
    if (thruster == nullptr)
      Fail(aircraft_file, e, "no <thruster> (JSBSim: \"No thruster definition supplied\")");
    const Definition engine = Resolve(e, aircraft_file, folders, kEngineKinds, "engine");
    const Definition thrust =
        Resolve(*thruster, aircraft_file, folders, kThrusterKinds, "thruster");
    if (e.Attribute("file")) source.engine_file = engine.file;
    if (thruster->Attribute("file")) source.thruster_file = thrust.file;
    if (!IsOneOf(engine.root->name, kEngineKinds))
      Fail(engine.file, *engine.root,
           "not a JSBSim engine (legal piston_engine, turbine_engine, "
           "turboprop_engine, rocket_engine, electric_engine)");
    if (engine.root->name != "turbine_engine")
      Fail(engine.file, *engine.root,
           "this engine kind is not supported by flightsim yet "
           "(turbine_engine is)");
    if (!IsOneOf(thrust.root->name, kThrusterKinds))
      Fail(thrust.file, *thrust.root,
           "not a JSBSim thruster (legal direct, propeller, nozzle, rotor)");
    if (thrust.root->name != "direct")
      Fail(thrust.file, *thrust.root, "a turbine_engine drives a direct thruster in flightsim");
    Engine engine_model;
    if (const std::string* name = engine.root->Attribute("name")) engine_model.name = *name;
    engine_model.turbine = ReadTurbine(*engine.root, engine.file);
    engine_model.thruster = ReadThrusterPlacement(*thruster, aircraft_file);
    out.propulsion.engines.push_back(std::move(engine_model));
    out.sources.push_back(std::move(source));
  }
  return out;
}

}  // namespace flightsim::jsbsim
