// The aircraft file's schema tables (aircraft_schema.hpp). Every key of the format is spelled
// here once; the bounds carry the reason they are where they are.
//
// Physical bounds (issue 15 item 2): each number is kept to a range where the arithmetic of the
// model means something. The ranges reach from a 10 g micro air vehicle (0.1 m span, 5 m/s)
// to ten times the heaviest aircraft flown (An-225: 6.4e5 kg, 905 m^2, 88 m span), so no real
// aircraft is refused; 4e-320 kg or 1e300 m^2 are, before they reach a solver as NaN or inf.
#include "flightsim/aircraft_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <stdexcept>

#include "flightsim/aircraft.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/types.hpp"

namespace flightsim {
namespace {

constexpr double kHalfPi = kPi / 2.0;

// --- checks --------------------------------------------------------------------------------

NumberCheck Positive(std::string_view must) {
  return {{0.0, kSchemaUnbounded, true, true}, must, ""};
}
NumberCheck NonNegative(std::string_view must) {
  return {{0.0, kSchemaUnbounded, false, true}, must, ""};
}
NumberCheck Within(double lo, double hi, std::string_view reason) {
  return {{lo, hi, false, false}, "", reason};
}
const NumberCheck kAngle{{-kHalfPi, kHalfPi, true, true}, "must be in (-pi/2, pi/2) rad", ""};
const NumberCheck kChordPosition{{-1.0, 2.0, true, true}, "must be in (-1, 2) (fraction of c)", ""};
// Nondimensional derivatives and coefficients: those of real aircraft are below 100 in
// magnitude (the 747's largest, Cmq, is -24); 1000 keeps every product of two finite.
const NumberCheck kCoefficient =
    Within(-1000.0, 1000.0, "coefficients of real aircraft are below 100");
// True airspeed: the model has no hovering and no hypersonic terms.
const NumberCheck kSpeedRange = Within(0.5, 1000.0, "from a hovering micro air vehicle to Mach 3");
// Density: ISA gives 0.089 kg/m^3 at 20 km and 1.225 at sea level; 2 covers the coldest day.
const NumberCheck kDensityRange = Within(0.01, 2.0, "ISA: 0.089 at 20 km, 1.225 at sea level");
const NumberCheck kIsaAltitude{
    {0.0, 20000.0, false, false}, "must be in [0, 20000] m (ISA model range)", ""};
const NumberCheck kLiftSlope = Within(1e-3, 20.0, "thin-aerofoil theory gives 2 pi = 6.28");
const NumberCheck kTailArea = Within(1e-4, 1e4, "from a micro air vehicle to 10x the An-225");
const NumberCheck kTailArm = Within(1e-3, 1000.0, "on the airframe");
const NumberCheck kBodyPosition = Within(-1000.0, 1000.0, "on the airframe");

// --- rule builders -------------------------------------------------------------------------

template <typename S, typename M>
KeyRule Number(std::string_view key, M S::*member, std::string_view default_text,
               std::vector<NumberCheck> checks, std::string_view unit, std::string_view meaning) {
  KeyRule r;
  r.key = key;
  r.kind = KeyKind::kNumber;
  r.required = default_text == "required";
  r.default_text = default_text;
  r.checks = std::move(checks);
  r.unit = unit;
  r.meaning = meaning;
  r.target = &typeid(S);
  r.set = [member](void* s, double v) { static_cast<S*>(s)->*member = v; };
  return r;
}

// A derivative or coefficient: optional, default 0, nondimensional.
template <typename S>
KeyRule Coefficient(std::string_view key, double S::*member, std::string_view meaning = "") {
  return Number(key, member, "0", {kCoefficient}, "", meaning);
}

KeyRule Other(std::string_view key, KeyKind kind, std::string_view default_text,
              std::string_view meaning, std::vector<NumberCheck> checks = {},
              std::string_view unit = "") {
  KeyRule r;
  r.key = key;
  r.kind = kind;
  r.required = default_text == "required";
  r.default_text = default_text;
  r.checks = std::move(checks);
  r.unit = unit;
  r.meaning = meaning;
  return r;
}

// Keys alike but for their names (the build-up's sub-blocks, the tables' coefficient lists).
std::vector<KeyRule> Alike(std::initializer_list<std::string_view> keys, KeyKind kind,
                           std::string_view default_text, std::string_view meaning,
                           std::string_view unit = "") {
  std::vector<KeyRule> rules;
  for (std::string_view key : keys)
    rules.push_back(Other(key, kind, default_text, meaning, {}, unit));
  return rules;
}

// The keys of one block from parts, in order.
std::vector<KeyRule> Join(std::initializer_list<std::vector<KeyRule>> parts) {
  std::vector<KeyRule> rules;
  for (const std::vector<KeyRule>& part : parts)
    rules.insert(rules.end(), part.begin(), part.end());
  return rules;
}

// A block's DAVE-ML model instead of its own terms: the model file, its inputs and its outputs.
std::vector<KeyRule> DavemlModel(std::string_view model, std::string_view outputs) {
  return {Other("daveml", KeyKind::kString, "none", model),
          Other("inputs", KeyKind::kMap, "with `daveml`",
                "model input -> flight quantity or constant (see DAVE-ML references)"),
          Other("outputs", KeyKind::kMap, "with `daveml`", outputs)};
}

using A = Aerodynamics;
using D = StabilityDerivatives;

std::vector<BlockSchema> BuildSchema() {
  std::vector<BlockSchema> s;
  s.push_back(
      {"",
       {Other("name", KeyKind::kString, "required", "one line of printable text"),
        Other("source", KeyKind::kString, "none", "where the numbers come from"),
        Number("mass", &Aircraft::mass, "required without `mass_properties`",
               {Positive("must be > 0 kg"), Within(0.01, 1e7, "10 g to 15x the An-225")}, "kg", ""),
        Other("inertia", KeyKind::kMap, "required without `mass_properties`", "below"),
        Other("mass_properties", KeyKind::kMap, "none",
              "mass, inertia and centre of mass from a DAVE-ML model, instead of `mass` and "
              "`inertia`"),
        Other("geometry", KeyKind::kMap, "required", "below"),
        Other("propulsion", KeyKind::kMap, "none (a glider)", "below"),
        Other("aerodynamics", KeyKind::kMap, "this or `stability_derivatives`, or both",
              "build-up coefficients for the nonlinear model"),
        Other("controls", KeyKind::kMap, "defaults below", "deflection limits"),
        Other("flying_qualities", KeyKind::kMap, "none",
              "MIL-F-8785C class and flight-phase category"),
        Other("condition", KeyKind::kMap, "with `aerodynamics`",
              "default flight condition of every command"),
        Other("stability_derivatives", KeyKind::kMap, "none",
              "textbook derivatives at one reference condition (linear commands)"),
        Other("configuration", KeyKind::kMap, "none",
              "geometry for the derivative estimates of the notes' ch. 4"),
        Other("jsbsim", KeyKind::kMap, "none",
              "a JSBSim aircraft file instead of `mass` ... `stability_derivatives` "
              "(docs/jsbsim.md)")}});
  const NumberCheck fraction{{0.0, 1.0, false, false}, "must be in [0, 1]", ""};
  s.push_back({"jsbsim",
               {Other("file", KeyKind::kString, "required",
                      "the JSBSim aircraft file (<fdm_config>; path from the aircraft file)"),
                Number("fuel", &JsbsimOptions::fuel, "the file's contents", {fraction}, "",
                       "every tank's contents, a fraction of its capacity"),
                Number("flaps", &JsbsimOptions::flaps_deg, "0",
                       {{{0.0, 90.0, false, false}, "must be in [0, 90] deg", ""}}, "deg",
                       "fcs/flap-pos-deg"),
                Other("gear_down", KeyKind::kBool, "false",
                      "gear/gear-pos-norm 1 (else 0 where the FCS moves the gear)"),
                Number("speedbrake", &JsbsimOptions::speedbrake, "0", {fraction}, "",
                       "fcs/speedbrake-pos-norm"),
                Number("spoilers", &JsbsimOptions::spoilers, "0", {fraction}, "",
                       "fcs/spoiler-pos-norm")}});
  s.push_back(
      {"mass_properties",
       {Other("daveml", KeyKind::kString, "required",
              "a DAVE-ML mass-properties model (path from the aircraft file)"),
        Other("inputs", KeyKind::kMap, "required", "model input -> constant in the model's units"),
        Other("outputs", KeyKind::kMap, "required",
              "model output -> `mass`, `Ixx`, `Iyy`, `Izz` (required), `Ixz`, `cg_x`, "
              "`cg_y`, `cg_z` (centre of mass from the moment reference centre, body "
              "axes)")}});
  const NumberCheck inertia_range = Within(1e-7, 1e10, "10 g micro air vehicle to 100x a 747");
  s.push_back({"inertia",
               {Number("Ixx", &Inertia::Ixx, "required",
                       {Positive("must be > 0 kg m^2"), inertia_range}, "kg m^2", "body x"),
                Number("Iyy", &Inertia::Iyy, "required",
                       {Positive("must be > 0 kg m^2"), inertia_range}, "kg m^2", "body y"),
                Number("Izz", &Inertia::Izz, "required",
                       {Positive("must be > 0 kg m^2"), inertia_range}, "kg m^2", "body z"),
                Number("Ixz", &Inertia::Ixz, "0", {}, "kg m^2",
                       "product of inertia; needs Ixz^2 < Ixx Izz")}});
  s.push_back(
      {"geometry",
       {Number("S", &Geometry::S, "required",
               {Positive("must be > 0 m^2"), Within(1e-3, 1e4, "10 g MAV to 10x the An-225")},
               "m^2", "wing area"),
        Number("c", &Geometry::c, "required",
               {Positive("must be > 0 m"), Within(1e-3, 100.0, "the 747's is 8.3 m")}, "m",
               "mean aerodynamic chord"),
        Number("b", &Geometry::b, "required",
               {Positive("must be > 0 m"), Within(1e-2, 1000.0, "the An-225's is 88 m")}, "m",
               "span")}});
  s.push_back(
      {"propulsion",
       Join(
           {{Other("engines", KeyKind::kList, "required without `daveml`",
                   "list of engines `{max_thrust, position, angle}`; `[]`: none (a glider)")},
            DavemlModel("a DAVE-ML thrust model (path from the aircraft file) instead of `engines`",
                        "model output -> `Fx` (required), `Fy`, `Fz`, `L`, `M`, `N`"),
            {Number("density_exponent", &Propulsion::density_exponent, "0",
                    {Within(0.0, 2.0, "about 0.7 for a jet, 1 for a piston engine")}, "",
                    "n of the thrust lapse (rho/rho0)^n"),
             Number("speed_exponent", &Propulsion::speed_exponent, "0",
                    {Within(-2.0, 2.0, "0 constant thrust, -1 constant power")}, "",
                    "m of (V/V_ref)^m"),
             Number("reference_speed", &Propulsion::reference_speed,
                    "required where `speed_exponent` is not 0",
                    {Positive("must be > 0 m/s"), kSpeedRange}, "m/s", "V_ref"),
             Other("angular_momentum", KeyKind::kVector3, "[0, 0, 0]",
                   "h* of spinning rotors, body axes (notes eq. 2.7)",
                   {Within(-1e7, 1e7, "a 747's four rotors hold about 1e5")}, "kg m^2/s")}})});
  s.push_back(
      {"propulsion.engines[]",
       {Number("max_thrust", &Engine::max_thrust, "required",
               {NonNegative("must be >= 0 N"), Within(0.0, 1e7, "the largest engine gives 5e5 N")},
               "N", "at rho0 = 1.225 kg/m^3 and V_ref"),
        Other("position", KeyKind::kVector3, "required", "`[x, y, z]` body axes from the CG",
              {kBodyPosition}, "m"),
        Number("angle", &Engine::angle, "0", {kAngle}, "rad",
               "thrust line tilted up from x_B (thrust z component = -T sin angle)")}});
  s.push_back(
      {"aerodynamics",
       Join({{Number("reference_mach", &A::reference_mach,
                     "required where any of `CLM`, `CDM`, `CmM` is not 0",
                     {NonNegative("must be >= 0"), Within(0.0, 5.0, "the Mach terms are linear")},
                     "", "M_ref of the Mach terms"),
              Number("alpha_max", &A::alpha_max, "none",
                     {{{0.0, kHalfPi, true, true}, "must be in (0, pi/2) rad", ""}}, "rad",
                     "validity of the model (stall); trim beyond it fails"),
              Other("from_configuration", KeyKind::kBool, "false",
                    "every term the file does not give is the `configuration`'s estimate")},
             DavemlModel("a DAVE-ML aerodynamic model (path from the aircraft file) instead of "
                         "the build-up terms",
                         "model output -> `CX`, `CY`, `CZ`, `Cl`, `Cm`, `Cn` (all required)"),
             {Other("tables", KeyKind::kMap, "none",
                    "coefficient tables instead of the build-up terms (see Tables)")},
             Alike({"lift", "drag", "pitch", "side", "roll", "yaw"}, KeyKind::kMap, "none",
                   "below")})});
  s.push_back(
      {"aerodynamics.lift",
       {Coefficient("CL0", &A::CL0), Coefficient("CLa", &A::CLa), Coefficient("CLadot", &A::CLadot),
        Coefficient("CLq", &A::CLq), Coefficient("CLde", &A::CLde), Coefficient("CLM", &A::CLM)}});
  s.push_back(
      {"aerodynamics.drag",
       {Number("CD0", &A::CD0, "0", {NonNegative("must be >= 0"), kCoefficient}, "",
               "zero-lift drag"),
        Coefficient("CDa", &A::CDa),
        Number("K", &A::K, "0", {NonNegative("must be >= 0 (induced drag K CL^2)"), kCoefficient},
               "", "induced drag K CL^2"),
        Coefficient("CDde", &A::CDde), Coefficient("CDM", &A::CDM)}});
  s.push_back(
      {"aerodynamics.pitch",
       {Coefficient("Cm0", &A::Cm0), Coefficient("Cma", &A::Cma), Coefficient("Cmadot", &A::Cmadot),
        Coefficient("Cmq", &A::Cmq), Coefficient("Cmde", &A::Cmde), Coefficient("CmM", &A::CmM)}});
  s.push_back(
      {"aerodynamics.side",
       {Coefficient("CYb", &A::CYb), Coefficient("CYp", &A::CYp), Coefficient("CYr", &A::CYr),
        Coefficient("CYda", &A::CYda), Coefficient("CYdr", &A::CYdr)}});
  s.push_back(
      {"aerodynamics.roll",
       {Coefficient("Clb", &A::Clb), Coefficient("Clp", &A::Clp), Coefficient("Clr", &A::Clr),
        Coefficient("Clda", &A::Clda), Coefficient("Cldr", &A::Cldr)}});
  s.push_back(
      {"aerodynamics.yaw",
       {Coefficient("Cnb", &A::Cnb), Coefficient("Cnp", &A::Cnp), Coefficient("Cnr", &A::Cnr),
        Coefficient("Cnda", &A::Cnda), Coefficient("Cndr", &A::Cndr)}});
  s.push_back(
      {"aerodynamics.tables",
       Join({{Other("axes", KeyKind::kChoice, "required",
                    "`body`: CX CY CZ Cl Cm Cn, body-axis rates; `stability`: CL CD CY Cl Cm Cn in "
                    "the stability axes of alpha, stability-axis rates"),
              Other("cg_from_mrc", KeyKind::kVector3, "[0, 0, 0]",
                    "`[x, y, z]` the centre of mass from the moment reference centre, body axes",
                    {kBodyPosition}, "m"),
              Other("CX", KeyKind::kList, "with `axes: body`", "tables summed (below)")},
             Alike({"CZ"}, KeyKind::kList, "with `axes: body`", "tables summed"),
             Alike({"CL", "CD"}, KeyKind::kList, "with `axes: stability`", "tables summed"),
             Alike({"CY", "Cl", "Cm", "Cn"}, KeyKind::kList, "required", "tables summed")})});
  s.push_back(
      {"aerodynamics.tables.*[]",
       {Other("breakpoints", KeyKind::kMap, "required",
              "1 to 4 independent variables (below) -> their breakpoints"),
        Other("values", KeyKind::kList, "required",
              "one per grid point, the last variable changing fastest", {kCoefficient}),
        Other("extrapolate", KeyKind::kChoice, "`hold`",
              "beyond the breakpoints: `hold` the end value, `linear` extend the end cell, "
              "`refuse` (stops trim and simulation)"),
        Other("times", KeyKind::kChoice, "none",
              "`p_hat`, `q_hat`, `r_hat` or `alphadot_hat`: the table is a derivative, times that "
              "rate")}});
  {
    const char* const kBreakpoints = "strictly increasing, at least 2";
    s.push_back({"aerodynamics.tables.*[].breakpoints",
                 Join({Alike({"alpha", "beta"}, KeyKind::kList, "none", kBreakpoints, "rad"),
                       Alike({"mach"}, KeyKind::kList, "none", kBreakpoints),
                       Alike({"elevator", "aileron", "rudder"}, KeyKind::kList, "none",
                             kBreakpoints, "rad"),
                       {Other("p_hat", KeyKind::kList, "none", "p b/2V; strictly increasing"),
                        Other("q_hat", KeyKind::kList, "none", "q c/2V; strictly increasing"),
                        Other("r_hat", KeyKind::kList, "none", "r b/2V; strictly increasing")}})});
  }
  s.push_back(
      {"stability_derivatives",
       {Other("condition", KeyKind::kMap, "required", "the reference condition, below"),
        Number("CL0", &D::CL0, "required", {kCoefficient}, "", "lift of the reference flight"),
        Number("CD0", &D::CD0, "required", {NonNegative("must be >= 0"), kCoefficient}, "",
               "drag of the reference flight"),
        Other("longitudinal", KeyKind::kMap, "none", "below"),
        Other("lateral", KeyKind::kMap, "none", "below"),
        Other("control", KeyKind::kMap, "none", "below")}});
  s.push_back(
      {"stability_derivatives.condition",
       {Number("altitude", &D::altitude, "required", {kIsaAltitude}, "m", "ISA geopotential"),
        Number("speed", &D::speed, "required", {Positive("must be > 0 m/s"), kSpeedRange}, "m/s",
               "true airspeed"),
        Number("theta0", &D::theta0, "0", {kAngle}, "rad", "pitch attitude"),
        Number("density", &D::density, "ISA", {Positive("must be > 0 kg/m^3"), kDensityRange},
               "kg/m^3", "overrides ISA")}});
  s.push_back(
      {"stability_derivatives.longitudinal",
       {Coefficient("Cxu", &D::Cxu), Coefficient("Cxa", &D::Cxa), Coefficient("Cxq", &D::Cxq),
        Coefficient("Cxadot", &D::Cxadot), Coefficient("Czu", &D::Czu), Coefficient("Cza", &D::Cza),
        Coefficient("Czq", &D::Czq), Coefficient("Czadot", &D::Czadot), Coefficient("Cmu", &D::Cmu),
        Coefficient("Cma", &D::Cma), Coefficient("Cmq", &D::Cmq),
        Coefficient("Cmadot", &D::Cmadot)}});
  s.push_back(
      {"stability_derivatives.lateral",
       {Coefficient("Cyb", &D::Cyb), Coefficient("Cyp", &D::Cyp), Coefficient("Cyr", &D::Cyr),
        Coefficient("Clb", &D::Clb), Coefficient("Clp", &D::Clp), Coefficient("Clr", &D::Clr),
        Coefficient("Cnb", &D::Cnb), Coefficient("Cnp", &D::Cnp), Coefficient("Cnr", &D::Cnr)}});
  s.push_back(
      {"stability_derivatives.control",
       {Coefficient("Cxde", &D::Cxde), Coefficient("Cxdp", &D::Cxdp, "per unit throttle"),
        Coefficient("Czde", &D::Czde), Coefficient("Czdp", &D::Czdp, "per unit throttle"),
        Coefficient("Cmde", &D::Cmde),
        Coefficient("Cmdedot", &D::Cmdedot, "per nondimensional rate (notes eq. 3.18)"),
        Coefficient("Cmdp", &D::Cmdp, "per unit throttle"), Coefficient("Cyda", &D::Cyda),
        Coefficient("Cydr", &D::Cydr), Coefficient("Clda", &D::Clda),
        Coefficient("Cldadot", &D::Cldadot, "per nondimensional rate (notes eq. 3.20)"),
        Coefficient("Cldr", &D::Cldr), Coefficient("Cnda", &D::Cnda), Coefficient("Cndr", &D::Cndr),
        Coefficient("Cndrdot", &D::Cndrdot, "per nondimensional rate (notes eq. 3.20)")}});
  s.push_back(
      {"configuration",
       {Number("h", &Configuration::h, "required", {kChordPosition}, "fraction of c",
               "centre of gravity, h (4.4)"),
        Other("wing_body", KeyKind::kMap, "required", "below"),
        Other("horizontal_tail", KeyKind::kMap, "required", "below"),
        Other("vertical_tail", KeyKind::kMap, "none", "without it no lateral estimates"),
        Other("propulsion", KeyKind::kMap, "none", "below"),
        Other("drag", KeyKind::kMap, "`aerodynamics.drag`; required without `aerodynamics`",
              "polar CD = CD0 + CDa alpha + K CL^2 (4.8, 4.9)"),
        Other("mach", KeyKind::kMap, "`aerodynamics` Mach terms", "per unit Mach (4.16-4.18)")}});
  using WB = WingBody;
  s.push_back(
      {"configuration.wing_body",
       {Number("a_wb", &WB::a_wb, "required", {Positive("must be > 0 1/rad"), kLiftSlope}, "1/rad",
               "wing-body lift-curve slope, a_wb (4.3)"),
        Number("h_nwb", &WB::h_nwb, "required", {kChordPosition}, "fraction of c",
               "wing-body aerodynamic centre (4.3, 4.4)"),
        Coefficient("Cm_ac", &WB::Cm_ac, "pitching moment about it at zero wing-body lift"),
        Coefficient("dCm_ac_dalpha", &WB::dCm_ac_dalpha, "its slope, 1/rad (4.10, 4.12)"),
        Number("alpha0_wb", &WB::alpha0_wb, "0", {kAngle}, "rad",
               "body-axis alpha of zero wing-body lift: alpha_wb = alpha - alpha0_wb"),
        Number("h_0", &WB::h_0, "none", {kChordPosition}, "fraction of c",
               "cg at which (c_zq)_wb = 0 (4.22-4.24); without it the wing-body q terms are 0"),
        Coefficient("dCm_ac_dq_hat", &WB::dCm_ac_dq_hat, "d c_mACwb / d q_hat (4.26)")}});
  using HT = HorizontalTail;
  s.push_back(
      {"configuration.horizontal_tail",
       {Number("S_t", &HT::S_t, "required", {Positive("must be > 0 m^2"), kTailArea}, "m^2",
               "area (4.3, 4.5)"),
        Number("l_t", &HT::l_t, "required",
               {Positive("must be > 0 m (tail aft of the cg)"), kTailArm}, "m",
               "cg to tail aerodynamic centre at this file's `h` (4.5, 4.19)"),
        Number("a_t", &HT::a_t, "required", {Positive("must be > 0 1/rad"), kLiftSlope}, "1/rad",
               "tail lift-curve slope (4.3)"),
        Number("i_t", &HT::i_t, "0", {kAngle}, "rad", "incidence: alpha_t = alpha_wb - eps - i_t"),
        Number("eta_t", &HT::eta_t, "1", {{{0.0, 1.5, true, false}, "must be in (0, 1.5]", ""}}, "",
               "dynamic-pressure ratio; multiplies every tail lift term"),
        Number("deps_dalpha", &HT::deps_dalpha, "0",
               {{{0.0, 1.0, false, true}, "must be in [0, 1)", ""}}, "",
               "downwash gradient (4.28-4.32)"),
        Number("eps0", &HT::eps0, "0", {kAngle}, "rad",
               "downwash at zero wing-body lift: eps = eps0 + deps_dalpha alpha_wb")}});
  using VT = VerticalTail;
  s.push_back({"configuration.vertical_tail",
               {Number("S_f", &VT::S_f, "required", {Positive("must be > 0 m^2"), kTailArea}, "m^2",
                       "fin area (4.35)"),
                Number("l_f", &VT::l_f, "required",
                       {Positive("must be > 0 m (fin aft of the cg)"), kTailArm}, "m",
                       "cg to fin aerodynamic centre along x at this file's `h` (4.38-4.42)"),
                Number("z_f", &VT::z_f, "required", {kBodyPosition}, "m",
                       "fin aerodynamic centre above the cg (4.36)"),
                Number("a_f", &VT::a_f, "required", {Positive("must be > 0 1/rad"), kLiftSlope},
                       "1/rad", "fin lift-curve slope (4.35)"),
                Number("dsigma_dbeta", &VT::dsigma_dbeta, "0",
                       {{{-kSchemaUnbounded, 1.0, true, true},
                         "must be < 1 (the fin must see some sideslip)",
                         ""},
                        kCoefficient},
                       "", "sidewash gradient (4.35)"),
                Coefficient("dsigma_dp_hat", &VT::dsigma_dp_hat, "(4.36)"),
                Coefficient("dsigma_dr_hat", &VT::dsigma_dr_hat, "(4.39)")}});
  using CP = ConfigurationPropulsion;
  s.push_back(
      {"configuration.propulsion",
       {Coefficient("dCm_p_dalpha", &CP::dCm_p_dalpha, "propulsive pitching-moment slope (4.10)"),
        Number("CTu", &CP::CTu, "(m - 2) c_T0", {kCoefficient}, "",
               "d c_T / d u_hat (4.16-4.18); default from `propulsion.speed_exponent` m"),
        Coefficient("CTM", &CP::CTM, "d c_T / d Mach (4.16)"),
        Coefficient("dCD_dCT", &CP::dCD_dCT, "slipstream effect (4.16)"),
        Coefficient("dCL_dCT", &CP::dCL_dCT, "slipstream effect (4.17)"),
        Coefficient("dCm_dCT", &CP::dCm_dCT, "slipstream effect (4.18)")}});
  using K = Configuration;
  s.push_back(
      {"configuration.drag",
       {Number("CD0", &K::CD0, "required", {NonNegative("must be >= 0"), kCoefficient}, "",
               "zero-lift drag"),
        Number("CDa", &K::CDa, "0", {kCoefficient}, "", ""),
        Number("K", &K::K, "0", {NonNegative("must be >= 0 (induced drag K CL^2)"), kCoefficient},
               "", "induced drag")}});
  s.push_back({"configuration.mach",
               {Number("CLM", &K::CLM, "0", {kCoefficient}, "", ""),
                Number("CDM", &K::CDM, "0", {kCoefficient}, "", ""),
                Number("CmM", &K::CmM, "0", {kCoefficient}, "", "")}});
  s.push_back({"controls",
               {Other("elevator", KeyKind::kMap, "+-0.35 rad", "`{min, max}`"),
                Other("aileron", KeyKind::kMap, "+-0.35 rad", "`{min, max}`"),
                Other("rudder", KeyKind::kMap, "+-0.5 rad", "`{min, max}`"),
                Other("throttle", KeyKind::kMap, "[0, 1]", "`{min, max}`")}});
  for (const char* surface : {"elevator", "aileron", "rudder"}) {
    s.push_back({std::string("controls.") + surface,
                 {Number("min", &ControlLimit::min, "default above", {kAngle}, "rad", "< max"),
                  Number("max", &ControlLimit::max, "default above", {kAngle}, "rad", "> min")}});
  }
  const NumberCheck throttle{{0.0, 1.0, false, false}, "must be in [0, 1]", ""};
  s.push_back({"controls.throttle",
               {Number("min", &ControlLimit::min, "0", {throttle}, "", "< max"),
                Number("max", &ControlLimit::max, "1", {throttle}, "", "> min")}});
  s.push_back(
      {"flying_qualities",
       {Other("class", KeyKind::kChoice, "required", "I, II, III or IV (MIL-F-8785C)"),
        Other("category", KeyKind::kChoice, "required", "A, B or C (MIL-F-8785C flight phase)")}});
  s.push_back({"condition",
               {Number("altitude", &Condition::altitude, "required", {kIsaAltitude}, "m",
                       "ISA geopotential"),
                Number("speed", &Condition::speed, "this or `mach`",
                       {Positive("must be > 0 m/s"), kSpeedRange}, "m/s", "true airspeed"),
                Number("mach", &Condition::mach, "this or `speed`",
                       {Positive("must be > 0"), Within(0.001, 3.0, "0.3 m/s to Mach 3")}, "",
                       "Mach number"),
                Number("gamma", &Condition::gamma, "0", {kAngle}, "rad", "flight-path angle"),
                Number("density", &Condition::density, "ISA",
                       {Positive("must be > 0 kg/m^3"), kDensityRange}, "kg/m^3",
                       "scales ISA density by one constant factor; a new altitude drops it")}});
  return s;
}

std::string Bound(double v) {
  if (v == kHalfPi) return "pi/2";
  if (v == -kHalfPi) return "-pi/2";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

SchemaInterval Intersect(const SchemaInterval& a, const SchemaInterval& b) {
  SchemaInterval r = a;
  if (b.lo > r.lo || (b.lo == r.lo && b.lo_open)) {
    r.lo = b.lo;
    r.lo_open = b.lo_open;
  }
  if (b.hi < r.hi || (b.hi == r.hi && b.hi_open)) {
    r.hi = b.hi;
    r.hi_open = b.hi_open;
  }
  return r;
}

std::string Format(const SchemaInterval& i) {
  const bool lo = std::isfinite(i.lo), hi = std::isfinite(i.hi);
  if (!lo && !hi) return "any";
  if (!hi) return std::string(i.lo_open ? "> " : ">= ") + Bound(i.lo);
  if (!lo) return std::string(i.hi_open ? "< " : "<= ") + Bound(i.hi);
  return std::string(i.lo_open ? "(" : "[") + Bound(i.lo) + ", " + Bound(i.hi) +
         (i.hi_open ? ")" : "]");
}

}  // namespace

std::vector<std::string> BlockSchema::Allowed() const {
  std::vector<std::string> names;
  for (const KeyRule& r : keys) names.emplace_back(r.key);
  return names;
}

const KeyRule& BlockSchema::Rule(std::string_view key) const {
  for (const KeyRule& r : keys) {
    if (r.key == key) return r;
  }
  throw std::logic_error("aircraft schema: no key '" + std::string(key) + "' in block '" + path +
                         "'");
}

const std::vector<BlockSchema>& AircraftSchema() {
  static const std::vector<BlockSchema> schema = BuildSchema();
  return schema;
}

const BlockSchema& SchemaBlock(std::string_view path) {
  for (const BlockSchema& b : AircraftSchema()) {
    if (b.path == path) return b;
  }
  throw std::logic_error("aircraft schema: no block '" + std::string(path) + "'");
}

std::string LegalRange(const KeyRule& rule) {
  SchemaInterval legal;
  for (const NumberCheck& c : rule.checks) legal = Intersect(legal, c.legal);
  return Format(legal);
}

std::string CheckMessage(const KeyRule& rule, const NumberCheck& check) {
  if (!check.must.empty()) return std::string(check.must);
  std::string m = "must be in " + Format(check.legal);
  if (!rule.unit.empty()) m += " " + std::string(rule.unit);
  if (!check.reason.empty()) m += " (" + std::string(check.reason) + ")";
  return m;
}

}  // namespace flightsim
