// A YAML aircraft file's `jsbsim:` block: the JSBSim file it names, read with its settings.
#include <filesystem>
#include <string>
#include <string_view>

#include "flightsim/errors.hpp"
#include "input_file.hpp"
#include "jsbsim_aircraft_read.hpp"
#include "xml_tree.hpp"
#include "yaml_reader.hpp"

namespace flightsim::detail {

LoadedAircraft ReadJsbsimReference(const FileReader& reader, const MapReader& map) {
  const std::string named =
      reader.ReadString(map.Required("file"), map.Child("file"), map.KeyLine("file"));
  const std::filesystem::path path =
      std::filesystem::path(reader.file()).parent_path() / std::filesystem::path(named);
  JsbsimOptions options;
  map.ReadNumbers(options);
  if (const YamlNode* gear = map.Find("gear_down"))
    options.gear_down = reader.ReadBool(*gear, map.Child("gear_down"), map.KeyLine("gear_down"));
  try {
    const std::string text =
        ReadInputFile(path.string(), {"JSBSim aircraft file", "a", xml::kMaxFileBytes,
                                      "a JSBSim aircraft file is a few hundred kB of XML"});
    return ReadJsbsimAircraft(text, path.string(), options);
  } catch (const InputError& e) {
    if (std::string_view(e.what()).rfind(reader.file(), 0) == 0) throw;
    reader.Fail(map.KeyLine("file"), map.Child("file"), e.what());
  }
}
}  // namespace flightsim::detail
