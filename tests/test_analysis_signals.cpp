// The facade's output-signal and regulator calls (analysis_signals.hpp): each is the lower-level
// calls it names, made at the operating point, and refuses what they cannot do.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "flightsim/analysis_signals.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/output_signals.hpp"

namespace flightsim {
namespace {

using testing::DataFile;

TEST(AnalysisSignals, ResponseOutputsAreEachRunsOutputSignals) {
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  const OperatingPoint op = TrimAt(ac, TrimRequest{});
  ResponseRequest request;
  request.inputs = StepInput(kElevator, -1 * kDegToRad, 0.5);
  request.options.duration = 3;
  request.options.rate = 10;
  request.linear = true;
  const ResponseRuns runs = SimulateResponse(ac, op, request);
  const ResponseOutputs out = ResponseOutputsOf(ac, op, request, runs, 1.5);
  // The same calls on the same runs: the same doubles.
  EXPECT_EQ(out.nonlinear,
            NonlinearResponseOutputs(ac, runs.start, request.inputs, *runs.nonlinear, 1.5));
  EXPECT_EQ(out.linear, LinearResponseOutputs(ac, runs.start, request.inputs, *runs.linear, 1.5));
  EXPECT_EQ(out.nonlinear.size(), runs.nonlinear->trajectory.t.size());

  const Aircraft sd = LoadAircraft(DataFile("b747-derivatives.yaml")).aircraft;
  const OperatingPoint ref = TrimAt(sd, TrimRequest{});
  request.nonlinear = false;
  const ResponseRuns linear_only = SimulateResponse(sd, ref, request);
  EXPECT_THROW(
      {
        try {
          ResponseOutputsOf(sd, ref, request, linear_only);
        } catch (const InputError& e) {
          EXPECT_EQ(std::string(e.what()).rfind("ResponseRequest::outputs: ", 0), 0u);
          throw;
        }
      },
      InputError);
}

TEST(AnalysisSignals, SignalLoopPlantsAreTheStatesOrTheOutputSignalBlock) {
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const OperatingPoint op = TrimAt(ac, TrimRequest{});
  const LoopPlant theta = SignalLoopPlantAt(ac, op, "elevator", {{"theta", 1.0}}, 5.0);
  const LoopPlant direct = LoopPlantAt(ac, op, "elevator", {{"theta", 1.0}});
  EXPECT_EQ(theta.block.A, direct.block.A);
  EXPECT_EQ(theta.gust_B, direct.gust_B);
  EXPECT_EQ(theta.gust, "w_g");
  const LoopPlant nz = SignalLoopPlantAt(ac, op, "elevator", {{"nz_sensor", 1.0}}, 5.0);
  const StateSpace block =
      OutputSignalBlock(LinearModelAt(ac, op, Axes::kBody), *op.trim, "elevator", "nz_sensor", 5.0);
  EXPECT_EQ(nz.block.A, block.A);
  EXPECT_EQ(nz.block.C, block.C);
  EXPECT_EQ(nz.block.D, block.D);
  EXPECT_TRUE(nz.gust.empty());

  const Aircraft sd = LoadAircraft(DataFile("b747-derivatives.yaml")).aircraft;
  EXPECT_THROW(SignalLoopPlantAt(sd, TrimAt(sd, TrimRequest{}), "elevator", {{"nz", 1.0}}),
               InputError);
}

TEST(AnalysisSignals, RegulatorResponsesAreTheClosedAndOpenDisturbanceSteps) {
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const OperatingPoint op = TrimAt(ac, TrimRequest{});
  LoopDesign design;
  design.kp = -2;
  design.washout = 3;
  const LoopPlant plant = SignalLoopPlantAt(ac, op, "rudder", {{"r", 1.0}});
  const LoopAnalysis a = AnalyzeLoop(plant, design);
  const RegulatorResponses gust = RegulatorResponsesOf(plant, a, kGustInput, 2.0);
  EXPECT_EQ(gust.closed.response.y, DisturbanceStep(a, kGustInput, 2.0).response.y);
  ASSERT_TRUE(gust.open.has_value());
  EXPECT_EQ(gust.open->response.y, OpenLoopDisturbanceStep(plant, kGustInput, 2.0).response.y);
  EXPECT_FALSE(RegulatorResponsesOf(plant, a, kNoiseInput, 0.01).open.has_value());
  EXPECT_THROW(RegulatorResponsesOf(plant, a, kReferenceInput, 1.0), InputError);
  // The plant of an output signal has no gust input.
  const LoopPlant nz = SignalLoopPlantAt(ac, op, "elevator", {{"nz", 1.0}});
  design.washout = 0;
  EXPECT_THROW(RegulatorResponsesOf(nz, AnalyzeLoop(nz, design), kGustInput, 1.0), InputError);
}

}  // namespace
}  // namespace flightsim
