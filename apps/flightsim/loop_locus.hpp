// flightsim loop --locus: the root locus against the loop gain as a table, JSON or a picture.
#pragma once

#include <string>

#include "flightsim/root_locus.hpp"

namespace flightsim::cli {

// The text report: each branch's mode, pole at the first gain and crossings of the imaginary
// axis ("stable throughout" where it has none and starts stable), then the poles at each gain.
std::string RootLocusTable(const RootLocus& locus);

// {"gains": [...], "branches": [{"mode", "poles": [{"re", "im"}], "crossings": [...]}]}
std::string RootLocusJson(const RootLocus& locus, const std::string& input,
                          const std::string& output);

// The complex plane: each branch's poles joined along the gain, its pole at the first gain
// marked (x), its crossings (filled circles), arrows in the direction of increasing gain, the
// damping grid of FrameComplexPlane; titled "AIRCRAFT: OUTPUT fed back to INPUT" (the loop
// runs from the control `input` through the plant to the measured `output` and back). Drawn on
// `path` (FILE.svg, FILE.png or -).
void PlotRootLocus(const RootLocus& locus, const std::string& aircraft, const std::string& input,
                   const std::string& output, const std::string& path);

}  // namespace flightsim::cli
