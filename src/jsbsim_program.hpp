// JSBSim's function language (<function>, <table>) and the steady state of its flight-control
// components (<fcs_function>, <summer>, <pure_gain>, ...) compiled into the flat program of
// include/flightsim/daveml_program.hpp (daveml::Model: numbered slots, Op code, gridded
// tables), one slot per JSBSim property. The compiled model runs on any scalar (double,
// ceres::Jet) with daveml::Evaluate, so a trim differentiates through JSBSim's aerodynamics.
//
// Properties. A property is named by its path in JSBSim's property tree, relative to the FDM's
// root (/fdm/jsbsim): "aero/qbar-psf", "fcs/elevator-pos-rad". The compiler keys each one by
// its canonical name (CanonicalProperty): an index [0] is dropped, since JSBSim's tree takes
// "propulsion/engine/thrust-lbs" and "propulsion/engine[0]/thrust-lbs" for one node (other
// indices stay: "propulsion/engine[1]/thrust-lbs"); an absolute path under /fdm/jsbsim/ loses
// that prefix; any other absolute path ("/sim/model/...", FlightGear's) keeps its leading '/'.
// Where the file reads a property (<property>, <p>, <independentVar>, a component's <input>,
// a <gain>/<min>/<max> that is not a number), a leading '-' negates the value read
// ("-fcs/elevator-pos-rad"; JSBSim's FGPropertyValue); it is not part of the name.
//
// Units. Values stay in the file's, i.e. JSBSim's, units: its properties are in English units
// (lbs, ft, slugs, the unit in the name's suffix: -psf, -ft, -rad, -deg, -norm); <toradians>
// and <todegrees> are the only conversions the language makes. Binding the properties to
// flightsim's SI state (the dynamics' air data, rates, controls) is the caller's job
// (jsbsim_aircraft).
//
// What is compiled. Definitions (Define, DefineComponent) are only registered; Compile emits
// code for what the roots (Term, Require) reach through the properties they read, in
// dependency order, so a definition nobody reads may read a property nobody supplies. A
// property declared Input or Constant is never computed, even where a definition of it exists
// (flightsim supplies the surface positions JSBSim's FCS would compute from pilot commands).
//
// Errors: InputError, one line "FILE:LINE: element: what" — at Define/DefineComponent/Term for
// what the element itself gets wrong (an operator not supported, the wrong number of
// arguments, a table whose data do not match its breakpoints or whose breakpoints do not
// increase, a component not supported at steady state such as an integrator), at Compile for
// a property cycle or a property read and never supplied.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/daveml_program.hpp"
#include "xml_tree.hpp"

namespace flightsim::jsbsim {

// The key of a property (see above): "propulsion/engine[0]/x" -> "propulsion/engine/x",
// "/fdm/jsbsim/aero/qbar-psf" -> "aero/qbar-psf". No sign: strip a leading '-' before.
std::string CanonicalProperty(std::string_view name);

// The property a flight-control component with the name attribute `name` binds, canonical
// (JSBSim's FGFCSComponent::bind): "fcs/" + the name in lower case with blanks as '-'
// (FGPropertyManager::mkPropertyName) when it holds no '/', else the name. A component with no
// name, or an empty one, binds "fcs/", which SimGear's find_node_aux resolves to the node "fcs"
// itself (an empty last token is skipped): JSBSim runs it and writes its value there and to
// its <output>s.
std::string ComponentProperty(std::string_view name);

class ProgramCompiler {
 public:
  // `file`: the model file, named in messages that no single element owns.
  explicit ProgramCompiler(std::string file);
  ~ProgramCompiler();
  ProgramCompiler(ProgramCompiler&&) noexcept;
  ProgramCompiler& operator=(ProgramCompiler&&) noexcept;

  // A property the caller sets in the slots before each run (Variable::is_input); its slot.
  // Declaring it again returns the same slot.
  int Input(std::string_view property);
  // A property fixed at load (e.g. "metrics/Sw-sqft"): its slot, holding `value` as its
  // Variable::initial, so a daveml::Workspace starts with it and no code writes it.
  int Constant(std::string_view property, double value);

  // Registers `function` (a <function> element, e.g. the top-level functions of
  // <aerodynamics> or a <system>) as the definition of `property` (usually its name
  // attribute). `file`: the file the element is in (a system or engine file may not be the
  // model's). InputError when the element is malformed or the property is defined twice.
  void Define(std::string_view property, const xml::Element& function, const std::string& file);
  // Registers a flight-control component (<fcs_function>, <summer>, <pure_gain>,
  // <scheduled_gain>, <switch>, <aerosurface_scale>, <kinematic>, <lag_filter>,
  // <lead_lag_filter>, <washout_filter>, ... as JSBSim's FGFCS reads them in a <channel>) at its
  // steady state, as the definition of its properties: ComponentProperty of its name, and each
  // <output>, each holding this component's own value (FGFCSComponent::SetOutput) even where
  // another component writes the same name. An integrator or another component with no steady
  // state is an InputError naming it.
  void DefineComponent(const xml::Element& component, const std::string& file);

  // A <function> whose value the caller reads (a term of an aerodynamic axis): its slot,
  // filled by every run. A named function also defines its property (as Define).
  int Term(const xml::Element& function, const std::string& file);
  // A property the caller reads after a run (e.g. a surface position an FCS component
  // computes): its slot, filled by every run; Compile fails if nothing supplies it.
  int Require(std::string_view property);

  // Whether `property` has a definition (Define, DefineComponent or a named Term).
  bool Defines(std::string_view property) const;
  // The properties the roots reach that are neither Input, Constant nor defined, in the order
  // first read: the caller may declare those it can supply (Input/Constant) before Compile.
  std::vector<std::string> Unresolved() const;

  // The program: every slot handed out above is a daveml::Variable (id: the canonical
  // property, or "function@FILE:LINE" for an unnamed term), the code computes every root and
  // what it reads, in dependency order (resolved iteratively, no recursion along the chain of
  // properties). InputError "FILE:LINE: element: what" naming a property on a cycle (and the
  // cycle), or a property read and never supplied (the element that reads it). The compiler
  // is spent afterwards.
  daveml::Model Compile();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flightsim::jsbsim
