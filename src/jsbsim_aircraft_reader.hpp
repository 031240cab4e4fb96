// Private to src/jsbsim_aircraft_*.cpp: the <fdm_config> reader's state, passes and helpers.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/jsbsim_aircraft.hpp"
#include "jsbsim_program.hpp"
#include "jsbsim_propulsion_read.hpp"
#include "jsbsim_units.hpp"
#include "xml_tree.hpp"

namespace flightsim::detail::fdm_config {

using jsbsim::Quantity;
using xml::Element;
using Q = JsbsimQuantity;

// "FILE:LINE: <element>: what".
[[noreturn]] void Fail(const std::string& file, const Element& e, const std::string& what);
const Element& RequiredChild(const std::string& file, const Element& parent, const char* name);
std::vector<const Element*> Children(const Element& parent, std::string_view name);
std::string AttributeOr(const Element& e, std::string_view key, std::string fallback = "");

// A component's properties as FGFCSComponent binds them (src/jsbsim_aircraft_controls.cpp).
std::vector<std::string> ComponentProperties(const Element& c);

struct Interval {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool Bounded() const { return std::isfinite(min) && std::isfinite(max); }
};

// The aerodynamics program's inputs: (slot, the flightsim quantity bound to it).
using ProgramInputs = std::vector<std::pair<int, Q>>;

class Reader {
 public:
  Reader(std::string_view text, std::string file, const JsbsimOptions& options)
      : file_(std::move(file)), options_(options), root_(xml::ReadTree(text, file_)) {}

  // The passes in order (src/jsbsim_aircraft_read.cpp).
  LoadedAircraft Run();

 private:
  // The options, metrics and propulsion (src/jsbsim_aircraft_read.cpp).
  void CheckOptions() const;
  void ReadMetrics(Aircraft& ac);
  void ReadPropulsion(Aircraft& ac);

  // mass_balance (src/jsbsim_aircraft_mass.cpp).
  void ReadMassBalance(Aircraft& ac);

  // The flight controls and the surfaces' travel (src/jsbsim_aircraft_controls.cpp).
  void CollectComponents();
  void CollectSystemFile(const Element& block);
  Interval Reach(const std::string& property, int depth = 0) const;
  std::optional<Interval> Travel(const std::string& surface) const;
  void ReadControlLimits(Aircraft& ac);

  // The properties flightsim supplies to the program (src/jsbsim_aircraft_properties.cpp).
  std::vector<std::pair<std::string, double>> Constants(const Aircraft& ac) const;
  void SupplyProperties(const Aircraft& ac, jsbsim::ProgramCompiler& compiler,
                        ProgramInputs& inputs) const;
  void BindUnresolved(jsbsim::ProgramCompiler& compiler,
                      const std::map<std::string, std::string>& refused, ProgramInputs& inputs);
  bool BindOne(jsbsim::ProgramCompiler& compiler, const std::map<std::string, std::string>& refused,
               const std::string& p, ProgramInputs& inputs);
  bool BindPropulsion(jsbsim::ProgramCompiler& compiler, const std::string& p,
                      ProgramInputs& inputs) const;
  std::optional<Q> CommandFromSurface(const std::string& p) const;
  bool ReachesController(const std::string& property) const;
  // A flown surface's command behind a controller (CommandsBehindControllers): the property,
  // the <function> that defines it from the surface, and the component it replaces.
  struct SurfaceCommand {
    std::string property;
    const Element* function = nullptr;
    const Element* replaced = nullptr;
  };
  std::vector<SurfaceCommand> CommandsBehindControllers();
  const Element* Declared(const std::string& p) const;
  bool UnwrittenNorm(const std::string& property, Q quantity) const;
  bool NormFromRad(const std::string& property, Q quantity) const;

  // The aerodynamics' axes and terms (src/jsbsim_aircraft_aero.cpp); the file an
  // <aerodynamics file=...> names, read (its path in `path`), or nothing.
  void ReadAerodynamics(Aircraft& ac);
  std::unique_ptr<Element> AerodynamicsFile(const Element& aero, std::string& path) const;

  std::string file_;
  JsbsimOptions options_;
  std::unique_ptr<Element> root_;
  std::vector<std::string> warnings_;
  std::vector<const Element*> components_, functions_, declared_;
  std::map<std::string, const Element*> producers_;
  // The <system file=...> files read (their trees kept for the elements below), and their
  // components and functions by the properties they define, with the file each is in: defined
  // only where the aerodynamics reads a property nothing else gives (BindUnresolved).
  std::vector<std::unique_ptr<Element>> system_documents_;
  std::vector<std::unique_ptr<Element>> made_;  // the <function>s CommandsBehindControllers makes
  std::vector<std::string> system_files_;
  std::map<std::string, std::pair<const Element*, std::string>> system_definitions_;
  std::shared_ptr<JsbsimAerodynamics> aero_ = std::make_shared<JsbsimAerodynamics>();
  std::optional<Eigen::Vector3d> aerorp_;
  std::vector<jsbsim::TankMass> tanks_;
  std::shared_ptr<const jsbsim::Propulsion> propulsion_;
  Eigen::Vector3d cg_ = Eigen::Vector3d::Zero();
  double incidence_ = 0, htail_area_ = 0, htail_arm_ = 0, vtail_area_ = 0, vtail_arm_ = 0;
};

}  // namespace flightsim::detail::fdm_config
