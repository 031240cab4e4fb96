// The aircraft as plain data: what an aircraft file says, in SI units and radians.
// Parameters stay double; only state and controls are templated (see dynamics.hpp).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flightsim/types.hpp"

namespace flightsim {

struct DavemlAerodynamics;  // daveml_aircraft.hpp
struct DavemlPropulsion;
struct TablesAerodynamics;  // tables_aerodynamics.hpp
struct JsbsimAerodynamics;  // jsbsim_aircraft.hpp
namespace jsbsim {
struct Propulsion;  // jsbsim_propulsion.hpp
}

// Inertia tensor in body axes, notes eq. (2.6): I_B = [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0,
// Izz]].
struct Inertia {
  double Ixx = 0, Iyy = 0, Izz = 0, Ixz = 0;  // kg m^2
  Eigen::Matrix3d Tensor() const {
    Eigen::Matrix3d I;
    I << Ixx, 0, -Ixz, 0, Iyy, 0, -Ixz, 0, Izz;
    return I;
  }
};

struct Geometry {
  double S = 0;  // wing area, m^2
  double c = 0;  // mean aerodynamic chord, m
  double b = 0;  // span, m
};

struct Engine {
  double max_thrust = 0;                               // N, at rho0 and V_ref
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // body axes from the CG, m
  double angle = 0;                                    // thrust line tilted up from x_B, rad
};

// T = dp * max_thrust * (rho/rho0)^n * (V/V_ref)^m for every engine.
struct Propulsion {
  std::vector<Engine> engines;
  double density_exponent = 0;  // n
  double speed_exponent = 0;    // m (0: constant thrust, -1: constant power)
  double reference_speed = 1;   // V_ref, m/s
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();  // h*, kg m^2/s (notes eq. 2.7)
  // `propulsion.daveml`: the thrust is this model's (then `engines` is empty).
  std::shared_ptr<const DavemlPropulsion> daveml;
  // A JSBSim aircraft file's engines (then `engines` is empty), and the CG they act about, in
  // the file's structural frame (x aft, y right, z up), m.
  std::shared_ptr<const jsbsim::Propulsion> jsbsim;
  Eigen::Vector3d jsbsim_cg = Eigen::Vector3d::Zero();
};

// Nondimensional build-up coefficients (interface "Aerodynamic axes and the precise model").
// Lift, drag and pitch in the stability axes of the instantaneous alpha; side force along y_B;
// roll and yaw in the same stability axes with stability-axis rates.
struct Aerodynamics {
  double reference_mach = 0;
  std::optional<double> alpha_max;  // rad, validity of the model (stall)
  // lift
  double CL0 = 0, CLa = 0, CLadot = 0, CLq = 0, CLde = 0, CLM = 0;
  // drag: CD = CD0 + CDa*alpha + K*CL^2 + CDde*de + CDM*(M - M_ref)
  double CD0 = 0, CDa = 0, K = 0, CDde = 0, CDM = 0;
  // pitch
  double Cm0 = 0, Cma = 0, Cmadot = 0, Cmq = 0, Cmde = 0, CmM = 0;
  // side force
  double CYb = 0, CYp = 0, CYr = 0, CYda = 0, CYdr = 0;
  // roll
  double Clb = 0, Clp = 0, Clr = 0, Clda = 0, Cldr = 0;
  // yaw
  double Cnb = 0, Cnp = 0, Cnr = 0, Cnda = 0, Cndr = 0;
  // `aerodynamics.daveml`: every coefficient is this model's (then the terms above are 0;
  // AeroCoefficientsAt in dynamics.hpp is the one place that chooses).
  std::shared_ptr<const DavemlAerodynamics> daveml;
  // `aerodynamics.tables`: every coefficient is these tables' (then the terms above are 0).
  std::shared_ptr<const TablesAerodynamics> tables;
  // A JSBSim aircraft file's aerodynamics: every coefficient is its axes' (then the terms above
  // are 0).
  std::shared_ptr<const JsbsimAerodynamics> jsbsim;
};

struct ControlLimit {
  double min = 0, max = 0;
};

struct ControlLimits {
  ControlLimit elevator{-0.35, 0.35};
  ControlLimit aileron{-0.35, 0.35};
  ControlLimit rudder{-0.5, 0.5};
  ControlLimit throttle{0.0, 1.0};
  const ControlLimit& operator[](int i) const {
    const ControlLimit* all[kNumControls] = {&elevator, &aileron, &rudder, &throttle};
    return *all[i];
  }
};

// MIL-F-8785C aircraft class (1..4 for I..IV) and flight-phase category ('A', 'B', 'C').
struct FlyingQualities {
  int aircraft_class = 0;
  char category = 0;
};

// A flight condition: ISA altitude, true airspeed or Mach, flight path angle, optional density.
struct Condition {
  double altitude = 0;            // m
  std::optional<double> speed;    // m/s true airspeed
  std::optional<double> mach;     // instead of speed
  double gamma = 0;               // rad
  std::optional<double> density;  // kg/m^3, overrides ISA at this altitude
};

// Textbook nondimensional stability derivatives at one reference condition, stability axes of
// that condition (notes Table 3.2, §3.3).
struct StabilityDerivatives {
  double altitude = 0, speed = 0, theta0 = 0;
  std::optional<double> density;
  double CL0 = 0, CD0 = 0;
  // longitudinal
  double Cxu = 0, Cxa = 0, Cxq = 0, Cxadot = 0;
  double Czu = 0, Cza = 0, Czq = 0, Czadot = 0;
  double Cmu = 0, Cma = 0, Cmq = 0, Cmadot = 0;
  // lateral
  double Cyb = 0, Cyp = 0, Cyr = 0;
  double Clb = 0, Clp = 0, Clr = 0;
  double Cnb = 0, Cnp = 0, Cnr = 0;
  // control (Cxdp per unit throttle; *dot per nondimensional deflection rate, eqs. 3.18, 3.20)
  double Cxde = 0, Cxdp = 0, Czde = 0, Czdp = 0, Cmde = 0, Cmdedot = 0, Cmdp = 0;
  double Cyda = 0, Cydr = 0, Clda = 0, Cldadot = 0, Cldr = 0, Cnda = 0, Cndr = 0, Cndrdot = 0;
};

// Geometry of the configuration, from which the notes' ch. 4 estimates the stability
// derivatives (include/flightsim/configuration.hpp; keys in docs/aircraft-format.md). Lengths m,
// areas m^2, slopes 1/rad, angles rad, positions h fractions of c aft of the leading edge of the
// mean aerodynamic chord.
struct WingBody {
  double a_wb = 0;           // lift-curve slope, CL_wb = a_wb alpha_wb (notes eq. 4.3)
  double h_nwb = 0;          // aerodynamic centre of the wing-body (4.3, 4.4)
  double Cm_ac = 0;          // pitching moment about that centre (4.3, 4.4)
  double dCm_ac_dalpha = 0;  // its slope, 1/rad (4.10, 4.12)
  double alpha0_wb = 0;      // body-axis alpha of zero wing-body lift: alpha_wb = alpha - alpha0_wb
  std::optional<double> h_0;  // cg position where (Czq)_wb = 0 (4.22-4.24); none: no wb q terms
  double dCm_ac_dq_hat = 0;   // d Cm_ac / d q_hat (4.26)
};

struct HorizontalTail {
  double S_t = 0;          // area, m^2
  double l_t = 0;          // cg to tail aerodynamic centre at the file's h, m (4.5, 4.19)
  double a_t = 0;          // lift-curve slope, 1/rad (4.3)
  double i_t = 0;          // incidence, rad: alpha_t = alpha_wb - eps - i_t (4.3)
  double eta_t = 1;        // dynamic-pressure ratio (4.3)
  double deps_dalpha = 0;  // downwash gradient (4.28)
  double eps0 = 0;  // downwash at zero wing-body lift, rad: eps = eps0 + deps_dalpha alpha_wb
};

struct VerticalTail {
  double S_f = 0;           // area, m^2
  double l_f = 0;           // cg to fin aerodynamic centre along x at the file's h, m (4.38-4.42)
  double z_f = 0;           // fin aerodynamic centre above the cg, m (4.36)
  double a_f = 0;           // lift-curve slope, 1/rad (4.35)
  double dsigma_dbeta = 0;  // sidewash gradients (4.35, 4.36, 4.39)
  double dsigma_dp_hat = 0;
  double dsigma_dr_hat = 0;
};

// Propulsive and speed terms of the pitching moment and the u derivatives (4.10, 4.16-4.18).
struct ConfigurationPropulsion {
  double dCm_p_dalpha = 0;    // propulsive pitching-moment slope d c_mT / d alpha (4.10, 4.12)
  std::optional<double> CTu;  // d c_T / d u_hat; none: (speed_exponent - 2) c_T0 of propulsion
  double CTM = 0;             // d c_T / d Mach (4.16)
  double dCD_dCT = 0, dCL_dCT = 0, dCm_dCT = 0;  // slipstream effects (4.16-4.18)
};

struct Configuration {
  double h = 0;  // cg position (4.4)
  WingBody wing_body;
  HorizontalTail horizontal_tail;
  std::optional<VerticalTail> vertical_tail;  // none: no lateral estimates
  ConfigurationPropulsion propulsion;
  // Drag polar CD = CD0 + CDa alpha + K CL^2 and Mach derivatives; none: from `aerodynamics`.
  std::optional<double> CD0, CDa, K;
  std::optional<double> CLM, CDM, CmM;
};

struct Aircraft {
  std::string name;
  std::string source;
  double mass = 0;  // kg
  Inertia inertia;
  Geometry geometry;
  Propulsion propulsion;
  std::optional<Aerodynamics> aerodynamics;
  ControlLimits controls;
  std::optional<FlyingQualities> flying_qualities;
  Condition condition;
  std::optional<StabilityDerivatives> stability_derivatives;
  std::optional<Configuration> configuration;
  // `aerodynamics.from_configuration: true`: every aerodynamic term the file does not give is
  // the configuration's estimate (configuration.hpp, ConfigurationAerodynamics).
  bool aerodynamics_from_configuration = false;
  // The DAVE-ML files the aircraft uses (aerodynamics, propulsion, mass properties), as paths
  // from the working directory: `flightsim check` runs their check-cases.
  std::vector<std::string> daveml_files;
  // Every file read to build the aircraft, as opened (paths from the working directory): the
  // aircraft file (LoadAircraft; not ParseAircraft's text), then each model it names (DAVE-ML
  // models; a JSBSim aircraft's XML, its engines' and thrusters' files), in the order read. The
  // inputs an output must never replace.
  std::vector<std::string> files_read;
};

}  // namespace flightsim
