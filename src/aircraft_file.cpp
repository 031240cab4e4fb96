// Aircraft files (YAML) -> plain Aircraft data: the loader's entry points, which run its three
// steps (aircraft_read.hpp). Format: docs/aircraft-format.md; contract: shared/docs/interface.md
// "Aircraft file (YAML)".
#include "flightsim/aircraft_file.hpp"

#include "aircraft_read.hpp"
#include "flightsim/errors.hpp"
#include "input_file.hpp"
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
  loaded.aircraft = ReadAircraftBlocks(reader, root);
  loaded.warnings = ResolveAircraft(reader, root, loaded.aircraft);
  return loaded;
}

LoadedAircraft LoadAircraft(const std::string& path) {
  const std::string text = detail::ReadInputFile(
      path, {"aircraft file", "an", detail::kMaxYamlFileBytes, "an aircraft is a few kB of YAML"});
  LoadedAircraft loaded = ParseAircraft(text, path);
  loaded.aircraft.files_read.insert(loaded.aircraft.files_read.begin(), path);
  return loaded;
}

}  // namespace flightsim
