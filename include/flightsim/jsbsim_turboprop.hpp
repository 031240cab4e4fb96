// JSBSim's turboprop engine (FGTurboProp, src/models/propulsion/FGTurboProp.cpp, JSBSim 1.3.3) at
// its steady state: the shaft power it hands its propeller, templated on the scalar (double for
// simulation, ceres::Jet for trim). The propeller's balance (governed rpm or fixed-pitch rpm) is
// jsbsim_propulsion.hpp's, shared with the piston engine; read by src/jsbsim_turboprop_read.cpp.
//
// Steady state (FGTurboProp::Calculate in its tpRun phase, as FGPropulsion::GetSteadyState runs
// it after the trim phase's tpTrim): the spool N1 = ExpSeek(N1, IdleN1 + throttle (MaxN1 -
// IdleN1), ...) settles at its target, so
//   N1 = IdleN1 + throttle (MaxN1 - IdleN1),
//   HP = min(EnginePowerRPM_N1(engine rpm, N1) EnginePowerVC(), MaxPower)      (FGTurboProp::Run)
// and the propeller receives HP * 550 ft lbf/s (FGTurboProp::Calculate). What does not enter the
// loads (fuel flow and CombustionEfficiency_N1, ITT_N1, oil) is not modelled. JSBSim's defaults
// for what flightsim cannot set, as FGTurboProp::SetDefaults leaves them: the condition lever 0
// (Condition >= 10 stops the engine), not reversed (so the beta range and reverse power never
// apply), generator power on. The IELU torque limiter (<ielumaxtorque>) is not modelled: a
// steady state whose propeller torque exceeds it is refused (NoSolutionError), see
// TurbopropWithinIelu.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "flightsim/tables.hpp"

namespace flightsim::jsbsim {

// The properties FGTurboProp's EnginePowerVC table reads (the fleet's read both).
enum class TurbopropPowerInput {
  kPressurePsf,  // atmosphere/P-psf
  kVeKts,        // velocities/ve-kts = Vt sqrt(rho / rho0), kt
};

// FGTurboProp with the values of its Load (FGTurboProp::SetDefaults for what a file leaves out).
struct TurbopropEngine {
  double idle_n1 = 30.0, max_n1 = 100.0;  // %: <idlen1>, <maxn1>
  double max_power_hp = 0.0;              // <maxpower>: required (JSBSim leaves it unset)
  double ielu_max_torque_ftlbf = -1.0;    // <ielumaxtorque>; -1 none
  GriddedTable power_rpm_n1;  // EnginePowerRPM_N1: hp of engine rpm (rows), N1 (columns)
  GriddedTable power_vc;      // EnginePowerVC: the factor on it, of power_vc_inputs
  std::vector<TurbopropPowerInput> power_vc_inputs;  // one per axis of power_vc, in its order
};

// velocities/ve-kts as FGAuxiliary::Run has it, sqrt(2 qbar / StdDaySLdensity) with JSBSim's own
// sea-level density (FGAtmosphere: StdDaySLpressure / (Reng0 StdDaySLtemperature), Reng0 =
// Rstar / Mair in its English units; 0.00237691175 slug/ft^3, 1.2250100 kg/m^3, 8e-6 above
// ISA's 1.225): of the true airspeed squared (m^2/s^2) and the density (slug/ft^3).
template <typename T>
T EquivalentAirspeedKts(const T& airspeed_squared, const T& density_slugft3) {
  using std::sqrt;
  constexpr double kgtoslug = 0.06852168, fttom = 0.3048;  // FGJSBBase
  constexpr double rstar = 8.31432 * kgtoslug / (1.8 * fttom * fttom);
  constexpr double mair = 28.9645 * kgtoslug / 1000.0;
  constexpr double sl_density = 2116.228 / (rstar / mair * 518.67);  // slug/ft^3
  return sqrt(airspeed_squared * (density_slugft3 / sl_density)) / (1852.0 / 3600.0);
}

// The settled spool speed at throttle 0..1 (ExpSeek's fixed point in FGTurboProp::Run), %.
template <typename T>
T TurbopropN1(const TurbopropEngine& e, const T& throttle) {
  return e.idle_n1 + throttle * (e.max_n1 - e.idle_n1);
}

// FGTurboProp::Run's power at the steady state, hp: at engine speed `engine_rpm` (the
// propeller's rpm times its gear ratio, FGPropeller::GetEngineRPM), throttle 0..1, ambient
// pressure (psf) and equivalent airspeed (kt). MaxPower caps it: there its derivative is 0.
template <typename T>
T TurbopropPowerHp(const TurbopropEngine& e, const T& engine_rpm, const T& throttle,
                   const T& pressure_psf, const T& ve_kts) {
  const T rpm_n1[2] = {engine_rpm, TurbopropN1(e, throttle)};
  const T by_input[2] = {pressure_psf, ve_kts};
  T vc[kMaxTableDimensions];
  for (std::size_t k = 0; k < e.power_vc_inputs.size(); ++k)
    vc[k] = by_input[static_cast<int>(e.power_vc_inputs[k])];
  const T hp = InterpolateTable(e.power_rpm_n1, rpm_n1) * InterpolateTable(e.power_vc, vc);
  return hp > e.max_power_hp ? T(e.max_power_hp) : hp;
}

// FGTurboProp's IELU limiter (FGTurboProp::Calculate: with the condition lever below 1 it winds
// the throttle down while |propeller torque| > ielumaxtorque) has no steady state of its own in
// JSBSim's 0.5 s steps of GetSteadyState (it hunts around the limit): a state whose torque
// `torque_ftlbf` (FGPropeller::GetTorque, the engine's power over the propeller's omega) exceeds
// the limit is refused rather than answered with the unlimited power.
inline void TurbopropWithinIelu(const TurbopropEngine& e, const std::string& name,
                                double torque_ftlbf, double throttle) {
  if (e.ielu_max_torque_ftlbf > 0.0 && std::abs(torque_ftlbf) > e.ielu_max_torque_ftlbf)
    throw NoSolutionError("turboprop engine '" + name + "' at throttle " + FormatNumber(throttle) +
                          ": propeller torque " + FormatNumber(std::abs(torque_ftlbf)) +
                          " ft lbf above its ielumaxtorque " +
                          FormatNumber(e.ielu_max_torque_ftlbf) +
                          ": the IELU torque limiter is not modelled by flightsim");
}

}  // namespace flightsim::jsbsim
