// The regulator's view of a loop (loop.hpp): the response to a disturbance step with no
// reference, and its figures (peak, recovery into 5 % of the peak, residual).
#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/types.hpp"

namespace flightsim {
namespace {

DisturbanceResponse StepOf(const StateSpace& block, const std::vector<std::complex<double>>& poles,
                           bool stable, double amplitude, std::optional<double> duration) {
  if (!std::isfinite(amplitude) || amplitude == 0.0)
    throw InputError("DisturbanceStep(amplitude): must be a nonzero finite number, got " +
                     FormatNumber(amplitude));
  const StepGrid grid = StepGridFor(poles, duration);
  DisturbanceResponse out;
  out.response = StepResponse(block, grid.duration, grid.dt);
  for (double& y : out.response.y) y *= amplitude;
  if (!stable) return out;
  const std::optional<double> dc = ComputeTransferFunction(block).dc_gain;
  if (!dc) return out;
  const RegulatorFigures f = ComputeRegulatorFigures(out.response, amplitude * *dc);
  if (f.peak != 0.0) out.figures = f;
  return out;
}

}  // namespace

RegulatorFigures ComputeRegulatorFigures(const TimeResponse& r, double residual) {
  RegulatorFigures f;
  f.residual = residual;
  for (std::size_t k = 0; k < r.y.size(); ++k) {
    if (std::abs(r.y[k]) > std::abs(f.peak)) {
      f.peak = r.y[k];
      f.peak_time = r.t[k];
    }
  }
  const double band = 0.05 * std::abs(f.peak);
  std::size_t last_out = r.y.size();  // none outside the band
  for (std::size_t k = r.y.size(); k-- > 0;) {
    if (std::abs(r.y[k] - residual) > band) {
      last_out = k;
      break;
    }
  }
  if (last_out == r.y.size())
    f.recovery_time = r.t.empty() ? 0.0 : r.t.front();
  else if (last_out + 1 < r.y.size())
    f.recovery_time = r.t[last_out + 1];
  return f;
}

DisturbanceResponse DisturbanceStep(const LoopAnalysis& a, LoopInput input, double amplitude,
                                    std::optional<double> duration) {
  if (input == kReferenceInput)
    throw InputError("DisturbanceStep(input): the reference is not a disturbance (ReferenceStep)");
  return StepOf(ClosedLoopBlock(a.closed_loop, input), a.closed_loop_poles, a.stable, amplitude,
                duration);
}

DisturbanceResponse OpenLoopDisturbanceStep(const LoopPlant& plant, LoopInput input,
                                            double amplitude, std::optional<double> duration) {
  if (input != kGustInput && input != kInputDisturbance)
    throw InputError(
        "OpenLoopDisturbanceStep(input): only the gust and the input disturbance reach the "
        "open loop's y");
  StateSpace block = plant.block;
  if (input == kGustInput) {
    block.B = plant.gust_B;
    block.D = plant.gust_D;
  }
  const std::vector<std::complex<double>> poles = PolesOf(block.A);
  return StepOf(block, poles, AllPolesStable(poles, AxisBand(poles, {})), amplitude, duration);
}

}  // namespace flightsim
