// A JSBSim aircraft's <aerodynamics>: its axes and terms compiled (jsbsim_program.hpp).
#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
#include "input_file.hpp"
#include "jsbsim_aircraft_reader.hpp"

namespace flightsim::detail::fdm_config {

// An <aerodynamics file="NAME"/> as JSBSim's FGModel::Upload reads it: NAME found by
// FGModel::FindFullPathName (the aircraft's folder only, ".xml" appended unless the name ends
// so: CheckPathName, src/input_output/FGModelLoader.cpp), a document whose root is
// <aerodynamics>, its elements taken after the aircraft's element's own. Nothing without a file
// attribute.
std::unique_ptr<Element> Reader::AerodynamicsFile(const Element& aero, std::string& path) const {
  const std::string* name = aero.Attribute("file");
  if (name == nullptr) return nullptr;
  const std::string dir = std::filesystem::path(file_).parent_path().string();
  const std::optional<std::string> found = jsbsim::FindEngineFile(*name, {dir});
  if (!found)
    Fail(file_, aero, "aerodynamics file '" + *name + "' not found (looked in " + dir + ")");
  path = *found;
  std::string text;
  try {
    text = detail::ReadInputFile(path, {"JSBSim aerodynamics file", "a", xml::kMaxFileBytes,
                                        "the Short S.23's datcom_aero.xml is 59 kB"});
  } catch (const InputError& e) {
    Fail(file_, aero, e.what());
  }
  std::unique_ptr<Element> tree = xml::ReadTree(text, path);
  if (tree->name != "aerodynamics")
    Fail(path, *tree,
         "not a JSBSim <aerodynamics> file (named by " + file_ + ":" + std::to_string(aero.line) +
             ")");
  return tree;
}

void Reader::ReadAerodynamics(Aircraft& ac) {
  const Element& aero = RequiredChild(file_, *root_, "aerodynamics");
  std::string aero_path;
  const std::unique_ptr<Element> document = AerodynamicsFile(aero, aero_path);
  // The elements read and the file each is in: the aircraft's element, then the file's.
  std::vector<std::pair<const Element*, std::string>> parts = {{&aero, file_}};
  if (document != nullptr) {
    parts.emplace_back(document.get(), aero_path);
    ac.files_read.push_back(aero_path);
  }
  jsbsim::ProgramCompiler compiler(file_);
  ProgramInputs inputs;
  SupplyProperties(ac, compiler, inputs);
  // Definitions: the aerodynamics' own functions, the systems' functions and components.
  for (const auto& [part, file] : parts)
    for (const Element* f : Children(*part, "function"))
      compiler.Define(jsbsim::CanonicalProperty(AttributeOr(*f, "name")), *f, file);
  for (const Element* f : functions_)
    compiler.Define(jsbsim::CanonicalProperty(AttributeOr(*f, "name")), *f, file_);
  std::map<std::string, std::string> refused;  // property -> why its component is refused
  const std::vector<SurfaceCommand> behind = CommandsBehindControllers();
  for (const SurfaceCommand& b : behind) compiler.Define(b.property, *b.function, file_);
  for (const Element* c : components_) {
    if (std::any_of(behind.begin(), behind.end(),
                    [c](const SurfaceCommand& b) { return b.replaced == c; }))
      continue;
    try {
      compiler.DefineComponent(*c, file_);
    } catch (const InputError& e) {
      for (const std::string& p : ComponentProperties(*c)) refused[p] = e.what();
    }
  }
  // The axes and their terms.
  bool lift_drag = false, body_xyz = false, axial_normal = false;
  for (const auto& [part, file] : parts)
    for (const Element* axis : Children(*part, "axis")) {
      const std::string name = AttributeOr(*axis, "name");
      const std::string frame = AttributeOr(*axis, "frame");
      int index = -1;
      if (name == "DRAG" || name == "X" || name == "AXIAL") index = 0;
      if (name == "SIDE" || name == "Y") index = 1;
      if (name == "LIFT" || name == "Z" || name == "NORMAL") index = 2;
      if (name == "ROLL") index = 3;
      if (name == "PITCH") index = 4;
      if (name == "YAW") index = 5;
      if (index < 0)
        Fail(file, *axis,
             "axis name '" + name +
                 "' is not one of LIFT, DRAG, SIDE, X, Y, Z, AXIAL, NORMAL, ROLL, "
                 "PITCH, YAW");
      lift_drag |= name == "DRAG" || name == "LIFT";
      body_xyz |= name == "X" || name == "Y" || name == "Z";
      axial_normal |= name == "AXIAL" || name == "NORMAL";
      if (!frame.empty() && frame != "BODY" && !(index >= 3 && frame == "STABILITY") &&
          !(index < 3 && frame == "STABILITY"))
        Fail(file, *axis, "frame '" + frame + "' is not supported (BODY or STABILITY)");
      if (index < 3) {
        if (frame == "STABILITY") aero_->force_axes = JsbsimAxes::kStability;
      } else if (frame == "STABILITY") {
        aero_->moment_axes = JsbsimAxes::kStability;
      }
      for (const Element* f : Children(*axis, "function")) {
        const int slot = compiler.Term(*f, file);
        const bool at_cg = AttributeOr(*f, "apply_at_cg") == "true";
        if (at_cg && index >= 3) Fail(file, *f, "apply_at_cg is for a force axis");
        (at_cg ? aero_->terms_at_cg[index] : aero_->terms[index]).push_back(slot);
      }
    }
  // FGAerodynamics::Load's other children: the reference point's shift is compiled; the stall
  // hysteresis limits (flightsim flies with stall hysteresis off, aero/stall-hyst-norm 0) and
  // documentation are not loads; anything else is an error rather than silently left out.
  static const char* const kKnown[] = {"axis",        "function",          "aero_ref_pt_shift_x",
                                       "alphalimits", "hysteresis_limits", "documentation"};
  for (const auto& [part, file] : parts) {
    for (const Element* shift : Children(*part, "aero_ref_pt_shift_x"))
      aero_->rp_shift_slot = compiler.Term(RequiredChild(file, *shift, "function"), file);
    for (const auto& c : part->children)
      if (std::find(std::begin(kKnown), std::end(kKnown), c->name) == std::end(kKnown))
        Fail(file, *c,
             "not an element of <aerodynamics> flightsim reads (axis, function, "
             "aero_ref_pt_shift_x, alphalimits, hysteresis_limits, documentation)");
  }
  if (static_cast<int>(lift_drag) + static_cast<int>(body_xyz) + static_cast<int>(axial_normal) > 1)
    Fail(file_, aero, "mixes the force axes of LIFT/DRAG, X/Y/Z and AXIAL/NORMAL");
  if (aero_->force_axes != JsbsimAxes::kStability)
    aero_->force_axes = body_xyz       ? JsbsimAxes::kBody
                        : axial_normal ? JsbsimAxes::kBodyAxialNormal
                                       : JsbsimAxes::kWind;
  BindUnresolved(compiler, refused, inputs);
  auto model = std::make_shared<daveml::Model>(compiler.Compile());
  if (model->variables.size() > static_cast<std::size_t>(kMaxJsbsimSlots) ||
      model->stack_depth > kMaxJsbsimStack ||
      model->lookups.size() > static_cast<std::size_t>(kMaxJsbsimLookups))
    Fail(file_, aero,
         "compiles to " + std::to_string(model->variables.size()) + " properties, " +
             std::to_string(model->lookups.size()) + " look-ups and a stack depth of " +
             std::to_string(model->stack_depth) + "; an aircraft evaluates at most " +
             std::to_string(kMaxJsbsimSlots) + ", " + std::to_string(kMaxJsbsimLookups) + " and " +
             std::to_string(kMaxJsbsimStack));
  for (const daveml::Variable& v : model->variables) aero_->initial.push_back(v.initial);
  for (const auto& [slot, q] : inputs) {
    aero_->inputs.push_back({slot, q});
    aero_->has_alphadot |= q == Q::kAlphadotRadSec || q == Q::kAlphadotDegSec;
    aero_->has_cl_squared |= q == Q::kClSquared;
    aero_->has_load_factor |= q == Q::kLoadFactor;
    aero_->reads_propulsion |= q >= Q::kPropRollMomentLbsft;
    if (q == Q::kBetadotRadSec || q == Q::kBetadotDegSec)
      warnings_.push_back(file_ +
                          ": the aerodynamics reads aero/betadot, which flightsim "
                          "takes as 0 (it solves alphadot only)");
  }
  aero_->model = std::move(model);
  aero_->rp_from_cg_ft = jsbsim::BodyFromStructural(*aerorp_, cg_) / kJsbsimFoot;
  // JSBSim's Mass slugtolb: the weight in lbs (inertia/weight-lbs, Reader::Constants).
  aero_->weight_lbs = ac.mass * kGravity / kJsbsimPoundForce;
  aero_->Sw_sqft = ac.geometry.S / (kJsbsimFoot * kJsbsimFoot);
  aero_->bw_ft = ac.geometry.b / kJsbsimFoot;
  aero_->cbarw_ft = ac.geometry.c / kJsbsimFoot;
  aero_->incidence_rad = incidence_;
  aero_->file = file_;
  Aerodynamics a;
  a.jsbsim = aero_;
  ac.aerodynamics = a;
}
}  // namespace flightsim::detail::fdm_config
