// The inline aircraft files of the aircraft-file tests: a head, a stability-derivative block,
// a minimal build-up and a configuration block, each line numbered as the messages name it.
#pragma once

#include <string>

namespace flightsim::testing {

// Lines 1-4 of every inline file below.
inline const std::string kHead =
    "name: t\n"                                     // 1
    "mass: 1000\n"                                  // 2
    "inertia: {Ixx: 1000, Iyy: 2000, Izz: 2500}\n"  // 3
    "geometry: {S: 10, c: 1.5, b: 10}\n";           // 4
// A stability-derivative block, lines 5-8 after kHead. Cw0 = 1000 g / (0.5 1.225 40^2 10) = 1.0007.
inline const std::string kDerivs =
    "stability_derivatives:\n"                 // 5
    "  condition: {altitude: 0, speed: 40}\n"  // 6
    "  CL0: 1.0\n"                             // 7
    "  CD0: 0.03\n";                           // 8
// A minimal build-up, lines 5-10 after kHead.
inline const std::string kProp =
    "propulsion:\n"                                     // 5
    "  engines:\n"                                      // 6
    "    - {max_thrust: 3000, position: [0, 0, 0]}\n";  // 7
inline const std::string kAero =
    "aerodynamics:\n"                                                         // 8
    "  lift: {CL0: 0.3, CLa: 5}\n";                                           // 9
inline const std::string kCond = "condition: {altitude: 1000, speed: 50}\n";  // 10
inline const std::string kBuildUp = kHead + kProp + kAero + kCond;
// A configuration block, lines 11-16 after kBuildUp.
inline const std::string kConfigured =
    kBuildUp +
    "configuration:\n"                                       // 11
    "  h: 0.3\n"                                             // 12
    "  wing_body: {a_wb: 4.5, h_nwb: 0.25}\n"                // 13
    "  horizontal_tail: {S_t: 2, l_t: 4, a_t: 3.5}\n"        // 14
    "  vertical_tail: {S_f: 1.5, l_f: 4, z_f: 1, a_f: 3}\n"  // 15
    "  propulsion: {CTu: -0.1}\n";                           // 16

}  // namespace flightsim::testing
