// Every call of the Python module into the flightsim library (see pipeline.hpp).
#include "pipeline.hpp"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/stability_axes.hpp"

namespace flightsim::python {

// The library's messages name API fields (TrimRequest::bank, Condition::altitude, ...); a
// Python user gave keywords of the same names (bank=..., altitude=...), so the prefix goes.
// Loading::cg_mac is the keyword cg given as a percentage of the mean aerodynamic chord.
std::string KeywordsForFields(std::string message) {
  const auto replace_all = [&](std::string_view from, std::string_view to) {
    for (size_t at = message.find(from); at != std::string::npos;
         at = message.find(from, at + to.size()))
      message.replace(at, from.size(), to);
  };
  replace_all("Loading::cg_mac", "cg");
  replace_all("ComputeRootLocus(min_gain, max_gain)", "min_gain, max_gain");
  replace_all("ComputeRootLocus(points)", "points");
  replace_all("DisturbanceStep(amplitude)", "disturbance_amplitude");
  // Every other field or function a message of a Python call can name, by its keyword.
  static constexpr std::pair<std::string_view, std::string_view> kKeywords[] = {
      {"LogSpace(w_min)", "wmin"},
      {"LogSpace(w_max)", "wmax"},
      {"LogSpace(points)", "points"},
      {"OutputSignalsAt: sensor_x", "sensor_x:"},
      {"MakeStateSpace(input)", "input"},
      {"MakeStateSpace(output)", "output"},
      {"OutputSignalBlock(input)", "input"},
      {"OutputSignalBlock(output)", "output"},
      {"OutputSignalBlockAt(measure)", "output/measure"},
      {"MakeLoopPlant(measure)", "output/measure"},
      {"ReferenceStep(amplitude)", "reference"},
      {"RegulatorResponsesOf(disturbance)", "disturbance"},
      {"StepInput(start)", "start"},
      {"ImpulseInput(start)", "start"},
      {"DoubletInput(start)", "start"},
      {"ImpulseInput(width)", "width"},
      {"DoubletInput(width)", "width"},
      {"IntegrationSpan::t_final", "duration"},
      {"IntegrationSpan::rate", "rate"},
      {"InputHistory::AddWind", "wind"},
      {"SweepRequest::altitudes", "altitude"},
      {"SweepRequest::speeds", "speed"},
      {"SweepRequest::machs", "mach"},
      {"SweepRequest::masses", "mass"},
      {"SweepRequest::cgs", "cg"},
  };
  for (const auto& [field, keyword] : kKeywords) replace_all(field, keyword);
  for (std::string_view prefix :
       {"TrimRequest::", "Condition::", "SimulationOptions::", "LoopDesign::", "Loading::",
        "ResponseRequest::", "IntegratorOptions::"})
    replace_all(prefix, "");
  return message;
}

namespace {

// Runs a library call, its InputError's message in keywords (a CoupledFlightError stays one).
template <typename F>
auto InKeywords(F&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const CoupledFlightError& e) {
    throw CoupledFlightError(KeywordsForFields(e.what()));
  } catch (const InputError& e) {
    throw InputError(KeywordsForFields(e.what()));
  }
}

// The aircraft at `loading` (AircraftAtLoading), the file's own (no copy) where it is empty.
std::shared_ptr<const Aircraft> AtLoading(const std::shared_ptr<const Aircraft>& aircraft,
                                          const Loading& loading) {
  if (!loading.mass && !loading.cg && !loading.cg_mac) return aircraft;
  return std::make_shared<const Aircraft>(
      InKeywords([&] { return AircraftAtLoading(*aircraft, loading); }));
}

}  // namespace

LoadedFile Load(const std::string& path) {
  LoadedAircraft loaded = LoadAircraft(path);
  return {std::make_shared<const Aircraft>(std::move(loaded.aircraft)), std::move(loaded.warnings)};
}

OperatingPoint TrimAircraft(const std::shared_ptr<const Aircraft>& aircraft,
                            const TrimArguments& a) {
  if (!aircraft->aerodynamics)
    throw InputError("trim: aircraft '" + aircraft->name +
                     "' has no aerodynamics block (stability_derivatives only: use its reference)");
  // Keywords replace the start condition's values; the speed and the Mach number are one choice
  // (both given: the condition refuses them), a given altitude is ISA (no density override).
  Condition condition = StartCondition(*aircraft);
  if (a.altitude) {
    condition.altitude = *a.altitude;
    condition.density.reset();
  }
  if (a.speed || a.mach) {
    condition.speed = a.speed;
    condition.mach = a.mach;
  }
  condition.gamma = a.gamma.value_or(0.0);
  TrimRequest request;
  request.condition = condition;
  request.given.gamma = a.gamma.has_value();
  request.turn_rate = a.turn_rate;
  request.bank = a.bank;
  request.sideslip = a.sideslip;
  request.load_factor = a.load_factor;
  request.glide = a.glide;
  request.throttle = a.throttle;
  const std::shared_ptr<const Aircraft> loaded = AtLoading(aircraft, a.loading);
  return {loaded, InKeywords([&] { return TrimAt(*loaded, request); })};
}

OperatingPoint Reference(const std::shared_ptr<const Aircraft>& aircraft) {
  if (aircraft->aerodynamics || !aircraft->stability_derivatives)
    throw InputError("reference: aircraft '" + aircraft->name +
                     "' needs stability_derivatives and no aerodynamics block (trim it instead)");
  return {aircraft, TrimAt(*aircraft, TrimRequest{})};
}

LinearizedAircraft LinearModel(const OperatingPoint& p, Axes axes) {
  return LinearModelAt(*p.aircraft, p.point, axes);
}

std::optional<Outputs> OutputsAt(const OperatingPoint& p, const LinearizedAircraft& model,
                                 double sensor_x) {
  if (!p.point.trim) return std::nullopt;
  const TrimResult& trim = *p.point.trim;
  const LinearizedAircraft body =
      model.axes == Axes::kBody ? model : LinearModelAt(*p.aircraft, p.point, Axes::kBody);
  Outputs out{InKeywords([&] { return OutputSignalsAt(body, trim, sensor_x); }), {}};
  out.C_model = out.body.C;
  if (model.axes == Axes::kStability) {
    using Jet = ceres::Jet<double, kNumStates>;
    StateVector<Jet> x;
    for (int i = 0; i < kNumStates; ++i) x[i] = Jet(trim.x[i], i);
    const StateVector<Jet> x_S = StabilityStateFromBody(x, trim.alpha);
    Eigen::Matrix<double, kNumStates, kNumStates> T;
    for (int i = 0; i < kNumStates; ++i) T.row(i) = x_S[i].v.transpose();
    out.C_model = out.body.C * T.inverse();
  }
  return out;
}

ModalAnalysis Analyse(const OperatingPoint& p, Axes axes) {
  ModalAnalysis a{InKeywords([&] { return AnalyzeModes(*p.aircraft, p.point, axes); }),
                  p.aircraft->flying_qualities,
                  {}};
  if (a.flying_qualities)
    a.verdicts = HandlingQualities(a.analysis.modes, *a.flying_qualities, a.analysis.n_alpha);
  return a;
}

StabilityDerivativeSet Derivatives(const OperatingPoint& p) {
  return InKeywords([&] { return DerivativesAt(*p.aircraft, p.point); });
}

std::vector<double> FrequencyGrid(double w_min, double w_max, int points) {
  return InKeywords([&] { return LogSpace(w_min, w_max, points); });
}

Transfer TransferAt(const OperatingPoint& p, const std::string& input, const std::string& output,
                    const std::vector<double>& frequencies) {
  Transfer t;
  t.block = InKeywords([&] {
    return MakeStateSpace(LinearModelAt(*p.aircraft, p.point, Axes::kStability), input, output);
  });
  t.tf = ComputeTransferFunction(t.block);
  if (!frequencies.empty()) {
    const HessenbergRealization h = MakeHessenbergRealization(t.block);
    t.bode = Bode(h, t.tf, frequencies);
    t.figures = ComputeBodeFigures(h, t.tf, t.bode);
  }
  return t;
}

namespace {

// The plant of LoopAt and LocusAt (SignalLoopPlantAt), `sensor_x` only where nz_sensor is
// measured.
LoopPlant PlantOf(const OperatingPoint& p, const std::string& input,
                  const std::vector<std::pair<std::string, double>>& measure,
                  std::optional<double> sensor_x) {
  if (sensor_x && std::none_of(measure.begin(), measure.end(),
                               [](const auto& m) { return m.first == "nz_sensor"; }))
    throw InputError("sensor_x: places the nz_sensor output; measure nz_sensor");
  return InKeywords([&] {
    return SignalLoopPlantAt(*p.aircraft, p.point, input, measure, sensor_x.value_or(0));
  });
}

}  // namespace

Loop LoopAt(const OperatingPoint& p, const std::string& input,
            const std::vector<std::pair<std::string, double>>& measure, const LoopDesign& design,
            double reference, std::optional<double> sensor_x,
            std::optional<Disturbance> disturbance) {
  Loop loop{PlantOf(p, input, measure, sensor_x), {}, {}, {}};
  loop.analysis = InKeywords([&] { return AnalyzeLoop(loop.plant, design); });
  if (disturbance)
    loop.regulator = InKeywords([&] {
      return RegulatorResponsesOf(loop.plant, loop.analysis, disturbance->input,
                                  disturbance->amplitude);
    });
  else
    loop.step = ReferenceStep(loop.analysis, reference);
  return loop;
}

Locus LocusAt(const OperatingPoint& p, const std::string& input,
              const std::vector<std::pair<std::string, double>>& measure, const LoopDesign& design,
              std::optional<double> sensor_x, double min_gain, double max_gain, int points) {
  Locus l{PlantOf(p, input, measure, sensor_x), {}};
  l.locus =
      InKeywords([&] { return ComputeRootLocus(l.plant, design, min_gain, max_gain, points); });
  return l;
}

Response Respond(const OperatingPoint& p, const ResponseArguments& arguments) {
  ResponseRequest request;
  request.inputs = arguments.inputs;
  if (arguments.wind) {
    if (!(arguments.wind->stableNorm() <= kMaxWindSpeed))  // also nan
      throw InputError("wind: must be finite and at most " + FormatNumber(kMaxWindSpeed) +
                       " m/s in magnitude, got " +
                       FormatNumber(arguments.wind->stableNorm(), kMaxWindSpeed) + " m/s");
    request.inputs.AddWind(*arguments.wind);
  }
  request.options = arguments.options;
  request.nonlinear = arguments.nonlinear;
  request.linear = arguments.linear;
  return InKeywords([&] {
    Response r{SimulateResponse(*p.aircraft, p.point, request), {}};
    if (arguments.outputs)
      r.outputs = ResponseOutputsOf(*p.aircraft, p.point, request, r.runs, arguments.sensor_x);
    return r;
  });
}

InputHistory PulseHistory(const std::string& shape, const std::string& input, double amplitude,
                          double width, double start) {
  const std::optional<int> control = ControlIndexOf(input);
  if (!control)
    throw InputError("input: unknown control '" + input +
                     "' (elevator, aileron, rudder, throttle)");
  if (!std::isfinite(amplitude)) throw InputError("amplitude: must be finite");
  if (shape == "step") return StepInput(*control, amplitude, start);
  if (shape == "impulse") return ImpulseInput(*control, amplitude, width, start);
  if (shape == "doublet") return DoubletInput(*control, amplitude, width, start);
  throw std::logic_error("PulseHistory: unknown shape '" + shape + "'");
}

Eigen::MatrixXd ResponseSignals(const SimulationResult& r) {
  const std::size_t n = r.trajectory.t.size();
  Eigen::MatrixXd s(n, kNumResponseSignals);
  for (std::size_t k = 0; k < n; ++k) {
    const ResponseSignalVector row = ResponseSignalsAt(r, k);
    for (int i = 0; i < kNumResponseSignals; ++i) s(k, i) = row[i];
  }
  return s;
}

void SweepAircraft(const std::shared_ptr<const Aircraft>& file, const SweepArguments& arguments,
                   const std::function<void(const SweepPoint&)>& sink) {
  SweepRequest request;
  request.base = StartCondition(*file);
  request.altitudes = arguments.altitudes;
  request.speeds = arguments.speeds;
  request.machs = arguments.machs;
  request.threads = arguments.threads;
  request.trim.glide = arguments.glide;
  request.trim.throttle = arguments.throttle;
  // The loading through the sweep (AircraftAtLoading per point), as `sweep --mass --cg`: one
  // loading for every point (a loading the aircraft refuses is an InputError up front), or grid
  // axes (a loading refused is that point's error).
  const Loading& l = arguments.loading;
  if ((l.mass && !arguments.masses.empty()) ||
      ((l.cg || l.cg_mac) && !(arguments.cgs.empty() && arguments.cg_macs.empty())))
    throw std::logic_error("SweepAircraft: a loading both fixed and swept");
  AtLoading(file, l);
  request.masses = l.mass ? std::vector<double>{*l.mass} : arguments.masses;
  request.cgs = l.cg ? std::vector<double>{*l.cg} : arguments.cgs;
  request.cg_macs = l.cg_mac ? std::vector<double>{*l.cg_mac} : arguments.cg_macs;
  // A point's error in the keywords' words (cg for Loading::cg, ...), as its message would be.
  InKeywords([&] {
    Sweep(*file, request, [&](const SweepPoint& p) {
      if (p.error.empty()) return sink(p);
      SweepPoint worded = p;
      worded.error = KeywordsForFields(p.error);
      sink(worded);
    });
  });
}

}  // namespace flightsim::python
