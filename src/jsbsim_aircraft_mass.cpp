// A JSBSim aircraft's <mass_balance> (with its tanks' fuel) as FGMassBalance reads and sums it.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "jsbsim_aircraft_reader.hpp"

namespace flightsim::detail::fdm_config {
namespace {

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

}  // namespace

void Reader::ReadMassBalance(Aircraft& ac) {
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
                        ": <mass_balance>: the products of inertia Ixy " + FormatNumber(-J(0, 1)) +
                        " and Iyz " + FormatNumber(-J(1, 2)) +
                        " kg m^2 (from asymmetric point masses) are left out: flightsim's "
                        "inertia tensor has Ixz only");
}
}  // namespace flightsim::detail::fdm_config
