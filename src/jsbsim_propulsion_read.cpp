// JSBSim's <propulsion> block: engines, thrusters and tanks (src/jsbsim_propulsion_read.hpp).
#include "jsbsim_propulsion_read.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <utility>

#include "flightsim/errors.hpp"
#include "input_file.hpp"
#include "jsbsim_engine_elements.hpp"
#include "jsbsim_program.hpp"
#include "jsbsim_turboprop_read.hpp"
#include "jsbsim_units.hpp"

namespace flightsim::jsbsim {
namespace {

namespace fs = std::filesystem;

constexpr double kDefaultTankCapacityLbs = 0.00001;  // FGTank's default capacity

struct Document {
  std::string path;
  std::unique_ptr<xml::Element> root;
};

Document ReadDocument(const std::string& path, const std::string& file, const xml::Element& at) {
  std::string text;
  try {
    text = detail::ReadInputFile(path, {"JSBSim engine or thruster file", "a", xml::kMaxFileBytes,
                                        "an engine file is a few kB of XML"});
  } catch (const InputError& e) {
    Fail(file, at, e.what());
  }
  return {path, xml::ReadTree(text, path)};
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

// FGTurbine::Load (src/models/propulsion/FGTurbine.cpp).
TurbineEngine ReadTurbine(const xml::Element& e, const std::string& file,
                          const DeclaredProperties& declared) {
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
  t.idle_thrust = ReadEngineTable(*idle, file, declared);
  if (mil == nullptr) Fail(file, e, "no <function name=\"MilThrust\">");
  t.mil_thrust_table = ReadEngineTable(*mil, file, declared);
  if (t.augments_at_full_throttle) {
    if (aug == nullptr)
      Fail(file, e, "augmented with augmethod 1 but no <function name=\"AugThrust\">");
    t.aug_thrust = ReadEngineTable(*aug, file, declared);
  }
  return t;
}

constexpr double kStandardPressure = 101320.73;  // FGPiston's standard_pressure

// FGPiston's constructor's supercharger (src/models/propulsion/FGPiston.cpp): <numboostspeeds>
// and the values of each speed, then its checks. A speed with ratedboost or ratedpower <= 0,
// ratedaltitude < 0 or below the previous speed's is dropped as JSBSim drops it (BoostSpeeds one
// less, the checks stopped there; the speed keeps FGPiston's defaults): the Boeing 314's
// WrightGR-2600 file gives ratedboost1 twice and no ratedboost2, so it has one speed.
Supercharger ReadSupercharger(const xml::Element& e, const std::string& file) {
  Supercharger s;
  const xml::Element* count = e.Child("numboostspeeds");
  if (count == nullptr) return s;
  const double n = Plain(e, "numboostspeeds", 0.0, file);
  if (!(n >= 0.0 && n <= kMaxBoostSpeeds && n == std::floor(n)))
    Fail(file, *count,
         "'" + xml::Trim(count->text) + "': legal 0, 1, 2, 3 (FGPiston's FG_MAX_BOOST_SPEEDS)");
  s.speeds = static_cast<int>(n);
  s.clipped = static_cast<int>(Plain(e, "boostoverride", 0.0, file)) != 1;
  s.manual = static_cast<int>(Plain(e, "boostmanual", 0.0, file)) == 1;
  const double takeoff_psi =
      ChildInJsbsimUnit(e, "takeoffboost", Quantity::kPressurePsi, 0.0, file);
  s.loss_factor = Plain(e, "boost-loss-factor", 0.0, file);
  double rated_boost_psi[kMaxBoostSpeeds], rated_power_hp[kMaxBoostSpeeds],
      rated_altitude_ft[kMaxBoostSpeeds];
  for (int i = 0; i < kMaxBoostSpeeds; ++i) {
    const std::string k = std::to_string(i + 1);
    rated_boost_psi[i] =
        ChildInJsbsimUnit(e, ("ratedboost" + k).c_str(), Quantity::kPressurePsi, 0.0, file);
    rated_power_hp[i] =
        ChildInJsbsimUnit(e, ("ratedpower" + k).c_str(), Quantity::kPowerHp, 0.0, file);
    s.rated_rpm[i] = Plain(e, ("ratedrpm" + k).c_str(), s.rated_rpm[i], file);
    rated_altitude_ft[i] =
        ChildInJsbsimUnit(e, ("ratedaltitude" + k).c_str(), Quantity::kLengthFt, 0.0, file);
  }
  constexpr double kPsfToPa = 47.88;  // FGJSBBase::psftopa
  s.takeoff = takeoff_psi > rated_boost_psi[0];
  for (int i = 0; i < s.speeds; ++i) {
    if (rated_boost_psi[i] <= 0.0 || rated_power_hp[i] <= 0.0 || rated_altitude_ft[i] < 0.0 ||
        (i > 0 && rated_altitude_ft[i] < rated_altitude_ft[i - 1])) {
      --s.speeds;
      break;
    }
    if (!(s.rated_rpm[i] > 0.0))
      Fail(file, *e.Child(("ratedrpm" + std::to_string(i + 1)).c_str()),
           "must be > 0 (FGPiston divides by it)");
    if (i < s.speeds - 1) {
      const double switch_ft = rated_altitude_ft[i] > 0.0 ? rated_altitude_ft[i] + 1000.0 : 0.0;
      s.switch_pressure[i] = StdPressure100K(switch_ft) * kPsfToPa;
    }
    s.rated_map[i] = kStandardPressure + rated_boost_psi[i] * 6895.0;  // psi*6895 = Pa
    s.takeoff = takeoff_psi > rated_boost_psi[0];
    s.takeoff_map[i] =
        s.rated_map[i] + (s.takeoff ? (takeoff_psi - rated_boost_psi[0]) * 6895.0 : 0.0);
    s.boost_mul[i] = s.rated_map[i] / (StdPressure100K(rated_altitude_ft[i]) * kPsfToPa);
  }
  return s;
}

// FGPiston's constructor (src/models/propulsion/FGPiston.cpp): the file's values over its
// defaults, then its derived ISFC, airbox and throttle impedances.
PistonEngine ReadPiston(const xml::Element& e, const std::string& file) {
  constexpr double kInHgToPa = 3386.38;  // FGJSBBase::inhgtopa
  PistonEngine p;
  double min_mp = ChildInJsbsimUnit(e, "minmp", Quantity::kPressureInHg, 6.5, file);
  double max_mp = ChildInJsbsimUnit(e, "maxmp", Quantity::kPressureInHg, 28.5, file);
  const double displacement_in3 =
      ChildInJsbsimUnit(e, "displacement", Quantity::kVolumeIn3, 360.0, file);
  p.max_hp = ChildInJsbsimUnit(e, "maxhp", Quantity::kPowerHp, p.max_hp, file);
  p.static_friction_hp =
      ChildInJsbsimUnit(e, "static-friction", Quantity::kPowerHp, p.static_friction_hp, file);
  p.cycles = Plain(e, "cycles", p.cycles, file);
  p.idle_rpm = Plain(e, "idlerpm", p.idle_rpm, file);
  const double max_rpm = Plain(e, "maxrpm", 2800.0, file);
  if (const xml::Element* bsfc = e.Child("bsfc")) {
    // LBS/HP*HR is its only unit in JSBSim's table besides KG/KW*HR (0.6083 per LBS/HP*HR).
    const std::string* unit = bsfc->Attribute("unit");
    p.isfc = Plain(e, "bsfc", 0.0, file);
    if (unit != nullptr && *unit == "KG/KW*HR") {
      p.isfc /= 0.6083;
    } else if (unit != nullptr && *unit != "LBS/HP*HR") {
      Fail(file, *bsfc,
           "unit '" + *unit +
               "' is not a fuel consumption unit JSBSim knows (known: LBS/HP*HR, "
               "KG/KW*HR)");
    }
  } else {
    p.isfc = -1.0;
  }
  p.volumetric_efficiency = Plain(e, "volumetric-efficiency", p.volumetric_efficiency, file);
  p.compression_ratio = Plain(e, "compression-ratio", p.compression_ratio, file);
  p.stroke_in = ChildInJsbsimUnit(e, "stroke", Quantity::kLengthIn, p.stroke_in, file);
  p.z_airbox = Plain(e, "air-intake-impedance-factor", -999.0, file);
  p.ram_air_factor = Plain(e, "ram-air-factor", p.ram_air_factor, file);
  p.fmep_dynamic =
      ChildInJsbsimUnit(e, "dynamic-fmep", Quantity::kPressurePa, p.fmep_dynamic, file);
  p.fmep_static = ChildInJsbsimUnit(e, "static-fmep", Quantity::kPressurePa, p.fmep_static, file);
  p.peak_mean_piston_speed_fps = Plain(e, "peak-piston-speed", p.peak_mean_piston_speed_fps, file);
  p.displacement_m3 = displacement_in3 * 0.0254 * 0.0254 * 0.0254;  // in3tom3
  const double rated_mps = max_rpm * p.stroke_in / 360.0;
  if (p.isfc < 0.0) {
    const double pmep = (29.92 - max_mp) * kInHgToPa * p.volumetric_efficiency;
    const double fmep = p.fmep_dynamic * rated_mps * 0.3048 + p.fmep_static;
    const double hp_loss = (pmep + fmep) * p.displacement_m3 * max_rpm / (p.cycles * 22371);
    p.isfc = (1.1 * displacement_in3 * max_rpm * p.volumetric_efficiency * (max_mp / 29.92)) /
             (9411 * (p.max_hp + hp_loss - p.static_friction_hp));
  }
  if (max_mp > 29.9) max_mp = 29.9;
  const double min_map = min_mp * kInHgToPa, max_map = max_mp * kInHgToPa;
  if (p.z_airbox < 0.0) {
    const double ze = p.peak_mean_piston_speed_fps / rated_mps;
    p.z_airbox = kStandardPressure * ze / max_map - ze;
  }
  p.z_throttle = (p.peak_mean_piston_speed_fps / (p.idle_rpm * p.stroke_in / 360.0)) *
                     (kStandardPressure / min_map - 1) -
                 p.z_airbox;
  if (!(p.isfc > 0.0) || !(p.idle_rpm > 0.0) || !(p.stroke_in > 0.0) || !(min_map > 0.0))
    Fail(file, e, "bsfc, idlerpm, stroke and minmp must be > 0");
  if (const xml::Element* mixture = NamedTable(e, "MIXTURE")) {
    p.mixture_efficiency = ReadTable(*mixture, file, "MIXTURE", {EngineTableInput::kFuelAirRatio});
  } else {
    // FGPiston's default Mixture_Efficiency_Correlation (fuel/air ratio, efficiency).
    GriddedTable& t = p.mixture_efficiency.table;
    t.name = "FGPiston default MIXTURE";
    t.axes = {{"fuel/air ratio",
               {0.05000, 0.05137, 0.05179, 0.05430, 0.05842, 0.06312, 0.06942, 0.07786, 0.08845,
                0.09270, 0.10120, 0.11455, 0.12158, 0.12435, 0.12500},
               Extrapolation::kHold,
               Extrapolation::kHold}};
    t.values = {0.00000, 0.00862, 0.21552, 0.48276, 0.70690, 0.83621, 0.93103, 1.00000,
                1.00000, 0.98276, 0.93103, 0.72414, 0.45690, 0.23276, 0.00000};
    p.mixture_efficiency.inputs = {EngineTableInput::kFuelAirRatio};
  }
  p.boost = ReadSupercharger(e, file);
  return p;
}

// FGPropeller's constructor (src/models/propulsion/FGPropeller.cpp); `thruster` is the
// aircraft's <thruster> element (sense, p_factor), `e` the <propeller> definition.
Propeller ReadPropeller(const xml::Element& e, const xml::Element& thruster,
                        const std::string& file, const std::string& aircraft_file) {
  Propeller p;
  p.ixx_slugft2 =
      std::max(ChildInJsbsimUnit(e, "ixx", Quantity::kInertia, p.ixx_slugft2, file), 1e-06);
  if (const std::string* version = e.Attribute("version")) {
    const std::optional<double> v = xml::ParseNumber(*version);
    if (v && *v > 1.0) p.sense_multiplier = -1.0;
  }
  p.diameter_ft =
      std::max(ChildInJsbsimUnit(e, "diameter", Quantity::kLengthFt, p.diameter_ft, file), 0.001);
  p.gear_ratio = std::max(Plain(e, "gearratio", p.gear_ratio, file), 0.001);
  p.min_pitch = Plain(e, "minpitch", 0.0, file);
  p.max_pitch = Plain(e, "maxpitch", 0.0, file);
  p.min_rpm = Plain(e, "minrpm", 0.0, file);
  if (e.Child("maxrpm")) {
    p.max_rpm = Plain(e, "maxrpm", 0.0, file);
    p.constant_speed = true;
  }
  if (e.Child("constspeed")) p.constant_speed = Plain(e, "constspeed", 0.0, file) != 0.0;
  const bool fixed = p.min_pitch == p.max_pitch;
  const std::vector<EngineTableInput> args =
      fixed ? std::vector<EngineTableInput>{EngineTableInput::kAdvanceRatio}
            : std::vector<EngineTableInput>{EngineTableInput::kAdvanceRatio,
                                            EngineTableInput::kBladePitchDeg};
  const xml::Element* ct = NamedTable(e, "C_THRUST");
  const xml::Element* cp = NamedTable(e, "C_POWER");
  if (ct == nullptr || cp == nullptr)
    Fail(file, e, "needs C_THRUST and C_POWER tables (JSBSim refuses it too)");
  p.c_thrust = ReadTable(*ct, file, "C_THRUST", args);
  p.c_power = ReadTable(*cp, file, "C_POWER", args);
  if (const xml::Element* t = NamedTable(e, "CT_MACH")) {
    p.ct_mach = ReadTable(*t, file, "CT_MACH", {EngineTableInput::kHelicalTipMach});
    p.has_ct_mach = true;
  }
  if (const xml::Element* t = NamedTable(e, "CP_MACH")) {
    p.cp_mach = ReadTable(*t, file, "CP_MACH", {EngineTableInput::kHelicalTipMach});
    p.has_cp_mach = true;
  }
  if (const xml::Element* sense = thruster.Child("sense")) {
    const std::optional<double> v = xml::ParseNumber(xml::Trim(sense->text));
    if (!v) Fail(aircraft_file, *sense, "expected a number");
    p.sense = *v >= 0.0 ? 1.0 : -1.0;
  }
  p.p_factor = Plain(thruster, "p_factor", 0.0, aircraft_file);
  if (p.p_factor < 0.0)
    Fail(aircraft_file, *thruster.Child("p_factor"), "must be >= 0 (JSBSim refuses it too)");
  p.ct_factor = Plain(e, "ct_factor", 1.0, file);
  p.cp_factor = Plain(e, "cp_factor", 1.0, file);
  return p;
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
    // FGThruster: mT zeroed, its first column the pointing vector as given.
    t.transform_B = Matrix3<double>::Zero();
    t.transform_B.col(0) = p;
  } else if (const xml::Element* orient = thruster.Child("orient")) {
    // FGForce::UpdateCustomTransformMatrix.
    const Vector3<double> a = TripletInSi(*orient, Quantity::kAngleRad, file);  // roll, pitch, yaw
    const double cr = std::cos(a.x()), sr = std::sin(a.x());
    const double cp = std::cos(a.y()), sp = std::sin(a.y());
    const double cy = std::cos(a.z()), sy = std::sin(a.z());
    t.transform_B << cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy,  //
        cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy,               //
        -sp, sr * cp, cr * cp;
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
  // FGPropulsion::Load reads its <property> elements before its engines (FGModel::Upload,
  // FGPropertyReader::Load): a declared property holds its value attribute, 0 without one.
  DeclaredProperties declared;
  for (const auto& c : propulsion.children) {
    if (c->name != "property") continue;
    const std::string* value = c->Attribute("value");
    const std::optional<double> v = value ? xml::ParseNumber(xml::Trim(*value)) : 0.0;
    if (!v) Fail(aircraft_file, *c, "value '" + *value + "' is not a number");
    declared.emplace(CanonicalProperty(xml::Trim(c->text)), *v);
  }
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
    Engine engine_model;
    if (const std::string* name = engine.root->Attribute("name")) engine_model.name = *name;
    const std::string& kind = engine.root->name;
    if (kind != "turbine_engine" && kind != "piston_engine" && kind != "electric_engine" &&
        kind != "turboprop_engine")
      Fail(engine.file, *engine.root,
           "this engine kind is not supported by flightsim yet (turbine_engine, "
           "piston_engine, turboprop_engine and electric_engine are)");
    if (!IsOneOf(thrust.root->name, kThrusterKinds))
      Fail(thrust.file, *thrust.root,
           "not a JSBSim thruster (legal direct, propeller, nozzle, rotor)");
    if (kind == "electric_engine") {
      // FGElectric's constructor; a propeller it drives is not modelled yet.
      if (thrust.root->name != "direct")
        Fail(thrust.file, *thrust.root,
             "an electric_engine drives a direct thruster in flightsim (a propeller not yet)");
      engine_model.kind = EngineKind::kElectric;
      engine_model.electric.power_w = ChildValueInSi(*engine.root, "power", Quantity::kPowerWatts,
                                                     engine_model.electric.power_w, engine.file);
    } else if (kind == "turbine_engine") {
      if (thrust.root->name != "direct" && thrust.root->name != "propeller")
        Fail(thrust.file, *thrust.root,
             "a turbine_engine drives a direct thruster or a propeller in flightsim");
      engine_model.kind = EngineKind::kTurbine;
      engine_model.turbine = ReadTurbine(*engine.root, engine.file, declared);
      engine_model.turbine_drives_propeller = thrust.root->name == "propeller";
      if (engine_model.turbine_drives_propeller) {
        engine_model.propeller = ReadPropeller(*thrust.root, *thruster, thrust.file, aircraft_file);
        // FGTurbine never calls SetAdvance: the pitch lever stays at FGPropeller's 0, a governor
        // at its minimum rpm
        engine_model.propeller.advance = 0.0;
      }
    } else if (kind == "turboprop_engine") {
      if (thrust.root->name != "propeller")
        Fail(thrust.file, *thrust.root, "a turboprop_engine drives a propeller in flightsim");
      engine_model.kind = EngineKind::kTurboprop;
      engine_model.turboprop = ReadTurboprop(*engine.root, engine.file);
      engine_model.propeller = ReadPropeller(*thrust.root, *thruster, thrust.file, aircraft_file);
    } else {
      if (thrust.root->name != "propeller")
        Fail(thrust.file, *thrust.root, "a piston_engine drives a propeller in flightsim");
      engine_model.kind = EngineKind::kPiston;
      engine_model.piston = ReadPiston(*engine.root, engine.file);
      engine_model.propeller = ReadPropeller(*thrust.root, *thruster, thrust.file, aircraft_file);
    }
    engine_model.thruster = ReadThrusterPlacement(*thruster, aircraft_file);
    out.propulsion.engines.push_back(std::move(engine_model));
    out.sources.push_back(std::move(source));
  }
  return out;
}

}  // namespace flightsim::jsbsim
