// The nonlinear closed-loop tests' case: data/b747-cruise.yaml trimmed at its file's condition,
// its body-axes linearization and a loop's linear analysis on it, to compare the nonlinear
// closed loop (loop_simulation.hpp) with the linear one.
#pragma once

#include <functional>

#include "fixtures.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/trim.hpp"

namespace flightsim::testing {

struct TrimmedLoop {
  const Aircraft& aircraft;
  TrimResult trim;
  LoopAnalysis analysis;
};

// `plant` makes the loop's plant from the linearization and the trim; the caller keeps the
// result (a function-local static: one trim per test program and design).
inline TrimmedLoop B747CruiseLoop(
    const std::function<LoopPlant(const LinearizedAircraft&, const TrimResult&)>& plant,
    const LoopDesign& design) {
  const Aircraft& aircraft = BundledAircraft("b747-cruise.yaml");
  const TrimResult trim = Trim(aircraft, {});
  return {aircraft, trim, AnalyzeLoop(plant(Linearize(aircraft, trim, Axes::kBody), trim), design)};
}

// data/b747-cruise.yaml's linear model in body axes at its trim, through the facade (the loops'
// and the loop specs' plant), computed once per test program.
inline const LinearizedAircraft& B747CruiseBodyModel() {
  static const LinearizedAircraft model = [] {
    const Aircraft& ac = BundledAircraft("b747-cruise.yaml");
    return LinearModelAt(ac, TrimAt(ac, {}), Axes::kBody, AxesRule::kModelsOwn);
  }();
  return model;
}

}  // namespace flightsim::testing
