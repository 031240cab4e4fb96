// Where the tests and the benchmarks (bench/bench_jsbsim.cpp) find JSBSim's aircraft:
// FLIGHTSIM_JSBSIM_ROOT (JSBSim's root, with aircraft/ and engine/: jsbsim.get_default_root_dir()),
// else the pinned jsbsim package in the source tree's .venv (python/requirements.txt;
// scripts/setup.sh installs it).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace flightsim::testing {

// JSBSim's root directory, or empty when neither place has one.
inline std::string JsbsimRoot() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("FLIGHTSIM_JSBSIM_ROOT"); env != nullptr && *env != '\0')
    return fs::is_directory(fs::path(env) / "aircraft") ? env : "";
  const fs::path lib = fs::path(FLIGHTSIM_DATA_DIR).parent_path() / ".venv" / "lib";
  std::error_code ec;
  if (!fs::is_directory(lib, ec)) return "";
  for (const auto& d : fs::directory_iterator(lib, ec)) {
    const fs::path root = d.path() / "site-packages" / "jsbsim";
    if (d.path().filename().string().rfind("python3", 0) == 0 &&
        fs::is_directory(root / "aircraft"))
      return root.string();
  }
  return "";
}

}  // namespace flightsim::testing
