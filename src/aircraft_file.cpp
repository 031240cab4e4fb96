// Aircraft files (YAML) -> plain Aircraft data: the loader's entry points, which run its three
// steps (aircraft_read.hpp). Format: docs/aircraft-format.md; contract: shared/docs/interface.md
// "Aircraft file (YAML)".
#include "flightsim/aircraft_file.hpp"

#include <algorithm>

#include "aircraft_read.hpp"
#include "flightsim/errors.hpp"
#include "input_file.hpp"
#include "jsbsim_aircraft_read.hpp"
#include "yaml_reader.hpp"

namespace flightsim {

LoadedAircraft ParseAircraft(const std::string& text, const std::string& file_name) {
  using namespace detail;
  const FileReader reader(file_name);
  const YamlDocument doc = ReadYaml(text, file_name);
  if (doc.root == nullptr) {
    reader.Fail(1, "(top level)", "the file is empty, expected an aircraft map");
  }
  if (doc.documents > 1) {
    reader.Fail(doc.second_document_line, "(top level)",
                "expected one YAML document (one aircraft), got " + std::to_string(doc.documents));
  }
  const MapReader root(reader, *doc.root, "", 0, SchemaBlock(""));
  LoadedAircraft loaded;
  loaded.aircraft = ReadAircraftBlocks(reader, root, loaded.warnings);
  for (std::string& w : ResolveAircraft(reader, root, loaded.aircraft))
    loaded.warnings.push_back(std::move(w));
  return loaded;
}

LoadedAircraft LoadAircraft(const std::string& path, const JsbsimOptions& jsbsim) {
  const std::string text =
      detail::ReadInputFile(path, {"aircraft file", "an", detail::kMaxYamlFileBytes,
                                   "an aircraft file is a few kB of YAML or a JSBSim model's XML"});
  LoadedAircraft loaded = detail::LooksLikeXml(text)
                              ? detail::ReadJsbsimAircraft(text, path, jsbsim)
                              : ParseAircraft(text, path);
  std::vector<std::string>& read = loaded.aircraft.files_read;
  if (std::find(read.begin(), read.end(), path) == read.end()) read.insert(read.begin(), path);
  return loaded;
}

}  // namespace flightsim
