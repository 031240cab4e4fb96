// The properties flightsim supplies to a JSBSim aircraft's program: its state, its constants.
#include <string>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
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

// `property` an input of the program, bound to flightsim's `quantity`.
void Supply(jsbsim::ProgramCompiler& compiler, ProgramInputs& inputs, const std::string& property,
            Q quantity) {
  inputs.emplace_back(compiler.Input(property), quantity);
}

}  // namespace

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
  for (const std::string& p : compiler.Unresolved()) {
    if (const auto it = refused.find(p); it != refused.end()) throw InputError(it->second);
    bool bound = false;
    for (const NamedQuantity& n : kQuantities)
      if (p == n.property && UnwrittenNorm(n.property, n.quantity)) {
        compiler.Constant(p, 0.0);
        warnings_.push_back(file_ + ": the aerodynamics reads " + p +
                            ", which nothing in the file's flight controls writes; it is 0, as "
                            "in JSBSim");
        bound = true;
      } else if (p == n.property) {
        Supply(compiler, inputs, p, n.quantity);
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
}

}  // namespace flightsim::detail::fdm_config
