// The analyses' functions: derivatives, transfer, log_space, loop, root_locus, respond,
// max_sweep_points, sweep.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::python {

namespace {

// The signal of a PID term, LoopDesign::derivative_on or ::proportional_on, by its name.
LoopAction LoopActionNamed(const char* field, const std::string& name) {
  if (name == "error") return LoopAction::kError;
  if (name == "measurement") return LoopAction::kMeasurement;
  throw InputError(std::string(field) + ": must be \"error\" or \"measurement\", got \"" + name +
                   "\"");
}

// The LoopDesign of the keywords of loop and root_locus.
LoopDesign Design(double kp, double ki, double kd, double derivative_filter, double sensor_gain,
                  double sensor_lag, double washout, double actuator_lag, int sign,
                  const std::string& proportional_on, const std::string& derivative_on) {
  return {kp,
          ki,
          kd,
          derivative_filter,
          sensor_gain,
          sensor_lag,
          washout,
          actuator_lag,
          sign,
          LoopActionNamed("derivative_on", derivative_on),
          LoopActionNamed("proportional_on", proportional_on)};
}

// The disturbance input by its name, as `loop --disturbance` names it.
LoopInput DisturbanceNamed(const std::string& name) {
  if (name == "gust") return kGustInput;
  if (name == "noise") return kNoiseInput;
  if (name == "input") return kInputDisturbance;
  throw InputError("disturbance: must be \"gust\", \"noise\" or \"input\", got \"" + name + "\"");
}

}  // namespace

void BindAnalyses(py::module_& m) {
  m.def(
      "derivatives",
      [](const OperatingPoint& p) {
        return DerivativesDict(WithoutGil([&] { return Derivatives(p); }));
      },
      "point"_a);
  m.def(
      "transfer",
      [](const OperatingPoint& p, const std::string& input, const std::string& output,
         const std::vector<double>& frequencies) {
        return TransferDict(WithoutGil([&] { return TransferAt(p, input, output, frequencies); }));
      },
      "point"_a, "input"_a, "output"_a, "frequencies"_a = std::vector<double>{});
  m.def("log_space", &FrequencyGrid, "w_min"_a, "w_max"_a, "points"_a);
  m.def(
      "loop",
      [](const OperatingPoint& p, const std::string& input,
         const std::vector<std::pair<std::string, double>>& measure, double kp, double ki,
         double kd, double derivative_filter, double sensor_gain, double sensor_lag, double washout,
         double actuator_lag, int sign, double reference, const std::string& proportional_on,
         const std::string& derivative_on, std::optional<double> sensor_x,
         std::optional<std::string> disturbance, double disturbance_amplitude) {
        const LoopDesign design =
            Design(kp, ki, kd, derivative_filter, sensor_gain, sensor_lag, washout, actuator_lag,
                   sign, proportional_on, derivative_on);
        std::optional<Disturbance> d;
        if (disturbance) d = Disturbance{DisturbanceNamed(*disturbance), disturbance_amplitude};
        return LoopDict(
            WithoutGil([&] { return LoopAt(p, input, measure, design, reference, sensor_x, d); }));
      },
      "point"_a, "input"_a, "measure"_a, "kp"_a, "ki"_a, "kd"_a, "derivative_filter"_a,
      "sensor_gain"_a, "sensor_lag"_a, "washout"_a, "actuator_lag"_a, "sign"_a, "reference"_a,
      "proportional_on"_a = "error", "derivative_on"_a = "error", "sensor_x"_a = py::none(),
      "disturbance"_a = py::none(), "disturbance_amplitude"_a = 1.0);
  m.def(
      "root_locus",
      [](const OperatingPoint& p, const std::string& input,
         const std::vector<std::pair<std::string, double>>& measure, double kp, double ki,
         double kd, double derivative_filter, double sensor_gain, double sensor_lag, double washout,
         double actuator_lag, int sign, double min_gain, double max_gain, int points,
         const std::string& proportional_on, const std::string& derivative_on,
         std::optional<double> sensor_x) {
        const LoopDesign design =
            Design(kp, ki, kd, derivative_filter, sensor_gain, sensor_lag, washout, actuator_lag,
                   sign, proportional_on, derivative_on);
        return LocusDict(WithoutGil([&] {
          return LocusAt(p, input, measure, design, sensor_x, min_gain, max_gain, points);
        }));
      },
      "point"_a, "input"_a, "measure"_a, "kp"_a, "ki"_a, "kd"_a, "derivative_filter"_a,
      "sensor_gain"_a, "sensor_lag"_a, "washout"_a, "actuator_lag"_a, "sign"_a, "min_gain"_a,
      "max_gain"_a, "points"_a, "proportional_on"_a = "error", "derivative_on"_a = "error",
      "sensor_x"_a = py::none());
  // A time response: the inputs from a pulse (`shape` step, impulse or doublet of `input`) or
  // from a history in the CSV form of `sim --inputs` (`history`: its text, named `source` in
  // messages; or `history_path`, a file).
  m.def(
      "respond",
      [](const OperatingPoint& p, const std::string& shape, const std::string& input,
         double amplitude, double width, double start, const std::string& history,
         const std::string& history_path, const std::string& source, std::optional<double> duration,
         std::optional<double> rate, double rtol, double atol, const std::string& method,
         std::optional<std::array<double, 3>> wind, bool nonlinear, bool linear, bool outputs,
         double sensor_x) {
        const Response response = WithoutGil([&] {
          ResponseArguments a;
          if (!history_path.empty())
            a.inputs = LoadInputHistory(history_path);
          else if (shape == "history")
            a.inputs = ParseInputHistory(history, source);
          else
            try {
              a.inputs = PulseHistory(shape, input, amplitude, width, start);
            } catch (const InputError& e) {
              throw InputError(KeywordsForFields(e.what()));
            }
          // Unless given, the history's last time (sim), else 60 s, as the command line.
          const double last = shape == "history" ? a.inputs.rows().back().t : 0.0;
          a.options.duration = duration.value_or(last > 0.0 ? last : 60.0);
          // Unless given, the rate that shows the fastest mode, as the command line.
          a.options.rate = rate ? *rate : ResponseRateAt(*p.aircraft, p.point).rate;
          a.options.integrator.rtol = rtol;
          a.options.integrator.atol = atol;
          a.options.integrator.method = IntegrationMethodNamed(method);
          if (wind) a.wind = Eigen::Vector3d((*wind)[0], (*wind)[1], (*wind)[2]);
          a.nonlinear = nonlinear;
          a.linear = linear;
          a.outputs = outputs;
          a.sensor_x = sensor_x;
          return Respond(p, a);
        });
        return RunsDict(response);
      },
      "point"_a, "shape"_a, "input"_a = "", "amplitude"_a = 0.0, "width"_a = 0.0, "start"_a = 0.0,
      "history"_a = "", "history_path"_a = "", "source"_a = "inputs", "duration"_a = py::none(),
      "rate"_a = py::none(), "rtol"_a = 1e-8, "atol"_a = 1e-8, "method"_a = "auto",
      "wind"_a = py::none(), "nonlinear"_a = true, "linear"_a = false, "outputs"_a = false,
      "sensor_x"_a = 0.0);
  m.def("max_sweep_points", [] { return kMaxSweepPoints; });
  m.def(
      "sweep",
      [](const std::shared_ptr<Aircraft>& aircraft, const std::vector<double>& altitudes,
         const std::vector<double>& speeds, const std::vector<double>& machs, unsigned threads,
         bool glide, std::optional<double> throttle, std::optional<double> mass,
         std::optional<double> cg, std::optional<double> cg_mac, const std::vector<double>& masses,
         const std::vector<double>& cgs, const std::vector<double>& cg_macs) {
        const SweepArguments arguments{altitudes,          speeds, machs, threads, glide, throttle,
                                       {mass, cg, cg_mac}, masses, cgs,   cg_macs};
        std::vector<SweepPoint> points;
        WithoutGil([&] {
          SweepAircraft(aircraft, arguments, [&](const SweepPoint& p) { points.push_back(p); });
        });
        py::list out;
        for (const SweepPoint& p : points)
          out.append(SweepPointDict(p, aircraft->flying_qualities));
        return out;
      },
      "aircraft"_a, "altitudes"_a, "speeds"_a, "machs"_a, "threads"_a = 0, "glide"_a = false,
      "throttle"_a = py::none(), "mass"_a = py::none(), "cg"_a = py::none(),
      "cg_mac"_a = py::none(), "masses"_a = std::vector<double>{}, "cgs"_a = std::vector<double>{},
      "cg_macs"_a = std::vector<double>{});
}

}  // namespace flightsim::python
