// The properties flightsim supplies to a JSBSim aircraft's program: its state, its constants.
#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "jsbsim_aircraft_reader.hpp"

namespace flightsim::detail::fdm_config {
namespace {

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
    {"aero/alpha-wing-rad", Q::kAlphaWingRad},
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
    {"forces/load-factor", Q::kLoadFactor},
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
    {"velocities/vc-kts", Q::kVcKts},
    {"aero/Re", Q::kReynolds},
    {"atmosphere/rho-slugs_ft3", Q::kRhoSlugsFt3},
    {"atmosphere/T-R", Q::kTemperatureR},
    {"atmosphere/P-psf", Q::kPressurePsf},
    {"position/h-sl-ft", Q::kAltitudeFt},
    {"position/h-agl-ft", Q::kAltitudeFt},
    {"attitude/phi-rad", Q::kPhiRad},
    {"attitude/theta-rad", Q::kThetaRad},
    {"attitude/psi-rad", Q::kPsiRad},
    {"attitude/roll-rad", Q::kPhiRad},
    {"attitude/pitch-rad", Q::kThetaRad},
    {"attitude/heading-true-rad", Q::kPsiRad},
    {"attitude/phi-deg", Q::kPhiDeg},
    {"attitude/theta-deg", Q::kThetaDeg},
    {"attitude/psi-deg", Q::kPsiDeg},
    {"flight-path/gamma-rad", Q::kGammaRad},
    {"flight-path/gamma-deg", Q::kGammaDeg},
    {"velocities/v-north-fps", Q::kVNorthFps},
    {"velocities/v-east-fps", Q::kVEastFps},
    {"velocities/v-down-fps", Q::kVDownFps},
    {"fcs/elevator-pos-rad", Q::kElevatorRad},
    {"fcs/elevator-pos-deg", Q::kElevatorDeg},
    {"fcs/elevator-pos-norm", Q::kElevatorNorm},
    {"fcs/mag-elevator-pos-rad", Q::kMagElevatorRad},
    {"fcs/left-aileron-pos-rad", Q::kLeftAileronRad},
    // An aileron position with no side (the F-16's): the left one's sign, as FGFCS gives the
    // left aileron +aileron-cmd-norm and the right one its negative.
    {"fcs/aileron-pos-rad", Q::kLeftAileronRad},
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

// An element made by the reader (a <function> defining a property from another), at `line`.
std::unique_ptr<Element> MadeElement(const char* name, std::string text, int line) {
  auto e = std::make_unique<Element>();
  e->name = name;
  e->text = std::move(text);
  e->line = line;
  return e;
}

// <product><property>from</property><value>factor</value></product>.
std::unique_ptr<Element> ScaledProduct(const std::string& from, double factor, int line) {
  auto product = MadeElement("product", "", line);
  product->children.push_back(MadeElement("property", from, line));
  // 17 digits: the number round-trips.
  product->children.push_back(MadeElement("value", detail::FormatDigits(factor, 17), line));
  return product;
}

// <function> of `body`.
std::unique_ptr<Element> MadeFunction(std::unique_ptr<Element> body, int line) {
  auto f = MadeElement("function", "", line);
  f->children.push_back(std::move(body));
  return f;
}

// The surfaces flightsim flies: always supplied, never computed from the FCS's commands.
bool IsSurface(Q q) { return q >= Q::kElevatorRad && q <= Q::kMagRudderRad; }

// `property` an input of the program, bound to flightsim's `quantity`.
void Supply(jsbsim::ProgramCompiler& compiler, ProgramInputs& inputs, const std::string& property,
            Q quantity) {
  inputs.emplace_back(compiler.Input(property), quantity);
}

// gear/unit[i]/WOW (FGLGear::bind; unit 0 canonical without its index, gear/unit/WOW) or
// gear/wow (FGGroundReactions::bind).
bool IsWeightOnWheels(const std::string& p) {
  static constexpr std::string_view kPrefix = "gear/unit[", kSuffix = "]/WOW";
  if (p == "gear/wow" || p == "gear/unit/WOW") return true;
  if (p.size() <= kPrefix.size() + kSuffix.size() || p.compare(0, kPrefix.size(), kPrefix) != 0 ||
      p.compare(p.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
    return false;
  const std::size_t first = kPrefix.size(), last = p.size() - kSuffix.size();
  for (std::size_t k = first; k < last; ++k)
    if (p[k] < '0' || p[k] > '9') return false;
  return true;
}

// propulsion/engine[i]/NAME (canonical: engine 0 without its index): i and NAME, or -1.
std::pair<int, std::string> EngineProperty(const std::string& p) {
  static constexpr std::string_view kPrefix = "propulsion/engine";
  if (p.compare(0, kPrefix.size(), kPrefix) != 0) return {-1, ""};
  std::size_t at = kPrefix.size();
  int index = 0;
  if (at < p.size() && p[at] == '[') {
    const std::size_t close = p.find(']', at);
    if (close == std::string::npos || close == at + 1 || close - at > 4) return {-1, ""};
    for (std::size_t k = at + 1; k < close; ++k) {
      if (p[k] < '0' || p[k] > '9') return {-1, ""};
      index = index * 10 + (p[k] - '0');
    }
    at = close + 1;
  }
  if (at >= p.size() || p[at] != '/') return {-1, ""};
  return {index, p.substr(at + 1)};
}

// FGPropeller's properties that the aerodynamics read (FGPropeller's constructor binds them).
constexpr std::pair<const char*, JsbsimEngineProperty> kPropellerProperties[] = {
    {"thrust-coefficient", JsbsimEngineProperty::kThrustCoefficient},
    {"advance-ratio", JsbsimEngineProperty::kAdvanceRatio},
    {"prop-induced-velocity_fps", JsbsimEngineProperty::kInducedVelocityFps},
};

// FGPropulsion's moments (FGPropulsion::bind).
constexpr NamedQuantity kPropulsionMoments[] = {
    {"moments/l-prop-lbsft", Q::kPropRollMomentLbsft},
    {"moments/m-prop-lbsft", Q::kPropPitchMomentLbsft},
    {"moments/n-prop-lbsft", Q::kPropYawMomentLbsft},
};

// An <aerosurface_scale> that maps through zero (FGAerosurfaceScale::Run: Output = Gain Input
// Range.max above 0, Gain Input (-Range.min) below): one input, the default domain [-1, 1],
// zero-centred, a positive gain or none, no clip. Its input as written and the
// output per unit input on either side; else nullopt.
struct ZeroCentredScale {
  std::string input;
  double above = 1, below = 1;
};
std::optional<ZeroCentredScale> AsZeroCentredScale(const Element& c) {
  const std::vector<const Element*> in = Children(c, "input");
  if (c.name != "aerosurface_scale" || in.size() != 1 || c.Child("domain") != nullptr ||
      c.Child("clipto") != nullptr)
    return std::nullopt;
  if (const Element* z = c.Child("zero_centered")) {
    const std::string v = xml::Trim(z->text);
    if (v == "0" || v == "false") return std::nullopt;
  }
  const auto number = [](const Element* e, double fallback) {
    return e != nullptr ? xml::ParseNumber(xml::Trim(e->text)) : std::optional<double>(fallback);
  };
  const Element* range = c.Child("range");
  const std::optional<double> gain = number(c.Child("gain"), 1.0),
                              max = number(range ? range->Child("max") : nullptr, 1.0),
                              min = number(range ? range->Child("min") : nullptr, -1.0);
  if (!gain || !max || !min || !(*gain > 0)) return std::nullopt;
  return ZeroCentredScale{xml::Trim(in[0]->text), *gain * *max, -*gain * *min};
}

}  // namespace

// A pilot's command that the aerodynamics read (wrightFlyer1903's fcs/elevator-cmd-norm):
// flightsim flies the surface's position, so the command is the one that gives that position
// at steady state, the inverse of the file's component that makes the position from it, where
// that component is an <aerosurface_scale> of the command alone over the default domain
// [-1, 1], zero-centred, with a positive gain and no clipping (FGAerosurfaceScale::Run: Output
// = Gain Input Range.max, or Gain Input (-Range.min) below 0): the position over its travel on
// its side, the -norm quantity of the surface (JsbsimQuantitiesAt's NormalizedDeflection,
// with the travel the same component gives). Else nullopt.
std::optional<Q> Reader::CommandFromSurface(const std::string& p) const {
  static constexpr std::pair<const char*, std::pair<const char*, Q>> kCommands[] = {
      {"fcs/elevator-cmd-norm", {"fcs/elevator-pos-rad", Q::kElevatorNorm}},
      {"fcs/rudder-cmd-norm", {"fcs/rudder-pos-rad", Q::kRudderNorm}},
      {"fcs/aileron-cmd-norm", {"fcs/left-aileron-pos-rad", Q::kLeftAileronNorm}},
  };
  for (const auto& [command, surface] : kCommands) {
    if (p != command) continue;
    const auto it = producers_.find(surface.first);
    if (it == producers_.end()) return std::nullopt;
    const std::optional<ZeroCentredScale> scale = AsZeroCentredScale(*it->second);
    if (!scale || scale->input != command) return std::nullopt;
    return surface.second;
  }
  return std::nullopt;
}

// Whether `property`'s flight controls reach, through the <input>s of the components that compute
// it, a component with no steady state of its own (a pid or an integrator).
bool Reader::ReachesController(const std::string& property) const {
  std::vector<std::string> todo = {property}, seen;
  while (!todo.empty()) {
    const std::string p = todo.back();
    todo.pop_back();
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
    seen.push_back(p);
    const auto it = producers_.find(p);
    if (it == producers_.end()) continue;
    const Element& c = *it->second;
    if (c.name == "pid" || c.name == "integrator") return true;
    for (const Element* in : Children(c, "input")) {
      std::string read = xml::Trim(in->text);
      if (!read.empty() && read.front() == '-') read.erase(0, 1);
      todo.push_back(jsbsim::CanonicalProperty(read));
    }
  }
  return false;
}

// The flown surfaces (IsSurface) that a zero-centred aerosurface_scale (one input, no domain,
// no clip, a positive gain or none) computes from a command whose flight controls reach a
// controller with no steady state (the F-16's aileron from its roll-rate command, a PID's output
// plus the stick). At a steady state such a controller's error is zero and its output whatever
// holds the airplane there, so flightsim flies the surface and the command is the scale
// inverted at it: command = position / (gain max) above 0, / (gain -min) below (FGAerosurfaceScale
// ::Run's zero-centred map). What follows from the command besides the surface (the F-16's
// flaperons) is then evaluated from the surface flown; the component computing the command and
// the controller behind it are not.
std::vector<Reader::SurfaceCommand> Reader::CommandsBehindControllers() {
  std::vector<SurfaceCommand> out;
  for (const NamedQuantity& n : kQuantities) {
    const auto it = producers_.find(n.property);
    if (!IsSurface(n.quantity) || it == producers_.end()) continue;
    const Element& c = *it->second;
    const std::optional<ZeroCentredScale> scale = AsZeroCentredScale(c);
    if (!scale || scale->input.empty() || scale->input.front() == '-') continue;
    const std::string command = jsbsim::CanonicalProperty(scale->input);
    const auto producer = producers_.find(command);
    // Two flown surfaces of one command (the left aileron and the unsided one, both -aileron):
    // the first defines it.
    if (producer == producers_.end() || !ReachesController(command) ||
        std::any_of(out.begin(), out.end(),
                    [&](const SurfaceCommand& b) { return b.property == command; }))
      continue;
    const double hi = scale->above, lo = scale->below;
    if (!(hi > 0) || !(lo > 0)) continue;  // the range across 0: invertible on both sides
    // <function><ifthen><ge>S 0</ge> S (1/hi) S (1/lo)</ifthen></function>
    auto ge = MadeElement("ge", "", c.line);
    ge->children.push_back(MadeElement("property", n.property, c.line));
    ge->children.push_back(MadeElement("value", "0", c.line));
    auto ifthen = MadeElement("ifthen", "", c.line);
    ifthen->children.push_back(std::move(ge));
    for (double by : {hi, lo})
      ifthen->children.push_back(ScaledProduct(n.property, 1 / by, c.line));
    made_.push_back(MadeFunction(std::move(ifthen), c.line));
    out.push_back({command, made_.back().get(), producer->second});
  }
  return out;
}

// A property of the propulsion that the aerodynamics read: bound to its quantity (or a constant),
// true; false where JSBSim would not have it either (no such engine, or not of that kind), left
// to Compile's error.
bool Reader::BindPropulsion(jsbsim::ProgramCompiler& compiler, const std::string& p,
                            ProgramInputs& inputs) const {
  for (const NamedQuantity& n : kPropulsionMoments)
    if (p == n.property) {
      // FGPropulsion binds them with or without engines; flightsim's propulsion is the file's.
      Supply(compiler, inputs, p, n.quantity);
      return true;
    }
  const auto [index, name] = EngineProperty(p);
  if (index < 0 || propulsion_ == nullptr || index >= static_cast<int>(propulsion_->engines.size()))
    return false;
  const jsbsim::Engine& engine = propulsion_->engines[static_cast<std::size_t>(index)];
  if (name == "reverser-angle-rad" && !jsbsim::DrivesPropeller(engine)) {
    // FGThruster's ReverserAngle (a direct thruster's only), 0 until a command sets it: the
    // reverser stowed, as flightsim flies (thrust cos(angle) = thrust).
    compiler.Constant(p, 0.0);
    return true;
  }
  std::optional<JsbsimEngineProperty> k;
  if (name == "n2" && engine.kind == jsbsim::EngineKind::kTurbine) k = JsbsimEngineProperty::kN2;
  for (const auto& [property, q] : kPropellerProperties)
    if (name == property && jsbsim::DrivesPropeller(engine)) k = q;
  if (!k) return false;
  if (index >= kMaxJsbsimEngines)
    throw InputError(file_ + ": the aerodynamics reads " + p + "; flightsim supplies the " +
                     "engine properties of engines 0 to " + std::to_string(kMaxJsbsimEngines - 1) +
                     " only");
  Supply(compiler, inputs, p, JsbsimEngineQuantity(index, *k));
  return true;
}

// The constants flightsim fixes for the whole flight: the metrics (FGAircraft::bind), the
// weight and the configuration settings (which the file's FCS would compute from commands).
std::vector<std::pair<std::string, double>> Reader::Constants(const Aircraft& ac) const {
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
      {"fcs/flap-pos-norm", flaps.Bounded() && flaps.max > 0 ? options_.flaps_deg / flaps.max : 0},
      {"fcs/flap-cmd-norm", flaps.Bounded() && flaps.max > 0 ? options_.flaps_deg / flaps.max : 0},
      {"fcs/speedbrake-pos-norm", options_.speedbrake},
      {"fcs/speedbrake-cmd-norm", options_.speedbrake},
      {"fcs/spoiler-pos-norm", options_.spoilers},
      {"fcs/spoiler-cmd-norm", options_.spoilers},
      {"gear/gear-pos-norm", gear},
      {"gear/gear-cmd-norm", gear_cmd},
  };
}

const Element* Reader::Declared(const std::string& p) const {
  for (const Element* d : declared_)
    if (jsbsim::CanonicalProperty(xml::Trim(d->text)) == p) return d;
  return nullptr;
}

// A surface's -norm position that no component of the file's flight controls writes: JSBSim
// sets each form of a surface's position only from the component whose output it is
// (FGFCS::SetDePos, SetDaLPos, ...: a -rad output sets -rad, -deg and mag-, a -norm output
// only -norm), so such a -norm stays at its initial 0 (the SGS reads fcs/elevator-pos-norm
// that way).
bool Reader::UnwrittenNorm(const std::string& property, Q quantity) const {
  const bool norm = quantity == Q::kElevatorNorm || quantity == Q::kLeftAileronNorm ||
                    quantity == Q::kRightAileronNorm || quantity == Q::kRudderNorm;
  return norm && producers_.count(property) == 0;
}

// A surface's -norm position that a component of the file's flight controls makes from the
// same surface's -rad position (the 787-8's aerosurface_scale of fcs/elevator-pos-rad): that
// component gives it, as in JSBSim, not flightsim's position over its travel.
bool Reader::NormFromRad(const std::string& property, Q quantity) const {
  static constexpr std::pair<Q, const char*> kRad[] = {
      {Q::kElevatorNorm, "fcs/elevator-pos-rad"},
      {Q::kLeftAileronNorm, "fcs/left-aileron-pos-rad"},
      {Q::kRightAileronNorm, "fcs/right-aileron-pos-rad"},
      {Q::kRudderNorm, "fcs/rudder-pos-rad"}};
  const auto it = producers_.find(property);
  if (it == producers_.end()) return false;
  const Element* input = it->second->Child("input");
  if (input == nullptr) return false;
  for (const auto& [q, rad] : kRad)
    if (q == quantity) return jsbsim::CanonicalProperty(xml::Trim(input->text)) == rad;
  return false;
}

// Before the definitions: the surfaces' positions (flightsim's, but for the -norm positions
// above) and the constants.
void Reader::SupplyProperties(const Aircraft& ac, jsbsim::ProgramCompiler& compiler,
                              ProgramInputs& inputs) const {
  for (const NamedQuantity& n : kQuantities)
    if (IsSurface(n.quantity) && !UnwrittenNorm(n.property, n.quantity) &&
        !NormFromRad(n.property, n.quantity))
      Supply(compiler, inputs, n.property, n.quantity);
  for (const auto& [p, v] : Constants(ac)) compiler.Constant(p, v);
}

// After the definitions, the properties the terms read that no definition gives: flightsim's
// quantities, its constants, FlightGear's own (a default, with a warning); the rest is
// Compile's error.
void Reader::BindUnresolved(jsbsim::ProgramCompiler& compiler,
                            const std::map<std::string, std::string>& refused,
                            ProgramInputs& inputs) {
  // A system file's definition brings what it reads: again until nothing new is defined.
  for (bool defined = true; defined;) {
    defined = false;
    for (const std::string& p : compiler.Unresolved())
      defined |= BindOne(compiler, refused, p, inputs);
  }
}

// One unresolved property; true when a system file's definition of it was registered.
bool Reader::BindOne(jsbsim::ProgramCompiler& compiler,
                     const std::map<std::string, std::string>& refused, const std::string& p,
                     ProgramInputs& inputs) {
  if (const auto it = refused.find(p); it != refused.end()) throw InputError(it->second);
  const auto system = system_definitions_.find(p);
  const auto define_from_system = [&]() {
    const auto& [definition, file] = system->second;
    if (definition->name == "function")
      compiler.Define(p, *definition, file);
    else
      compiler.DefineComponent(*definition, file);
    return true;
  };
  bool bound = false;
  for (const NamedQuantity& n : kQuantities)
    if (p == n.property && NormFromRad(n.property, n.quantity) &&
        system != system_definitions_.end()) {
      return define_from_system();  // a system file's -norm of the -rad position (the f104's)
    } else if (p == n.property && UnwrittenNorm(n.property, n.quantity)) {
      compiler.Constant(p, 0.0);
      warnings_.push_back(file_ + ": the aerodynamics reads " + p +
                          ", which nothing in the file's flight controls writes; it is 0, as "
                          "in JSBSim");
      bound = true;
    } else if (p == n.property) {
      Supply(compiler, inputs, p, n.quantity);
      bound = true;
    }
  if (bound || BindPropulsion(compiler, p, inputs)) return false;
  if (IsWeightOnWheels(p)) {  // FGLGear's WOW: flightsim flies in the air, no gear on the ground
    compiler.Constant(p, 0.0);
    return false;
  }
  // FGFCS ties each configuration surface's -rad and -deg positions to one value (SetDsbPos,
  // SetDspPos): the one the file's flight controls do not write follows the one they do (the
  // F-16's aerodynamics read fcs/speedbrake-pos-rad, its FCS writes fcs/speedbrake-pos-deg).
  for (const char* surface : {"speedbrake", "spoiler"}) {
    const std::string rad = std::string("fcs/") + surface + "-pos-rad",
                      deg = std::string("fcs/") + surface + "-pos-deg";
    for (const auto& [read, written, factor] :
         {std::tuple{rad, deg, 1 / kJsbsimRadToDeg}, std::tuple{deg, rad, kJsbsimRadToDeg}}) {
      const auto writer = producers_.find(written);
      if (p != read || writer == producers_.end()) continue;
      const int line = writer->second->line;
      made_.push_back(MadeFunction(ScaledProduct(written, factor, line), line));
      compiler.Define(p, *made_.back(), file_);
      return true;
    }
  }
  if (p == "simulation/sim-time-sec") {
    // FGFDMExec's clock: a steady state has no time; 0, JSBSim's at run_ic (the p51d's buffet
    // sines, strength sin(2 pi f t), are then 0, their mean over a period).
    compiler.Constant(p, 0.0);
    warnings_.push_back(file_ +
                        ": the aerodynamics reads simulation/sim-time-sec, which a steady "
                        "state does not have; it is 0 (JSBSim's at run_ic)");
    return false;
  }
  if (const std::optional<Q> q = CommandFromSurface(p)) {
    Supply(compiler, inputs, p, *q);
    return false;
  }
  if (system != system_definitions_.end()) return define_from_system();
  if (const Element* d = Declared(p)) {
    compiler.Constant(p, xml::ParseNumber(AttributeOr(*d, "value", "0")).value_or(0.0));
    return false;
  }
  if (!p.empty() && p.front() == '/') {
    compiler.Constant(p, 0.0);
    warnings_.push_back(file_ + ": the aerodynamics reads " + p +
                        ", a FlightGear property flightsim does not have; it is 0");
  }
  return false;
}

}  // namespace flightsim::detail::fdm_config
