// A JSBSim aircraft file read into an Aircraft (jsbsim_aircraft_read.hpp; docs/jsbsim.md):
// metrics and mass_balance as JSBSim's FGAircraft and FGMassBalance read them, the aerodynamics
// compiled by jsbsim_program.hpp with the properties flightsim supplies bound to its state
// (flightsim/jsbsim_aircraft.hpp), the surfaces' travel limits from the flight controls.
#include "jsbsim_aircraft_read.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_aircraft.hpp"
#include "input_file.hpp"
#include "jsbsim_program.hpp"
#include "jsbsim_propulsion_read.hpp"
#include "jsbsim_units.hpp"
#include "xml_tree.hpp"
#include "yaml_reader.hpp"

namespace flightsim::detail {
namespace {

using jsbsim::Quantity;
using xml::Element;
using Q = JsbsimQuantity;

// "FILE:LINE: <element>: what".
[[noreturn]] void Fail(const std::string& file, const Element& e, const std::string& what) {
  throw InputError(file + ":" + std::to_string(e.line) + ": <" + e.name + ">: " + what);
}

const Element& RequiredChild(const std::string& file, const Element& parent, const char* name) {
  const Element* c = parent.Child(name);
  if (c == nullptr) Fail(file, parent, std::string("has no <") + name + ">, which flightsim needs");
  return *c;
}

std::vector<const Element*> Children(const Element& parent, std::string_view name) {
  std::vector<const Element*> out;
  for (const auto& c : parent.children)
    if (c->name == name) out.push_back(c.get());
  return out;
}

std::string AttributeOr(const Element& e, std::string_view key, std::string fallback = "") {
  const std::string* v = e.Attribute(key);
  return v != nullptr ? *v : fallback;
}

// The properties of JsbsimQuantity by their JSBSim names (canonical: FGAuxiliary's,
// FGAerodynamics' and FGFCS' bindings, and the aliases that equal them in flightsim's still air
// over a sea-level ground).
struct NamedQuantity {
  const char* property;
  Q quantity;
};
constexpr NamedQuantity kQuantities[] = {
    {"aero/qbar-psf", Q::kQbarPsf},
    {"aero/qbarUW-psf", Q::kQbarUWPsf},
    {"aero/qbarUV-psf", Q::kQbarUVPsf},
    {"aero/qbar-area", Q::kQbarArea},
    {"aero/alpha-rad", Q::kAlphaRad},
    {"aero/alpha-deg", Q::kAlphaDeg},
    {"aero/beta-rad", Q::kBetaRad},
    {"aero/beta-deg", Q::kBetaDeg},
    {"aero/mag-beta-rad", Q::kMagBetaRad},
    {"aero/mag-beta-deg", Q::kMagBetaDeg},
    {"aero/alphadot-rad_sec", Q::kAlphadotRadSec},
    {"aero/alphadot-deg_sec", Q::kAlphadotDegSec},
    {"aero/betadot-rad_sec", Q::kBetadotRadSec},
    {"aero/betadot-deg_sec", Q::kBetadotDegSec},
    {"aero/bi2vel", Q::kBi2vel},
    {"aero/ci2vel", Q::kCi2vel},
    {"aero/h_b-cg-ft", Q::kHOverBCg},
    {"aero/h_b-mac-ft", Q::kHOverBMac},
    {"aero/cl-squared", Q::kClSquared},
    {"velocities/p-aero-rad_sec", Q::kPAeroRadSec},
    {"velocities/q-aero-rad_sec", Q::kQAeroRadSec},
    {"velocities/r-aero-rad_sec", Q::kRAeroRadSec},
    {"velocities/p-rad_sec", Q::kPAeroRadSec},
    {"velocities/q-rad_sec", Q::kQAeroRadSec},
    {"velocities/r-rad_sec", Q::kRAeroRadSec},
    {"velocities/u-aero-fps", Q::kUAeroFps},
    {"velocities/v-aero-fps", Q::kVAeroFps},
    {"velocities/w-aero-fps", Q::kWAeroFps},
    {"velocities/u-fps", Q::kUAeroFps},
    {"velocities/v-fps", Q::kVAeroFps},
    {"velocities/w-fps", Q::kWAeroFps},
    {"velocities/vt-fps", Q::kVtFps},
    {"velocities/vtrue-fps", Q::kVtFps},
    {"velocities/vtrue-kts", Q::kVtKts},
    {"velocities/ve-kts", Q::kVeKts},
    {"velocities/mach", Q::kMach},
    {"atmosphere/rho-slugs_ft3", Q::kRhoSlugsFt3},
    {"atmosphere/T-R", Q::kTemperatureR},
    {"atmosphere/P-psf", Q::kPressurePsf},
    {"position/h-sl-ft", Q::kAltitudeFt},
    {"position/h-agl-ft", Q::kAltitudeFt},
    {"fcs/elevator-pos-rad", Q::kElevatorRad},
    {"fcs/elevator-pos-deg", Q::kElevatorDeg},
    {"fcs/elevator-pos-norm", Q::kElevatorNorm},
    {"fcs/mag-elevator-pos-rad", Q::kMagElevatorRad},
    {"fcs/left-aileron-pos-rad", Q::kLeftAileronRad},
    {"fcs/left-aileron-pos-deg", Q::kLeftAileronDeg},
    {"fcs/left-aileron-pos-norm", Q::kLeftAileronNorm},
    {"fcs/mag-left-aileron-pos-rad", Q::kMagLeftAileronRad},
    {"fcs/right-aileron-pos-rad", Q::kRightAileronRad},
    {"fcs/right-aileron-pos-deg", Q::kRightAileronDeg},
    {"fcs/right-aileron-pos-norm", Q::kRightAileronNorm},
    {"fcs/mag-right-aileron-pos-rad", Q::kMagRightAileronRad},
    {"fcs/rudder-pos-rad", Q::kRudderRad},
    {"fcs/rudder-pos-deg", Q::kRudderDeg},
    {"fcs/rudder-pos-norm", Q::kRudderNorm},
    {"fcs/mag-rudder-pos-rad", Q::kMagRudderRad},
    {"fcs/throttle-pos-norm", Q::kThrottleNorm},
};

// The surfaces flightsim flies: always supplied, never computed from the FCS's commands.
bool IsSurface(Q q) { return q >= Q::kElevatorRad && q <= Q::kMagRudderRad; }

// The flight-control components JSBSim's FGFCS reads in a <channel> (FGFCS::Load).
bool IsComponent(std::string_view name) {
  static constexpr std::string_view kNames[] = {"fcs_function",
                                                "summer",
                                                "pure_gain",
                                                "scheduled_gain",
                                                "aerosurface_scale",
                                                "switch",
                                                "kinematic",
                                                "lag_filter",
                                                "lead_lag_filter",
                                                "washout_filter",
                                                "second_order_filter",
                                                "integrator",
                                                "deadband",
                                                "gradient",
                                                "actuator",
                                                "pid",
                                                "sensor",
                                                "accelerometer",
                                                "magnetometer",
                                                "gyro",
                                                "distributor",
                                                "linear_actuator",
                                                "waypoint_heading",
                                                "waypoint_distance",
                                                "angle"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

// A component's properties as FGFCSComponent binds them: "fcs/" + name when the name holds no
// '/', else the name; and each <output>.
std::vector<std::string> ComponentProperties(const Element& c) {
  std::vector<std::string> out;
  std::string name = AttributeOr(c, "name");
  if (!name.empty())
    out.push_back(
        jsbsim::CanonicalProperty(name.find('/') == std::string::npos ? "fcs/" + name : name));
  for (const Element* o : Children(c, "output"))
    out.push_back(jsbsim::CanonicalProperty(xml::Trim(o->text)));
  return out;
}

// The file's mass and balance in SI, the structural frame (x aft, y right, z up), as
// FGMassBalance::Load and FGMassBalance::Run combine them.
struct MassItem {
  double mass = 0;                                     // kg
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // structural frame, m
  Eigen::Matrix3d own = Eigen::Matrix3d::Zero();       // its own inertia tensor, kg m^2
};

// FGMassBalance.cpp ReadInertiaMatrix: ixx ... iyz (0 when absent); the products enter the
// tensor negated unless negated_crossproduct_inertia="false":
// J = [ixx, -ixy, ixz; -ixy, iyy, -iyz; ixz, -iyz, izz] by default.
Eigen::Matrix3d ReadInertiaMatrix(const Element& e, const std::string& file) {
  const auto v = [&](const char* k) {
    return jsbsim::ChildValueInSi(e, k, Quantity::kInertia, 0, file);
  };
  const double ixx = v("ixx"), iyy = v("iyy"), izz = v("izz"), ixy = v("ixy"), ixz = v("ixz"),
               iyz = v("iyz");
  const double s = AttributeOr(e, "negated_crossproduct_inertia") == "false" ? -1.0 : 1.0;
  Eigen::Matrix3d J;
  J << ixx, -s * ixy, s * ixz, -s * ixy, iyy, -s * iyz, s * ixz, -s * iyz, izz;
  return J;
}

// PointMass::CalculateShapeInertia (FGMassBalance.h) for a <form shape=...>, else the
// element's own ixx ... (ReadInertiaMatrix), about the point mass.
Eigen::Matrix3d PointMassOwnInertia(const Element& pm, double mass, const std::string& file) {
  const Element* form = pm.Child("form");
  if (form == nullptr) return ReadInertiaMatrix(pm, file);
  const double r = jsbsim::ChildValueInSi(*form, "radius", Quantity::kLengthFt, 0, file);
  const double l = jsbsim::ChildValueInSi(*form, "length", Quantity::kLengthFt, 0, file);
  const std::string shape = AttributeOr(*form, "shape");
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  if (shape == "tube") {
    J(0, 0) = mass * r * r;
    J(1, 1) = J(2, 2) = mass / 12 * (6 * r * r + l * l);
  } else if (shape == "cylinder") {
    J(0, 0) = mass / 2 * r * r;
    J(1, 1) = J(2, 2) = mass / 12 * (3 * r * r + l * l);
  } else if (shape == "sphere") {
    J(0, 0) = J(1, 1) = J(2, 2) = mass * 2 / 3 * r * r;
  } else if (shape == "ball") {
    J(0, 0) = J(1, 1) = J(2, 2) = mass * 2 / 5 * r * r;
  } else {
    Fail(file, *form, "shape '" + shape + "' is not one of tube, cylinder, sphere, ball");
  }
  return J;
}

// The parallel-axis term of FGMassBalance::GetPointmassInertia: m (|r|^2 I - r r^T), r the
// point from the CG in body axes.
Eigen::Matrix3d ParallelAxis(double mass, const Eigen::Vector3d& r) {
  return mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

struct Interval {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool Bounded() const { return std::isfinite(min) && std::isfinite(max); }
};

class Reader {
 public:
  Reader(std::string_view text, std::string file, const JsbsimOptions& options)
      : file_(std::move(file)), options_(options), root_(xml::ReadTree(text, file_)) {}

  LoadedAircraft Run() {
    if (root_->name != "fdm_config")
      Fail(file_, *root_,
           "not a JSBSim aircraft model (its root element is <" + root_->name +
               ">, expected <fdm_config>)");
    CheckOptions();
    CollectComponents();
    LoadedAircraft loaded;
    Aircraft& ac = loaded.aircraft;
    ac.name = AttributeOr(*root_, "name", file_);
    ac.source = file_;
    ac.files_read.push_back(file_);
    ReadMetrics(ac);
    ReadPropulsion(ac);
    ReadMassBalance(ac);
    ReadControlLimits(ac);
    ReadAerodynamics(ac);
    loaded.warnings = std::move(warnings_);
    return loaded;
  }

 private:
  void CheckOptions() const {
    const auto fraction = [&](const char* field, double v) {
      if (!(v >= 0 && v <= 1))
        throw InputError(file_ + ": JsbsimOptions::" + field + " must be within [0, 1], got " +
                         FormatNumber(v));
    };
    if (options_.fuel) fraction("fuel", *options_.fuel);
    fraction("speedbrake", options_.speedbrake);
    fraction("spoilers", options_.spoilers);
    if (!std::isfinite(options_.flaps_deg) || options_.flaps_deg < 0 || options_.flaps_deg > 90)
      throw InputError(file_ + ": JsbsimOptions::flaps_deg must be within [0, 90] deg, got " +
                       FormatNumber(options_.flaps_deg));
  }

  // Every flight-control component of <flight_control>, <autopilot> and <system> (their
  // <channel>s), by the properties it defines; and the <property value=...> declarations.
  void CollectComponents() {
    for (const auto& block : root_->children) {
      if (block->name != "flight_control" && block->name != "autopilot" && block->name != "system")
        continue;
      if (block->Attribute("file") != nullptr) continue;  // not read (docs/jsbsim.md)
      for (const auto& item : block->children) {
        if (item->name == "property") {
          declared_.emplace_back(item.get());
        } else if (item->name == "channel") {
          for (const auto& c : item->children)
            if (IsComponent(c->name)) {
              components_.push_back(c.get());
              for (const std::string& p : ComponentProperties(*c)) producers_[p] = c.get();
            }
        } else if (item->name == "function") {
          functions_.push_back(item.get());
        }
      }
    }
  }

  void ReadMetrics(Aircraft& ac) {
    const Element& m = RequiredChild(file_, *root_, "metrics");
    const auto positive = [&](const char* name, Quantity q) {
      const Element& e = RequiredChild(file_, m, name);
      const double v = jsbsim::ValueInSi(e, q, file_);
      if (!(v > 0)) Fail(file_, e, "must be > 0, got " + FormatNumber(v));
      return v;
    };
    ac.geometry.S = positive("wingarea", Quantity::kArea);
    ac.geometry.b = positive("wingspan", Quantity::kLengthFt);
    ac.geometry.c = positive("chord", Quantity::kLengthFt);
    const auto optional = [&](const char* name, Quantity q) {
      return jsbsim::ChildValueInSi(m, name, q, 0.0, file_);
    };
    incidence_ = optional("wing_incidence", Quantity::kAngleRad);
    htail_area_ = optional("htailarea", Quantity::kArea);
    htail_arm_ = optional("htailarm", Quantity::kLengthFt);
    vtail_area_ = optional("vtailarea", Quantity::kArea);
    vtail_arm_ = optional("vtailarm", Quantity::kLengthFt);
    for (const Element* loc : Children(m, "location")) {
      const std::string name = AttributeOr(*loc, "name");
      if (name == "AERORP") aerorp_ = jsbsim::LocationInSi(*loc, file_);
    }
    if (!aerorp_) Fail(file_, m, "has no <location name=\"AERORP\">, which flightsim needs");
  }

  // The engines and tanks (src/jsbsim_propulsion_read.cpp). An engine kind that reader does not
  // model yet leaves the aircraft without thrust and tanks, with a warning.
  void ReadPropulsion(Aircraft& ac) {
    const Element* p = root_->Child("propulsion");
    if (p == nullptr) return;
    // An engine flightsim cannot fly is the reader's one-line error, never an aircraft flown
    // without it (which would trim as a glider and call it level flight).
    jsbsim::PropulsionRead read = jsbsim::ReadPropulsion(*p, file_, options_.fuel);
    for (const jsbsim::EngineSource& s : read.sources)
      for (const std::string* f : {&s.engine_file, &s.thruster_file})
        if (!f->empty() &&
            std::find(ac.files_read.begin(), ac.files_read.end(), *f) == ac.files_read.end())
          ac.files_read.push_back(*f);
    tanks_ = std::move(read.tanks);
    if (!read.propulsion.engines.empty())
      propulsion_ = std::make_shared<jsbsim::Propulsion>(std::move(read.propulsion));
  }

  void ReadMassBalance(Aircraft& ac) {
    const Element& mb = RequiredChild(file_, *root_, "mass_balance");
    std::vector<MassItem> items;
    MassItem empty;
    const Element& emptywt = RequiredChild(file_, mb, "emptywt");
    empty.mass = jsbsim::ValueInSi(emptywt, Quantity::kWeight, file_);
    if (!(empty.mass > 0)) Fail(file_, emptywt, "must be > 0, got " + FormatNumber(empty.mass));
    const Element* cg = nullptr;
    for (const Element* loc : Children(mb, "location"))
      if (AttributeOr(*loc, "name") == "CG") cg = loc;
    if (cg == nullptr) Fail(file_, mb, "has no <location name=\"CG\">, which flightsim needs");
    empty.location = jsbsim::LocationInSi(*cg, file_);
    empty.own = ReadInertiaMatrix(mb, file_);  // about the empty CG
    items.push_back(empty);
    for (const Element* pm : Children(mb, "pointmass")) {
      MassItem item;
      item.mass = jsbsim::ValueInSi(RequiredChild(file_, *pm, "weight"), Quantity::kWeight, file_);
      item.location = jsbsim::LocationInSi(RequiredChild(file_, *pm, "location"), file_);
      item.own = PointMassOwnInertia(*pm, item.mass, file_);
      items.push_back(item);
    }
    for (const jsbsim::TankMass& t : tanks_)
      items.push_back({t.mass, t.location_S, Eigen::Matrix3d::Zero()});
    // FGMassBalance::Run: the CG is the weighted mean; the inertia the base's about the empty
    // CG plus every item's own and parallel-axis terms about the CG.
    double mass = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const MassItem& i : items) {
      mass += i.mass;
      moment += i.mass * i.location;
    }
    cg_ = moment / mass;
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    for (const MassItem& i : items)
      J += i.own + ParallelAxis(i.mass, jsbsim::BodyFromStructural(i.location, cg_));
    if (!(J(0, 0) > 0 && J(1, 1) > 0 && J(2, 2) > 0))
      Fail(file_, mb,
           "the moments of inertia about the CG must be > 0, got Ixx " + FormatNumber(J(0, 0)) +
               ", Iyy " + FormatNumber(J(1, 1)) + ", Izz " + FormatNumber(J(2, 2)) + " kg m^2");
    ac.mass = mass;
    ac.inertia = Inertia{J(0, 0), J(1, 1), J(2, 2), -J(0, 2)};
    if (propulsion_) {
      ac.propulsion.jsbsim = propulsion_;
      ac.propulsion.jsbsim_cg = cg_;
    }
    // flightsim's tensor has no Ixy, Iyz (a symmetric aircraft's): say what is left out.
    const double scale = std::max(J(0, 0), J(2, 2));
    if (std::abs(J(0, 1)) > 1e-3 * scale || std::abs(J(1, 2)) > 1e-3 * scale)
      warnings_.push_back(file_ + ":" + std::to_string(mb.line) +
                          ": <mass_balance>: the products of inertia Ixy " +
                          FormatNumber(-J(0, 1)) + " and Iyz " + FormatNumber(-J(1, 2)) +
                          " kg m^2 (from asymmetric point masses) are left out: flightsim's "
                          "inertia tensor has Ixz only");
  }

  // The producer chain of a surface's position back to the pilot's command: the interval its
  // components let it reach (aerosurface_scale's range times gain, clipto, kinematic's
  // traverse, a summer's or gain's input scaled), JSBSim's FGAerosurfaceScale, FGActuator,
  // FGKinematic, FGGain and FGSummer at their steady state.
  Interval Reach(const std::string& property, int depth = 0) const {
    Interval out;
    const auto it = producers_.find(property);
    if (it == producers_.end() || depth > 32) {
      if (property.find("-cmd-norm") != std::string::npos) return {-1.0, 1.0};
      return out;
    }
    const Element& c = *it->second;
    const auto number = [&](const Element& parent, const char* name,
                            double fallback) -> std::optional<double> {
      const Element* e = parent.Child(name);
      if (e == nullptr) return fallback;
      return xml::ParseNumber(xml::Trim(e->text));
    };
    const auto input_reach = [&]() {
      const Element* in = c.Child("input");
      if (in == nullptr) return Interval{};
      std::string p = xml::Trim(in->text);
      const bool negated = !p.empty() && p.front() == '-';
      if (negated) p.erase(0, 1);
      Interval r = Reach(jsbsim::CanonicalProperty(p), depth + 1);
      if (negated) r = {-r.max, -r.min};
      return r;
    };
    if (c.name == "aerosurface_scale") {
      const std::optional<double> gain = number(c, "gain", 1.0);
      const Element* range = c.Child("range");
      const std::optional<double> lo = range ? number(*range, "min", -1.0) : -1.0;
      const std::optional<double> hi = range ? number(*range, "max", 1.0) : 1.0;
      if (gain && lo && hi)
        out = {std::min(*lo * *gain, *hi * *gain), std::max(*lo * *gain, *hi * *gain)};
    } else if (c.name == "kinematic") {
      const Element* traverse = c.Child("traverse");
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      if (traverse != nullptr)
        for (const Element* s : Children(*traverse, "setting")) {
          const std::optional<double> pos = number(*s, "position", 0.0);
          if (pos) {
            lo = std::min(lo, *pos);
            hi = std::max(hi, *pos);
          }
        }
      if (lo <= hi) out = {lo, hi};
    } else if (c.name == "pure_gain") {
      const std::optional<double> gain = number(c, "gain", 1.0);
      const Interval r = input_reach();
      if (gain && r.Bounded())
        out = {std::min(r.min * *gain, r.max * *gain), std::max(r.min * *gain, r.max * *gain)};
    } else if (c.name == "actuator" || c.name == "lag_filter" || c.name == "summer") {
      if (c.name != "summer" || Children(c, "input").size() == 1) out = input_reach();
    }
    if (const Element* clip = c.Child("clipto")) {
      const std::optional<double> lo = number(*clip, "min", out.min);
      const std::optional<double> hi = number(*clip, "max", out.max);
      if (lo) out.min = std::max(out.min, *lo);
      if (hi) out.max = std::min(out.max, *hi);
    }
    return out;
  }

  // The travel of a surface in rad (JSBSim's signs), from its -rad or -deg position.
  std::optional<Interval> Travel(const std::string& surface) const {
    Interval r = Reach("fcs/" + surface + "-pos-rad");
    if (r.Bounded()) return r;
    r = Reach("fcs/" + surface + "-pos-deg");
    if (r.Bounded()) return Interval{r.min / kJsbsimRadToDeg, r.max / kJsbsimRadToDeg};
    return std::nullopt;
  }

  void ReadControlLimits(Aircraft& ac) {
    const auto limit = [&](const char* surface, ControlLimit& out, ControlLimit& jsb) {
      const std::optional<Interval> t = Travel(surface);
      if (!t || !(t->min < t->max)) {
        warnings_.push_back(file_ + ": the travel of fcs/" + std::string(surface) +
                            "-pos-rad is not found in the flight controls; flightsim's default "
                            "limits [" +
                            FormatNumber(out.min) + ", " + FormatNumber(out.max) +
                            "] rad are used");
        jsb = out;
        return;
      }
      jsb = {t->min, t->max};
      out = jsb;
    };
    limit("elevator", ac.controls.elevator, aero_->elevator);
    limit("rudder", ac.controls.rudder, aero_->rudder);
    ControlLimit left = ac.controls.aileron, right = ac.controls.aileron;
    limit("left-aileron", left, aero_->left_aileron);
    limit("right-aileron", right, aero_->right_aileron);
    // aileron = -left aileron = +right aileron (JSBSim's signs, jsbsim_aircraft.hpp).
    ac.controls.aileron = {std::max(-left.max, right.min), std::min(-left.min, right.max)};
  }

  // The constants flightsim fixes for the whole flight: the metrics (FGAircraft::bind), the
  // weight and the configuration settings (which the file's FCS would compute from commands).
  std::vector<std::pair<std::string, double>> Constants(const Aircraft& ac) const {
    const double ft = kJsbsimFoot, ft2 = kJsbsimFoot * kJsbsimFoot;
    const double Sw = ac.geometry.S / ft2, bw = ac.geometry.b / ft, cbar = ac.geometry.c / ft;
    const double Sh = htail_area_ / ft2, lh = htail_arm_ / ft, Sv = vtail_area_ / ft2,
                 lv = vtail_arm_ / ft;
    const Interval flaps = Reach("fcs/flap-pos-deg");
    // The gear lever: down with `gear_down`. Its position moves only where the file's FCS
    // makes gear/gear-pos-norm (a retractable gear's channel); else it stays at FGFCS's
    // default, down (FGFCS::FGFCS: GearCmd = GearPos = 1), as a fixed gear is.
    const double gear_cmd = options_.gear_down ? 1.0 : 0.0;
    const double gear = producers_.count("gear/gear-pos-norm") != 0 ? gear_cmd : 1.0;
    return {
        {"metrics/Sw-sqft", Sw},
        {"metrics/bw-ft", bw},
        {"metrics/cbarw-ft", cbar},
        {"metrics/iw-rad", incidence_},
        {"metrics/iw-deg", incidence_ * kJsbsimRadToDeg},
        {"metrics/Sh-sqft", Sh},
        {"metrics/lh-ft", lh},
        {"metrics/Sv-sqft", Sv},
        {"metrics/lv-ft", lv},
        {"metrics/lh-norm", lh / cbar},
        {"metrics/lv-norm", lv / bw},
        {"metrics/vbarh-norm", Sh * lh / (cbar * Sw)},
        {"metrics/vbarv-norm", Sv * lv / (bw * Sw)},
        {"inertia/weight-lbs", ac.mass * kGravity / kJsbsimPoundForce},
        {"aero/stall-hyst-norm", 0.0},
        {"fcs/flap-pos-deg", options_.flaps_deg},
        {"fcs/flap-pos-rad", options_.flaps_deg / kJsbsimRadToDeg},
        {"fcs/flap-pos-norm",
         flaps.Bounded() && flaps.max > 0 ? options_.flaps_deg / flaps.max : 0},
        {"fcs/flap-cmd-norm",
         flaps.Bounded() && flaps.max > 0 ? options_.flaps_deg / flaps.max : 0},
        {"fcs/speedbrake-pos-norm", options_.speedbrake},
        {"fcs/speedbrake-cmd-norm", options_.speedbrake},
        {"fcs/spoiler-pos-norm", options_.spoilers},
        {"fcs/spoiler-cmd-norm", options_.spoilers},
        {"gear/gear-pos-norm", gear},
        {"gear/gear-cmd-norm", gear_cmd},
    };
  }

  // A surface's -norm position that no component of the file's flight controls writes: JSBSim
  // sets each form of a surface's position only from the component whose output it is
  // (FGFCS::SetDePos, SetDaLPos, ...: a -rad output sets -rad, -deg and mag-, a -norm output
  // only -norm), so such a -norm stays at its initial 0 (the SGS reads fcs/elevator-pos-norm
  // that way).
  bool UnwrittenNorm(const NamedQuantity& n) const {
    const bool norm = n.quantity == Q::kElevatorNorm || n.quantity == Q::kLeftAileronNorm ||
                      n.quantity == Q::kRightAileronNorm || n.quantity == Q::kRudderNorm;
    return norm && producers_.count(n.property) == 0;
  }

  // A surface's -norm position that a component of the file's flight controls makes from the
  // same surface's -rad position (the 787-8's aerosurface_scale of fcs/elevator-pos-rad): that
  // component gives it, as in JSBSim, not flightsim's position over its travel.
  bool NormFromRad(const NamedQuantity& n) const {
    static constexpr std::pair<Q, const char*> kRad[] = {
        {Q::kElevatorNorm, "fcs/elevator-pos-rad"},
        {Q::kLeftAileronNorm, "fcs/left-aileron-pos-rad"},
        {Q::kRightAileronNorm, "fcs/right-aileron-pos-rad"},
        {Q::kRudderNorm, "fcs/rudder-pos-rad"}};
    const auto it = producers_.find(n.property);
    if (it == producers_.end()) return false;
    const Element* input = it->second->Child("input");
    if (input == nullptr) return false;
    for (const auto& [q, rad] : kRad)
      if (q == n.quantity) return jsbsim::CanonicalProperty(xml::Trim(input->text)) == rad;
    return false;
  }

  void ReadAerodynamics(Aircraft& ac) {
    const Element& aero = RequiredChild(file_, *root_, "aerodynamics");
    if (aero.Attribute("file") != nullptr)
      Fail(file_, aero, "an aerodynamics kept in another file is not supported");
    jsbsim::ProgramCompiler compiler(file_);
    std::vector<std::pair<int, Q>> inputs;
    const auto input = [&](const std::string& p, Q q) {
      inputs.emplace_back(compiler.Input(p), q);
    };
    for (const NamedQuantity& n : kQuantities)
      if (IsSurface(n.quantity) && !UnwrittenNorm(n) && !NormFromRad(n))
        input(n.property, n.quantity);
    for (const auto& [p, v] : Constants(ac)) compiler.Constant(p, v);
    // Definitions: the aerodynamics' own functions, the systems' functions and components.
    for (const Element* f : Children(aero, "function"))
      compiler.Define(jsbsim::CanonicalProperty(AttributeOr(*f, "name")), *f, file_);
    for (const Element* f : functions_)
      compiler.Define(jsbsim::CanonicalProperty(AttributeOr(*f, "name")), *f, file_);
    std::map<std::string, std::string> refused;  // property -> why its component is refused
    for (const Element* c : components_) {
      try {
        compiler.DefineComponent(*c, file_);
      } catch (const InputError& e) {
        for (const std::string& p : ComponentProperties(*c)) refused[p] = e.what();
      }
    }
    // The axes and their terms.
    bool lift_drag = false, body_xyz = false, axial_normal = false;
    for (const Element* axis : Children(aero, "axis")) {
      const std::string name = AttributeOr(*axis, "name");
      const std::string frame = AttributeOr(*axis, "frame");
      int index = -1;
      if (name == "DRAG" || name == "X" || name == "AXIAL") index = 0;
      if (name == "SIDE" || name == "Y") index = 1;
      if (name == "LIFT" || name == "Z" || name == "NORMAL") index = 2;
      if (name == "ROLL") index = 3;
      if (name == "PITCH") index = 4;
      if (name == "YAW") index = 5;
      if (index < 0)
        Fail(file_, *axis,
             "axis name '" + name +
                 "' is not one of LIFT, DRAG, SIDE, X, Y, Z, AXIAL, NORMAL, ROLL, "
                 "PITCH, YAW");
      lift_drag |= name == "DRAG" || name == "LIFT";
      body_xyz |= name == "X" || name == "Y" || name == "Z";
      axial_normal |= name == "AXIAL" || name == "NORMAL";
      if (!frame.empty() && frame != "BODY" && !(index >= 3 && frame == "STABILITY") &&
          !(index < 3 && frame == "STABILITY"))
        Fail(file_, *axis, "frame '" + frame + "' is not supported (BODY or STABILITY)");
      if (index < 3) {
        if (frame == "STABILITY") aero_->force_axes = JsbsimAxes::kStability;
      } else if (frame == "STABILITY") {
        aero_->moment_axes = JsbsimAxes::kStability;
      }
      for (const Element* f : Children(*axis, "function")) {
        const int slot = compiler.Term(*f, file_);
        const bool at_cg = AttributeOr(*f, "apply_at_cg") == "true";
        if (at_cg && index >= 3) Fail(file_, *f, "apply_at_cg is for a force axis");
        (at_cg ? aero_->terms_at_cg[index] : aero_->terms[index]).push_back(slot);
      }
    }
    if (static_cast<int>(lift_drag) + static_cast<int>(body_xyz) + static_cast<int>(axial_normal) >
        1)
      Fail(file_, aero, "mixes the force axes of LIFT/DRAG, X/Y/Z and AXIAL/NORMAL");
    if (aero_->force_axes != JsbsimAxes::kStability)
      aero_->force_axes = body_xyz       ? JsbsimAxes::kBody
                          : axial_normal ? JsbsimAxes::kBodyAxialNormal
                                         : JsbsimAxes::kWind;
    // The properties the terms read that no definition gives: flightsim's quantities, its
    // constants, FlightGear's own (a default, with a warning); the rest is Compile's error.
    for (const std::string& p : compiler.Unresolved()) {
      if (const auto it = refused.find(p); it != refused.end()) throw InputError(it->second);
      bool bound = false;
      for (const NamedQuantity& n : kQuantities)
        if (p == n.property && UnwrittenNorm(n)) {
          compiler.Constant(p, 0.0);
          warnings_.push_back(file_ + ": the aerodynamics reads " + p +
                              ", which nothing in the file's flight controls writes; it is 0, as "
                              "in JSBSim");
          bound = true;
        } else if (p == n.property) {
          input(p, n.quantity);
          bound = true;
        }
      if (bound) continue;
      if (const Element* d = Declared(p)) {
        compiler.Constant(p, xml::ParseNumber(AttributeOr(*d, "value", "0")).value_or(0.0));
        continue;
      }
      if (!p.empty() && p.front() == '/') {
        compiler.Constant(p, 0.0);
        warnings_.push_back(file_ + ": the aerodynamics reads " + p +
                            ", a FlightGear property flightsim does not have; it is 0");
      }
    }
    auto model = std::make_shared<daveml::Model>(compiler.Compile());
    if (model->variables.size() > static_cast<std::size_t>(kMaxJsbsimSlots) ||
        model->stack_depth > kMaxJsbsimStack ||
        model->lookups.size() > static_cast<std::size_t>(kMaxJsbsimLookups))
      Fail(file_, aero,
           "compiles to " + std::to_string(model->variables.size()) + " properties, " +
               std::to_string(model->lookups.size()) + " look-ups and a stack depth of " +
               std::to_string(model->stack_depth) + "; an aircraft evaluates at most " +
               std::to_string(kMaxJsbsimSlots) + ", " + std::to_string(kMaxJsbsimLookups) +
               " and " + std::to_string(kMaxJsbsimStack));
    for (const daveml::Variable& v : model->variables) aero_->initial.push_back(v.initial);
    for (const auto& [slot, q] : inputs) {
      aero_->inputs.push_back({slot, q});
      aero_->has_alphadot |= q == Q::kAlphadotRadSec || q == Q::kAlphadotDegSec;
      aero_->has_cl_squared |= q == Q::kClSquared;
      if (q == Q::kBetadotRadSec || q == Q::kBetadotDegSec)
        warnings_.push_back(file_ +
                            ": the aerodynamics reads aero/betadot, which flightsim "
                            "takes as 0 (it solves alphadot only)");
    }
    aero_->model = std::move(model);
    aero_->rp_from_cg_ft = jsbsim::BodyFromStructural(*aerorp_, cg_) / kJsbsimFoot;
    aero_->Sw_sqft = ac.geometry.S / (kJsbsimFoot * kJsbsimFoot);
    aero_->bw_ft = ac.geometry.b / kJsbsimFoot;
    aero_->cbarw_ft = ac.geometry.c / kJsbsimFoot;
    aero_->file = file_;
    Aerodynamics a;
    a.jsbsim = aero_;
    ac.aerodynamics = a;
  }

  const Element* Declared(const std::string& p) const {
    for (const Element* d : declared_)
      if (jsbsim::CanonicalProperty(xml::Trim(d->text)) == p) return d;
    return nullptr;
  }

  std::string file_;
  JsbsimOptions options_;
  std::unique_ptr<Element> root_;
  std::vector<std::string> warnings_;
  std::vector<const Element*> components_, functions_, declared_;
  std::map<std::string, const Element*> producers_;
  std::shared_ptr<JsbsimAerodynamics> aero_ = std::make_shared<JsbsimAerodynamics>();
  std::optional<Eigen::Vector3d> aerorp_;
  std::vector<jsbsim::TankMass> tanks_;
  std::shared_ptr<const jsbsim::Propulsion> propulsion_;
  Eigen::Vector3d cg_ = Eigen::Vector3d::Zero();
  double incidence_ = 0, htail_area_ = 0, htail_arm_ = 0, vtail_area_ = 0, vtail_arm_ = 0;
};

}  // namespace

bool LooksLikeXml(std::string_view text) {
  const std::size_t i = text.find_first_not_of(" \t\r\n");
  // A UTF-8 byte-order mark before the declaration.
  if (i != std::string_view::npos && text.substr(i, 3) == "\xEF\xBB\xBF")
    return LooksLikeXml(text.substr(i + 3));
  return i != std::string_view::npos && text[i] == '<';
}

LoadedAircraft ReadJsbsimAircraft(std::string_view text, const std::string& file,
                                  const JsbsimOptions& options) {
  return Reader(text, file, options).Run();
}

LoadedAircraft ReadJsbsimReference(const FileReader& reader, const MapReader& map) {
  const std::string named =
      reader.ReadString(map.Required("file"), map.Child("file"), map.KeyLine("file"));
  const std::filesystem::path path =
      std::filesystem::path(reader.file()).parent_path() / std::filesystem::path(named);
  JsbsimOptions options;
  map.ReadNumbers(options);
  if (const YamlNode* gear = map.Find("gear_down"))
    options.gear_down = reader.ReadBool(*gear, map.Child("gear_down"), map.KeyLine("gear_down"));
  try {
    const std::string text =
        ReadInputFile(path.string(), {"JSBSim aircraft file", "a", xml::kMaxFileBytes,
                                      "a JSBSim aircraft file is a few hundred kB of XML"});
    return ReadJsbsimAircraft(text, path.string(), options);
  } catch (const InputError& e) {
    if (std::string_view(e.what()).rfind(reader.file(), 0) == 0) throw;
    reader.Fail(map.KeyLine("file"), map.Child("file"), e.what());
  }
}

}  // namespace flightsim::detail
