// A JSBSim aircraft file read into an Aircraft (jsbsim_aircraft_read.hpp; docs/jsbsim.md): the
// reader's passes in order (src/jsbsim_aircraft_reader.hpp), with the options, metrics and
// propulsion, and the element helpers every pass uses.
#include "jsbsim_aircraft_read.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
#include "jsbsim_aircraft_reader.hpp"

namespace flightsim::detail {
namespace fdm_config {

[[noreturn]] void Fail(const std::string& file, const Element& e, const std::string& what) {
  throw InputError(file + ":" + std::to_string(e.line) + ": <" + e.name + ">: " + what);
}

const Element& RequiredChild(const std::string& file, const Element& parent, const char* name) {
  const Element* c = parent.Child(name);
  if (c == nullptr) Fail(file, parent, std::string("has no <") + name + ">, which flightsim needs");
  return *c;
}

std::vector<const Element*> Children(const Element& parent, std::string_view name) {
  std::vector<const Element*> out;
  for (const auto& c : parent.children)
    if (c->name == name) out.push_back(c.get());
  return out;
}

std::string AttributeOr(const Element& e, std::string_view key, std::string fallback) {
  const std::string* v = e.Attribute(key);
  return v != nullptr ? *v : fallback;
}

LoadedAircraft Reader::Run() {
  if (root_->name != "fdm_config")
    Fail(file_, *root_,
         "not a JSBSim aircraft model (its root element is <" + root_->name +
             ">, expected <fdm_config>)");
  CheckOptions();
  CollectComponents();
  LoadedAircraft loaded;
  Aircraft& ac = loaded.aircraft;
  ac.name = AttributeOr(*root_, "name", file_);
  ac.source = file_;
  ac.files_read.push_back(file_);
  ac.files_read.insert(ac.files_read.end(), system_files_.begin(), system_files_.end());
  ReadMetrics(ac);
  ReadPropulsion(ac);
  ReadMassBalance(ac);
  ReadControlLimits(ac);
  ReadAerodynamics(ac);
  loaded.warnings = std::move(warnings_);
  return loaded;
}

void Reader::CheckOptions() const {
  const auto fraction = [&](const char* field, double v) {
    if (!(v >= 0 && v <= 1))
      throw InputError(file_ + ": JsbsimOptions::" + field + " must be within [0, 1], got " +
                       FormatNumber(v));
  };
  if (options_.fuel) fraction("fuel", *options_.fuel);
  fraction("speedbrake", options_.speedbrake);
  fraction("spoilers", options_.spoilers);
  if (!std::isfinite(options_.flaps_deg) || options_.flaps_deg < 0 || options_.flaps_deg > 90)
    throw InputError(file_ + ": JsbsimOptions::flaps_deg must be within [0, 90] deg, got " +
                     FormatNumber(options_.flaps_deg));
}

void Reader::ReadMetrics(Aircraft& ac) {
  const Element& m = RequiredChild(file_, *root_, "metrics");
  const auto positive = [&](const char* name, Quantity q) {
    const Element& e = RequiredChild(file_, m, name);
    const double v = jsbsim::ValueInSi(e, q, file_);
    if (!(v > 0)) Fail(file_, e, "must be > 0, got " + FormatNumber(v));
    return v;
  };
  ac.geometry.S = positive("wingarea", Quantity::kArea);
  ac.geometry.b = positive("wingspan", Quantity::kLengthFt);
  ac.geometry.c = positive("chord", Quantity::kLengthFt);
  const auto optional = [&](const char* name, Quantity q) {
    return jsbsim::ChildValueInSi(m, name, q, 0.0, file_);
  };
  incidence_ = optional("wing_incidence", Quantity::kAngleRad);
  htail_area_ = optional("htailarea", Quantity::kArea);
  htail_arm_ = optional("htailarm", Quantity::kLengthFt);
  vtail_area_ = optional("vtailarea", Quantity::kArea);
  vtail_arm_ = optional("vtailarm", Quantity::kLengthFt);
  for (const Element* loc : Children(m, "location")) {
    const std::string name = AttributeOr(*loc, "name");
    if (name == "AERORP") aerorp_ = jsbsim::LocationInSi(*loc, file_);
  }
  if (!aerorp_) Fail(file_, m, "has no <location name=\"AERORP\">, which flightsim needs");
}

// The engines and tanks (src/jsbsim_propulsion_read.cpp). An engine kind that reader does not
// model yet leaves the aircraft without thrust and tanks, with a warning.
void Reader::ReadPropulsion(Aircraft& ac) {
  const Element* p = root_->Child("propulsion");
  if (p == nullptr) return;
  // An engine flightsim cannot fly is the reader's one-line error, never an aircraft flown
  // without it (which would trim as a glider and call it level flight).
  jsbsim::PropulsionRead read = jsbsim::ReadPropulsion(*p, file_, options_.fuel);
  for (const jsbsim::EngineSource& s : read.sources)
    for (const std::string* f : {&s.engine_file, &s.thruster_file})
      if (!f->empty() &&
          std::find(ac.files_read.begin(), ac.files_read.end(), *f) == ac.files_read.end())
        ac.files_read.push_back(*f);
  tanks_ = std::move(read.tanks);
  if (!read.propulsion.engines.empty())
    propulsion_ = std::make_shared<jsbsim::Propulsion>(std::move(read.propulsion));
}

}  // namespace fdm_config

bool LooksLikeXml(std::string_view text) {
  const std::size_t i = text.find_first_not_of(" \t\r\n");
  // A UTF-8 byte-order mark before the declaration.
  if (i != std::string_view::npos && text.substr(i, 3) == "\xEF\xBB\xBF")
    return LooksLikeXml(text.substr(i + 3));
  return i != std::string_view::npos && text[i] == '<';
}

LoadedAircraft ReadJsbsimAircraft(std::string_view text, const std::string& file,
                                  const JsbsimOptions& options) {
  return fdm_config::Reader(text, file, options).Run();
}
}  // namespace flightsim::detail
