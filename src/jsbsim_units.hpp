// JSBSim's `unit` attributes to SI, as JSBSim converts them (src/input_output/FGXMLElement.cpp:
// the `convert` table of Element::Element, FindElementValueAsNumberConvertTo and
// FindElementTripletConvertTo). JSBSim reads each element into one internal unit chosen by the
// code that reads it (wingspan in FT, a location in IN, a weight in LBS, ...): a value with a
// `unit` attribute is multiplied by convert[unit][internal] (an error when the table has no such
// entry), a value without one is already in the internal unit. flightsim does the same, with
// JSBSim's own factors (which differ from the exact SI definitions in the last digits, e.g.
// 1 N = 0.22482 LBS), then turns the internal unit into SI with the exact definitions
// (1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N, ...), so a flightsim value times the exact factor
// back is JSBSim's internal value.
#pragma once

#include <string>

#include "flightsim/types.hpp"
#include "xml_tree.hpp"

namespace flightsim::jsbsim {

// What an element holds, named by the internal unit JSBSim's reader converts it to: that unit
// is also the unit of a value without a `unit` attribute.
enum class Quantity {
  kLengthFt,      // FT: metrics' wingspan, chord, tail arms; a propeller's diameter -> m
  kLengthIn,      // IN: locations, a tank's radius -> m
  kArea,          // FT2: wingarea, tail areas, a nozzle's area -> m^2
  kVolumeIn3,     // IN3: a piston engine's displacement -> m^3
  kWeight,        // LBS: emptywt, pointmass weight, tank capacity/contents -> kg (mass)
  kMassKg,        // KG -> kg
  kForce,         // LBS: a turbine's milthrust/maxthrust -> N
  kInertia,       // SLUG*FT2: ixx ... izz, a propeller's ixx -> kg m^2
  kAngleRad,      // RAD: wing_incidence, a thruster's orient -> rad
  kAngleDeg,      // DEG -> rad
  kSpeed,         // FT/SEC -> m/s
  kPowerHp,       // HP: a piston engine's maxhp -> W
  kPowerWatts,    // WATTS: an electric engine's power -> W
  kPressureInHg,  // INHG: a piston engine's minmp/maxmp -> Pa
  kPressurePsi,   // PSI: boost pressures -> Pa
  kPressurePa,    // PA: friction mean effective pressures -> Pa
};

// The value of element `e` (its text, one number) in SI. InputError "FILE:LINE: NAME: ..." when
// the text is not one number or the unit is not one JSBSim converts to the quantity's unit.
double ValueInSi(const xml::Element& e, Quantity q, const std::string& file);

// SI per internal unit of `q` (0.45359237 for kWeight: kg per LBS).
double SiPerInternalUnit(Quantity q);

// The value of `parent`'s child `child` in SI, or `fallback` (already SI) when there is none.
double ChildValueInSi(const xml::Element& parent, const char* child, Quantity q, double fallback,
                      const std::string& file);

// A triple as FindElementTripletConvertTo reads it: children x|roll, y|pitch, z|yaw (a missing
// one is 0), the unit attribute on `e` itself. A location (kLengthIn) is in the structural frame
// (x aft, y right, z up), in m; an orientation (kAngleRad) is (roll, pitch, yaw) in rad.
Vector3<double> TripletInSi(const xml::Element& e, Quantity q, const std::string& file);

// TripletInSi(location, Quantity::kLengthIn, file).
Vector3<double> LocationInSi(const xml::Element& location, const std::string& file);

// A structural-frame point (m) as a body-axes vector from the CG (x forward, y right, z down).
Vector3<double> BodyFromStructural(const Vector3<double>& point_S, const Vector3<double>& cg_S);

}  // namespace flightsim::jsbsim
