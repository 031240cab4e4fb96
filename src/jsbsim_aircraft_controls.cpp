// A JSBSim aircraft's flight controls: their components, and the surfaces' travel they allow.
#include <algorithm>
#include <filesystem>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flightsim/errors.hpp"
#include "input_file.hpp"
#include "jsbsim_aircraft_reader.hpp"

namespace flightsim::detail::fdm_config {
namespace {

// The flight-control components JSBSim's FGFCS reads in a <channel> (FGFCS::Load).
bool IsComponent(std::string_view name) {
  static constexpr std::string_view kNames[] = {"fcs_function",
                                                "summer",
                                                "pure_gain",
                                                "scheduled_gain",
                                                "aerosurface_scale",
                                                "switch",
                                                "kinematic",
                                                "lag_filter",
                                                "lead_lag_filter",
                                                "washout_filter",
                                                "second_order_filter",
                                                "integrator",
                                                "deadband",
                                                "gradient",
                                                "actuator",
                                                "pid",
                                                "sensor",
                                                "accelerometer",
                                                "magnetometer",
                                                "gyro",
                                                "distributor",
                                                "linear_actuator",
                                                "waypoint_heading",
                                                "waypoint_distance",
                                                "angle"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

}  // namespace

// A component's properties as FGFCSComponent binds them: its name's (jsbsim::ComponentProperty)
// and each <output>.
std::vector<std::string> ComponentProperties(const Element& c) {
  std::vector<std::string> out = {jsbsim::ComponentProperty(AttributeOr(c, "name"))};
  for (const Element* o : Children(c, "output"))
    out.push_back(jsbsim::CanonicalProperty(xml::Trim(o->text)));
  return out;
}

// Every flight-control component of <flight_control>, <autopilot> and <system> (their
// <channel>s), by the properties it defines; and the <property value=...> declarations.
void Reader::CollectComponents() {
  for (const auto& block : root_->children) {
    if (block->name != "flight_control" && block->name != "autopilot" && block->name != "system")
      continue;
    if (block->Attribute("file") != nullptr) {
      if (block->name == "system") CollectSystemFile(*block);
      continue;
    }
    for (const auto& item : block->children) {
      if (item->name == "property") {
        declared_.emplace_back(item.get());
      } else if (item->name == "channel") {
        for (const auto& c : item->children)
          if (IsComponent(c->name)) {
            components_.push_back(c.get());
            for (const std::string& p : ComponentProperties(*c)) producers_[p] = c.get();
          }
      } else if (item->name == "function") {
        functions_.push_back(item.get());
      }
    }
  }
}

// A <system file="NAME"/>, found as JSBSim's FGFCS::FindFullPathName finds it (the aircraft's
// folder, its Systems/ and systems/, then the root's systems/, ".xml" appended: CheckPathName):
// its components, functions and <property> declarations. Its components are flight controls as
// the file's own are (JSBSim's FGFCS runs both): they give the surfaces' travel and say which
// -norm positions are written (producers_); they are compiled where the aerodynamics reads what
// they define and nothing else gives it (system_definitions_, BindUnresolved). A file not found
// is skipped: a property only it defines stays the reader's error naming the property.
void Reader::CollectSystemFile(const Element& block) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(file_).parent_path();
  const std::vector<std::string> folders = {
      dir.string(), (dir / "Systems").string(), (dir / "systems").string(),
      (dir / ".." / ".." / "systems").lexically_normal().string()};
  const std::optional<std::string> path = jsbsim::FindEngineFile(*block.Attribute("file"), folders);
  if (!path) return;
  // A file flightsim cannot read (global5000's GNCUtilities.xml declares XML entities) is left
  // out with a warning: only what the aerodynamics reads of it would matter, and that is then
  // the error naming the property.
  try {
    const std::string text = detail::ReadInputFile(
        *path, {"JSBSim system file", "a", xml::kMaxFileBytes, "a system file is a few kB of XML"});
    std::unique_ptr<Element> tree = xml::ReadTree(text, *path);
    if (tree->name != "system") Fail(*path, *tree, "not a JSBSim <system> file");
    system_documents_.push_back(std::move(tree));
  } catch (const InputError& e) {
    warnings_.push_back(file_ + ":" + std::to_string(block.line) + ": <system file> not read (" +
                        e.what() + ")");
    return;
  }
  const Element& root = *system_documents_.back();
  system_files_.push_back(*path);
  for (const auto& item : root.children) {
    if (item->name == "property") {
      declared_.emplace_back(item.get());
    } else if (item->name == "channel") {
      for (const auto& c : item->children)
        if (IsComponent(c->name))
          for (const std::string& p : ComponentProperties(*c)) {
            system_definitions_.emplace(p, std::pair{c.get(), *path});
            producers_.emplace(p, c.get());  // the flight controls, as the file's own
          }
    } else if (item->name == "function") {
      system_definitions_.emplace(jsbsim::CanonicalProperty(AttributeOr(*item, "name")),
                                  std::pair{item.get(), *path});
    }
  }
}

// The producer chain of a surface's position back to the pilot's command: the interval its
// components let it reach (aerosurface_scale's range times gain, clipto, kinematic's
// traverse, a summer's or gain's input scaled), JSBSim's FGAerosurfaceScale, FGActuator,
// FGKinematic, FGGain and FGSummer at their steady state.
Interval Reader::Reach(const std::string& property, int depth) const {
  Interval out;
  const auto it = producers_.find(property);
  if (it == producers_.end() || depth > 32) {
    if (property.find("-cmd-norm") != std::string::npos) return {-1.0, 1.0};
    return out;
  }
  const Element& c = *it->second;
  const auto number = [&](const Element& parent, const char* name,
                          double fallback) -> std::optional<double> {
    const Element* e = parent.Child(name);
    if (e == nullptr) return fallback;
    return xml::ParseNumber(xml::Trim(e->text));
  };
  const auto input_reach = [&]() {
    const Element* in = c.Child("input");
    if (in == nullptr) return Interval{};
    std::string p = xml::Trim(in->text);
    const bool negated = !p.empty() && p.front() == '-';
    if (negated) p.erase(0, 1);
    Interval r = Reach(jsbsim::CanonicalProperty(p), depth + 1);
    if (negated) r = {-r.max, -r.min};
    return r;
  };
  if (c.name == "aerosurface_scale") {
    const std::optional<double> gain = number(c, "gain", 1.0);
    const Element* range = c.Child("range");
    const std::optional<double> lo = range ? number(*range, "min", -1.0) : -1.0;
    const std::optional<double> hi = range ? number(*range, "max", 1.0) : 1.0;
    if (gain && lo && hi)
      out = {std::min(*lo * *gain, *hi * *gain), std::max(*lo * *gain, *hi * *gain)};
  } else if (c.name == "kinematic") {
    const Element* traverse = c.Child("traverse");
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (traverse != nullptr)
      for (const Element* s : Children(*traverse, "setting")) {
        const std::optional<double> pos = number(*s, "position", 0.0);
        if (pos) {
          lo = std::min(lo, *pos);
          hi = std::max(hi, *pos);
        }
      }
    if (lo <= hi) out = {lo, hi};
  } else if (c.name == "pure_gain") {
    const std::optional<double> gain = number(c, "gain", 1.0);
    const Interval r = input_reach();
    if (gain && r.Bounded())
      out = {std::min(r.min * *gain, r.max * *gain), std::max(r.min * *gain, r.max * *gain)};
  } else if (c.name == "actuator" || c.name == "lag_filter" || c.name == "summer") {
    if (c.name != "summer" || Children(c, "input").size() == 1) out = input_reach();
  }
  if (const Element* clip = c.Child("clipto")) {
    const std::optional<double> lo = number(*clip, "min", out.min);
    const std::optional<double> hi = number(*clip, "max", out.max);
    if (lo) out.min = std::max(out.min, *lo);
    if (hi) out.max = std::min(out.max, *hi);
  }
  return out;
}

// The travel of a surface in rad (JSBSim's signs), from its -rad or -deg position.
std::optional<Interval> Reader::Travel(const std::string& surface) const {
  Interval r = Reach("fcs/" + surface + "-pos-rad");
  if (r.Bounded()) return r;
  r = Reach("fcs/" + surface + "-pos-deg");
  if (r.Bounded()) return Interval{r.min / kJsbsimRadToDeg, r.max / kJsbsimRadToDeg};
  return std::nullopt;
}

void Reader::ReadControlLimits(Aircraft& ac) {
  const auto limit = [&](const char* surface, ControlLimit& out, ControlLimit& jsb) {
    const std::optional<Interval> t = Travel(surface);
    if (!t || !(t->min < t->max)) {
      warnings_.push_back(file_ + ": the travel of fcs/" + std::string(surface) +
                          "-pos-rad is not found in the flight controls; flightsim's default "
                          "limits [" +
                          FormatNumber(out.min) + ", " + FormatNumber(out.max) + "] rad are used");
      jsb = out;
      return;
    }
    jsb = {t->min, t->max};
    out = jsb;
  };
  limit("elevator", ac.controls.elevator, aero_->elevator);
  limit("rudder", ac.controls.rudder, aero_->rudder);
  ControlLimit left = ac.controls.aileron, right = ac.controls.aileron;
  limit("left-aileron", left, aero_->left_aileron);
  limit("right-aileron", right, aero_->right_aileron);
  // aileron = -left aileron = +right aileron (JSBSim's signs, jsbsim_aircraft.hpp).
  ac.controls.aileron = {std::max(-left.max, right.min), std::min(-left.min, right.max)};
}
}  // namespace flightsim::detail::fdm_config
