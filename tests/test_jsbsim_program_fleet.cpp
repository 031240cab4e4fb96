// The JSBSim fleet's files compiled to the flat program (src/jsbsim_program.hpp): every inline
// <aerodynamics>, its values against JSBSim's own, and the FCS outputs the aerodynamics reads.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../src/jsbsim_program.hpp"
#include "jsbsim_root.hpp"

namespace flightsim {
namespace {

// The fleet: JSBSim's root from jsbsim_root.hpp (FLIGHTSIM_JSBSIM_ROOT or the .venv's package).
const std::string& FleetRoot() {
  static const std::string root = flightsim::testing::JsbsimRoot();
  return root;
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct AeroProgram {
  daveml::Model model;
  std::map<std::string, int> inputs;  // every property the functions read and nobody defines
  std::map<std::string, int> functions;
};

// An aircraft's <aerodynamics> compiled as the JSBSim reader does it: the top-level functions
// and every axis's terms, each one read; whatever they read that none defines, an input.
AeroProgram CompileAerodynamics(const xml::Element& aero, const std::string& file) {
  jsbsim::ProgramCompiler compiler(file);
  std::vector<std::string> names;
  for (const auto& c : aero.children) {
    if (c->name == "function") {
      compiler.Define(*c->Attribute("name"), *c, file);
      names.push_back(jsbsim::CanonicalProperty(*c->Attribute("name")));
    }
    if (c->name != "axis") continue;
    for (const auto& f : c->children)
      if (f->name == "function") compiler.Term(*f, file);
  }
  for (const std::string& name : names) compiler.Require(name);
  AeroProgram p;
  for (const std::string& property : compiler.Unresolved())
    p.inputs[property] = compiler.Input(property);
  p.model = compiler.Compile();
  for (std::size_t i = 0; i < p.model.variables.size(); ++i)
    if (!p.model.variables[i].is_input) p.functions[p.model.variables[i].id] = static_cast<int>(i);
  return p;
}

// Every inline <aerodynamics> of the fleet compiles (60 files in JSBSim 1.3.3; the one JSBSim
// itself refuses is refused for the same reason).
TEST(JsbsimProgramFleet, EveryAerodynamicsCompiles) {
  if (FleetRoot().empty()) GTEST_SKIP() << "no JSBSim root: FLIGHTSIM_JSBSIM_ROOT or .venv";
  int models = 0, compiled = 0, functions = 0;
  for (const auto& dir :
       std::filesystem::directory_iterator(std::filesystem::path(FleetRoot()) / "aircraft")) {
    if (!dir.is_directory()) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      if (entry.path().extension() != ".xml") continue;
      std::unique_ptr<xml::Element> tree;
      try {
        tree = xml::ReadTree(ReadText(entry.path()), entry.path().string());
      } catch (const InputError&) {
        continue;  // not XML flightsim reads (some hold DTDs or entities)
      }
      const xml::Element* aero = tree->Child("aerodynamics");
      if (tree->name != "fdm_config" || aero == nullptr || aero->Attribute("file")) continue;
      ++models;
      try {
        const AeroProgram p = CompileAerodynamics(*aero, entry.path().string());
        ++compiled;
        functions += static_cast<int>(p.functions.size());
      } catch (const InputError& e) {
        // JSBSim 1.3.3 refuses f22/yf22.xml too: "Property aero/coefficient/Cnb has already
        // been successfully bound (late)", at its line 876.
        const bool yf22 = entry.path().filename() == "yf22.xml" &&
                          std::string(e.what()).find(
                              "yf22.xml:876: function: property "
                              "'aero/coefficient/Cnb' defined twice") != std::string::npos;
        if (!yf22) ADD_FAILURE() << e.what();
      }
    }
  }
  std::printf("fleet: %d of %d inline <aerodynamics> compile, %d functions\n", compiled, models,
              functions);
  EXPECT_GT(models, 50);
  EXPECT_EQ(compiled, models - 1);
}

// JSBSim's own function values (scripts/jsbsim_program_values.py OUT_DIR, then
// FLIGHTSIM_JSBSIM_VALUES=OUT_DIR) equal the compiled program's with JSBSim's inputs set.
// Tolerance 1e-12 relative to the largest |value| of the aircraft's state: the program and
// JSBSim sum the same products in the same order; tables interpolate with a different but
// equivalent formula (a few ulps).
TEST(JsbsimProgramFleet, FunctionValuesEqualJsbsims) {
  const char* values = std::getenv("FLIGHTSIM_JSBSIM_VALUES");
  if (FleetRoot().empty() || values == nullptr)
    GTEST_SKIP() << "FLIGHTSIM_JSBSIM_ROOT or FLIGHTSIM_JSBSIM_VALUES not set";
  int aircraft = 0, compared = 0;
  double worst = 0.0;
  for (const auto& entry : std::filesystem::directory_iterator(values)) {
    const std::string name = entry.path().stem().string();
    const std::filesystem::path file =
        std::filesystem::path(FleetRoot()) / "aircraft" / name / (name + ".xml");
    const std::unique_ptr<xml::Element> tree = xml::ReadTree(ReadText(file), file.string());
    AeroProgram p = CompileAerodynamics(*tree->Child("aerodynamics"), file.string());
    ++aircraft;
    std::ifstream in(entry.path());
    std::string kind, property;
    double value = 0.0;
    daveml::Workspace<double> w(p.model);
    std::vector<std::pair<std::string, double>> outs;
    auto check = [&] {
      if (outs.empty()) return;
      daveml::Evaluate(p.model, w);
      double scale = 1.0;
      for (const auto& [prop, v] : outs) scale = std::max(scale, std::fabs(v));
      for (const auto& [prop, v] : outs) {
        const auto it = p.functions.find(prop);
        if (it == p.functions.end()) continue;
        const double error = std::fabs(w.slots[it->second] - v) / scale;
        worst = std::max(worst, error);
        ++compared;
        EXPECT_LE(error, 1e-12) << name << " " << prop << ": flightsim " << w.slots[it->second]
                                << ", JSBSim " << v;
      }
      outs.clear();
    };
    while (in >> kind) {
      if (kind == "state") {
        check();
        in >> property;
        continue;
      }
      in >> property >> value;
      if (kind == "in") {
        const auto it = p.inputs.find(property);
        if (it != p.inputs.end()) w.slots[it->second] = value;
      } else {
        outs.emplace_back(property, value);
      }
    }
    check();
  }
  std::printf("JSBSim cross-check: %d aircraft, %d function values, worst relative error %.3g\n",
              aircraft, compared, worst);
  EXPECT_GT(compared, 0);
}

// The flight-control components of an aircraft file: its <flight_control>, <autopilot> and
// <system> channels, inline or in a system file of the aircraft's Systems/ or the root's
// systems/ folder.
void Components(const xml::Element& root, const std::filesystem::path& aircraft_dir,
                std::vector<std::pair<std::shared_ptr<xml::Element>, std::string>>& trees,
                std::vector<std::pair<const xml::Element*, std::string>>& components) {
  for (const auto& block : root.children) {
    if (block->name != "flight_control" && block->name != "autopilot" && block->name != "system")
      continue;
    const xml::Element* at = block.get();
    std::string file = (aircraft_dir / (aircraft_dir.filename().string() + ".xml")).string();
    if (const std::string* name = block->Attribute("file")) {
      for (const std::filesystem::path& dir :
           {aircraft_dir / "Systems", aircraft_dir.parent_path().parent_path() / "systems"}) {
        const std::filesystem::path path = dir / (*name + ".xml");
        if (!std::filesystem::exists(path)) continue;
        try {
          trees.emplace_back(xml::ReadTree(ReadText(path), path.string()), path.string());
        } catch (const InputError& e) {  // e.g. systems/GNCUtilities.xml's entity declarations
          std::printf("  system file not read: %s\n", e.what());
          break;
        }
        at = trees.back().first.get();
        file = path.string();
        break;
      }
    }
    for (const auto& channel : at->children)
      if (channel->name == "channel")
        for (const auto& c : channel->children)
          if (c->name != "description" && c->name != "documentation")
            components.emplace_back(c.get(), file);
  }
}

// The surface positions FGFCS binds itself, which flightsim supplies.
bool IsSurfacePosition(const std::string& p) {
  for (const char* s :
       {"left-aileron", "right-aileron", "elevator", "rudder", "flap", "speedbrake", "spoiler"})
    for (const char* prefix : {"fcs/", "fcs/mag-"})
      if (p.rfind(std::string(prefix) + s + "-pos-", 0) == 0) return true;
  return false;
}

// Where the aerodynamics reads a property the FCS computes (not a surface position), the
// components that compute it compile at steady state: printed per aircraft, with what they
// read in turn.
TEST(JsbsimProgramFleet, FcsOutputsTheAerodynamicsReads) {
  if (FleetRoot().empty()) GTEST_SKIP() << "no JSBSim root: FLIGHTSIM_JSBSIM_ROOT or .venv";
  int aircraft = 0, compiled = 0;
  for (const auto& dir :
       std::filesystem::directory_iterator(std::filesystem::path(FleetRoot()) / "aircraft")) {
    const std::filesystem::path path = dir.path() / (dir.path().filename().string() + ".xml");
    if (!std::filesystem::exists(path)) continue;
    std::unique_ptr<xml::Element> tree;
    try {
      tree = xml::ReadTree(ReadText(path), path.string());
    } catch (const InputError&) {
      continue;
    }
    const xml::Element* aero = tree->Child("aerodynamics");
    if (tree->name != "fdm_config" || aero == nullptr || aero->Attribute("file")) continue;
    std::vector<std::pair<std::shared_ptr<xml::Element>, std::string>> trees;
    std::vector<std::pair<const xml::Element*, std::string>> components;
    Components(*tree, dir.path(), trees, components);
    jsbsim::ProgramCompiler compiler(path.string());
    for (const auto& c : aero->children) {
      if (c->name == "function") compiler.Define(*c->Attribute("name"), *c, path.string());
      if (c->name == "axis")
        for (const auto& f : c->children)
          if (f->name == "function") compiler.Term(*f, path.string());
    }
    std::vector<std::string> fcs_read;
    for (const std::string& p : compiler.Unresolved())
      if (!IsSurfacePosition(p)) fcs_read.push_back(p);
    std::string refused;
    for (const auto& [c, file] : components) {
      try {
        compiler.DefineComponent(*c, file);
      } catch (const InputError& e) {
        refused += std::string(" [") + e.what() + "]";
      }
    }
    std::string computed;
    for (const std::string& p : fcs_read)
      if (compiler.Defines(p)) computed += " " + p;
    if (computed.empty()) continue;
    ++aircraft;
    std::string leaves;
    for (const std::string& p : compiler.Unresolved()) {
      compiler.Input(p);
      if (!IsSurfacePosition(p) && p.rfind("aero/", 0) != 0 && p.rfind("velocities/", 0) != 0 &&
          p.rfind("metrics/", 0) != 0)
        leaves += " " + p;
    }
    try {
      compiler.Compile();
      ++compiled;
      std::printf("%s: FCS computes%s; from%s\n", dir.path().filename().c_str(), computed.c_str(),
                  leaves.c_str());
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
    if (!refused.empty())
      std::printf("  components refused (not needed by the aerodynamics):%s\n", refused.c_str());
  }
  std::printf("%d of %d aircraft whose aerodynamics reads FCS outputs compile them\n", compiled,
              aircraft);
  EXPECT_EQ(compiled, aircraft);
}

}  // namespace
}  // namespace flightsim
