// The aircraft at another mass and centre of mass (include/flightsim/loading.hpp).
#include "flightsim/loading.hpp"

#include <cmath>
#include <string>

#include "flightsim/daveml_aircraft.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "flightsim/tables_aerodynamics.hpp"

namespace flightsim {

namespace {

constexpr double kMinMass = 0.01, kMaxMass = 1e7;  // kg, the file's `mass` range

[[noreturn]] void Fail(const std::string& field, const std::string& reason) {
  throw InputError("Loading::" + field + " " + reason);
}

// The centre of mass aft of the reference point, m, that `loading` asks for.
double CgAftOfReference(const Aircraft& ac, const Loading& loading) {
  const double c = ac.geometry.c;
  if (loading.cg && loading.cg_mac) Fail("cg", "and Loading::cg_mac: give one of the two");
  double x = loading.cg.value_or(0.0);
  const char* field = "cg";
  if (loading.cg_mac) {
    if (!ac.configuration)
      Fail("cg_mac",
           "needs the file's configuration.h (where the reference point is on the chord)");
    field = "cg_mac";
    x = (*loading.cg_mac - ac.configuration->h) * c;
  }
  if (!std::isfinite(x) || std::abs(x) > c) {
    if (loading.cg_mac) {
      const double h = ac.configuration->h;
      Fail(field, "must be within one mean aerodynamic chord of the reference point h " +
                      FormatNumber(h) + ", in [" + FormatNumber(h - 1.0) + ", " +
                      FormatNumber(h + 1.0) + "] (fraction of c), got " +
                      FormatNumber(*loading.cg_mac));
    }
    Fail(field, "must be within one mean aerodynamic chord of the reference point, in [" +
                    FormatNumber(-c) + ", " + FormatNumber(c) + "] m, got " + FormatNumber(x));
  }
  return x;
}

// The build-up's moments about a centre of mass x m aft of the reference point (loading.hpp):
// the normal force CL at the arm x/c, the side force CY at x/b.
void TransferMoments(Aerodynamics& a, const Geometry& g, double x) {
  const double k = x / g.c, l = x / g.b;
  a.Cm0 += k * a.CL0;
  a.Cma += k * a.CLa;
  a.Cmadot += k * a.CLadot;
  a.Cmq += k * a.CLq;
  a.Cmde += k * a.CLde;
  a.CmM += k * a.CLM;
  a.Cnb += l * a.CYb;
  a.Cnp += l * a.CYp;
  a.Cnr += l * a.CYr;
  a.Cnda += l * a.CYda;
  a.Cndr += l * a.CYdr;
}

}  // namespace

Aircraft AircraftAtLoading(const Aircraft& aircraft, const Loading& loading) {
  if (!loading.mass && !loading.cg && !loading.cg_mac) return aircraft;
  if (!aircraft.aerodynamics) {
    const char* field = loading.mass ? "Loading::mass"
                        : loading.cg ? "Loading::cg"
                                     : "Loading::cg_mac";
    throw ReferenceConditionError(
        field, "a stability-derivative set holds at the file's mass and centre of mass only");
  }
  const double mass = loading.mass.value_or(aircraft.mass);
  if (!std::isfinite(mass) || mass < kMinMass || mass > kMaxMass)
    Fail("mass", "must be in [0.01, 1e+07] kg, got " + FormatNumber(mass));
  const double x = CgAftOfReference(aircraft, loading);

  Aircraft ac = aircraft;
  ac.mass = mass;
  // Parallel-axis theorem from the reference point to d = (-x, 0, 0): |d|^2 - d_x^2 = 0 for
  // Ixx, x^2 for Iyy and Izz, and no product term with d_z = 0.
  ac.inertia.Iyy -= mass * x * x;
  ac.inertia.Izz -= mass * x * x;
  TransferMoments(*ac.aerodynamics, ac.geometry, x);
  if (ac.aerodynamics->daveml) {
    // A DAVE-ML model's moments are about its reference centre; the dynamics move them to the
    // centre of mass exactly (DavemlAeroCoefficients), so only the offset moves: x aft is -x
    // along body x.
    auto moved = std::make_shared<DavemlAerodynamics>(*ac.aerodynamics->daveml);
    moved->cg_from_mrc.x() -= x;
    ac.aerodynamics->daveml = std::move(moved);
  }
  if (ac.aerodynamics->tables) {
    // The same for tables about a moment reference centre.
    auto moved = std::make_shared<TablesAerodynamics>(*ac.aerodynamics->tables);
    moved->cg_from_mrc.x() -= x;
    ac.aerodynamics->tables = std::move(moved);
  }
  for (Engine& e : ac.propulsion.engines) e.position.x() += x;

  const Inertia& I = ac.inertia;
  if (!(I.Iyy > 0 && I.Izz > 0 && I.Iyy + I.Izz >= I.Ixx && I.Ixz * I.Ixz < I.Ixx * I.Izz))
    Fail(loading.cg_mac ? "cg_mac" : "cg",
         "puts the centre of mass " + FormatNumber(x) +
             " m aft of the reference point, where the inertia (Iyy " + FormatNumber(I.Iyy) +
             ", Izz " + FormatNumber(I.Izz) +
             " kg m^2: the file's less m x^2) is not a physical mass distribution (needs "
             "Iyy + Izz >= Ixx = " +
             FormatNumber(I.Ixx) + " and Ixz^2 < Ixx Izz)");
  return ac;
}

}  // namespace flightsim
