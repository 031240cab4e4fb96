// flightsim loop --spec FILE: the general loop of a spec file (loop_spec.hpp), called from the
// loop command (apps/flightsim/loop.cpp) when --spec is given.
#pragma once

#include <string>

#include "cli.hpp"

namespace flightsim::cli {

struct LoopSpecOptions {
  std::string path;        // --spec
  bool nonlinear = false;  // --nonlinear
  double duration = 30;    // --duration, s
  double rate = 20;        // --rate, Hz
  std::string csv;         // --csv (with --nonlinear: the time history)
};

void RunLoopSpec(const CommonOptions& common, const TrimOptions& trim,
                 const LoopSpecOptions& options);

}  // namespace flightsim::cli
