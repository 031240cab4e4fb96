// flightsim loop --spec FILE: the general loop of a spec file (loop_spec.hpp), called from the
// loop command (apps/flightsim/loop.cpp) when --spec is given.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli.hpp"

namespace flightsim::cli {

struct LoopSpecOptions {
  std::string path;        // --spec
  bool nonlinear = false;  // --nonlinear
  double duration = 30;    // --duration, s
  double rate = 20;        // --rate, Hz
  std::string csv;         // --csv (with --nonlinear: the time history)
  std::string plot;        // --plot (with --nonlinear: the outputs and the controls against t)
};

// Throws InputError naming the flag and --spec for a loop flag given with --spec that has no
// effect there: the one loop's design, reference, regulator view, frequency data and root locus
// (the spec file describes the loop), and --duration, --rate without --nonlinear.
void RejectFlagsWithoutEffect(const CLI::App& loop, bool nonlinear);

void RunLoopSpec(const CommonOptions& common, const TrimOptions& trim,
                 const LoopSpecOptions& options);

}  // namespace flightsim::cli
