// Mass and centre of mass as condition variables: the aircraft at another loading than its
// file's, for every analysis that takes an Aircraft (TrimAt, LinearModelAt, AnalyzeModes,
// SimulateResponse, LoopPlantAt, Sweep).
//
//   Loading loading;
//   loading.mass = 1200.0;  // kg
//   loading.cg = 0.10;      // m aft of the file's centre of mass
//   const Aircraft heavy = AircraftAtLoading(LoadAircraft(path).aircraft, loading);
#pragma once

#include <optional>

#include "flightsim/aircraft.hpp"
#include "flightsim/analysis.hpp"

namespace flightsim {

// A loading: the mass and centre of mass an analysis is made at instead of the file's.
struct Loading {
  std::optional<double> mass;  // kg; none: the file's
  // The centre of mass aft of the reference point along the body x axis: in m (cg), or as a
  // fraction of the mean aerodynamic chord aft of its leading edge (cg_mac, from the file's
  // configuration.h). The reference point is the file's centre of mass: the point a build-up's
  // or derivative set's moments are about, and the one at cg_from_mrc from a tables or DAVE-ML
  // model's moment reference centre. At most one; none: at the reference point.
  std::optional<double> cg, cg_mac;
};

// The aircraft at `loading`, from the file's aircraft (moment reference at its centre of
// mass).
//
// Moments: the build-up's moment coefficients are transferred from the reference point to the
// new centre of mass x m aft of it, to first order in alpha and beta: the lift's normal force
// CL acts x/c ahead of it (Cm0, Cma, Cmadot, Cmq, Cmde, CmM gain x/c times CL0, CLa, CLadot,
// CLq, CLde, CLM: notes eq. 4.11, Cm_alpha = CL_alpha (h - h_n)), the side force x/b ahead
// (Cnb, Cnp, Cnr, Cnda, Cndr gain x/b times CYb, CYp, CYr, CYda, CYdr). The drag's arm is zero
// for a move along x; CD sin(alpha) in the normal force, and the rates seen at the reference
// point rather than the centre of mass, are left out. The engines' positions are taken from the
// new centre of mass.
//
// Inertia: the file's inertia is taken as the inertia about the reference point and carried to
// the new centre of mass d by the parallel-axis theorem with the new mass m, I_cg = I_ref -
// m (|d|^2 1 - d d^T): for a move along x, Iyy and Izz lose m x^2, Ixx and Ixz stay. A mass
// change alone keeps the inertia.
//
// An empty loading returns the aircraft unchanged. InputError naming the field (Loading::mass,
// ::cg, ::cg_mac) for a mass outside [0.01, 1e7] kg, a centre of mass farther than one mean
// aerodynamic chord from the reference point, both cg and cg_mac, cg_mac without a
// configuration, or a move that leaves the inertia unphysical (needs Iyy, Izz > 0, Iyy + Izz
// >= Ixx, Ixz^2 < Ixx Izz); ReferenceConditionError (same fields) for a stability-derivative
// set, whose dimensional derivatives hold at the file's mass and centre of mass only.
Aircraft AircraftAtLoading(const Aircraft& aircraft, const Loading& loading);

}  // namespace flightsim
