#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <string_view>
#include <utility>

#include "cli.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/airspeed.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/types.hpp"
#include "output_file.hpp"
#include "printable.hpp"
#include "units.hpp"

namespace flightsim::cli {

CLI::Option* AddUnitsOption(CLI::App* cmd) {
  return cmd
      ->add_option_function<std::string>(
          "--units",
          [](const std::string& units) {
            SetTableUnits(units == "imperial" ? UnitSystem::kImperial : UnitSystem::kSi);
          },
          "Units of the tables: si (default) or imperial (ft, ft/s, kt, lbf, slug, slug ft^2; JSON "
          "and CSV stay SI)")
      ->check(CLI::IsMember({"si", "imperial"}));
}

void AddCommonOptions(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("aircraft", o.aircraft_path, "Aircraft file (YAML, or a JSBSim model's XML)")
      ->required();
  cmd->add_option("--altitude", o.altitude, "ISA altitude, m (drops the file's density override)");
  auto* speed = cmd->add_option("--speed", o.speed, "True airspeed, m/s");
  auto* mach = cmd->add_option("--mach", o.mach, "Mach number (instead of --speed)");
  auto* eas = cmd->add_option("--eas", o.eas, "Equivalent airspeed, m/s (instead of --speed)");
  auto* cas = cmd->add_option("--cas", o.cas,
                              "Calibrated airspeed, m/s (ISA, compressible; instead of --speed)");
  speed->excludes(mach)->excludes(eas)->excludes(cas);
  mach->excludes(eas)->excludes(cas);
  eas->excludes(cas);
  cmd->add_option("--gamma", o.gamma_deg, "Flight path angle, deg (climb positive)");
  cmd->add_flag("--json", o.json, "One JSON document on stdout");
}

LoadedAircraft LoadAircraftFile(const std::string& path) {
  LoadedAircraft loaded = LoadAircraft(path);
  RegisterInputs(loaded.aircraft.files_read);
  return loaded;
}

daveml::Model LoadModelFile(const std::string& path) {
  daveml::Model model = daveml::LoadModel(path);
  RegisterInput(path);
  return model;
}

LoopSpec LoadLoopSpecFile(const std::string& path) {
  LoopSpec spec = LoadLoopSpec(path);
  RegisterInputs(spec.files_read);
  return spec;
}

InputHistory LoadInputHistoryFile(const std::string& path) {
  InputHistory history = LoadInputHistory(path);
  RegisterInput(path);
  return history;
}

std::vector<LoadsState> LoadLoadsStatesFile(const std::string& path) {
  std::vector<LoadsState> states = LoadLoadsStates(path);
  RegisterInput(path);
  return states;
}

Case LoadCase(const CommonOptions& o) {
  LoadedAircraft loaded = LoadAircraftFile(o.aircraft_path);
  Case c{std::move(loaded.aircraft), {}, {}};
  // A JSBSim model read directly holds no flight condition (a YAML file naming one has its
  // own): the flags give it.
  if (c.aircraft.aerodynamics && c.aircraft.aerodynamics->jsbsim && !c.aircraft.condition.speed &&
      !c.aircraft.condition.mach && (!o.altitude || !(o.speed || o.mach || o.eas || o.cas)))
    throw InputError(o.aircraft_path +
                     ": a JSBSim aircraft file has no flight condition: give --altitude and a "
                     "speed (--speed, --mach, --eas or --cas)");
  for (const std::string& w : loaded.warnings) std::cerr << "warning: " << Printable(w) << "\n";
  c.condition = StartCondition(c.aircraft);
  ApplyConditionFlags(o, c.condition);
  c.given = {o.altitude.has_value(), o.speed || o.eas || o.cas, o.mach.has_value(),
             o.gamma_deg.has_value()};
  return c;
}

void ApplyConditionFlags(const CommonOptions& o, Condition& condition) {
  if (o.altitude) {
    condition.altitude = *o.altitude;
    condition.density.reset();
  }
  if (o.speed) {
    condition.speed = *o.speed;
    condition.mach.reset();
  }
  if (o.mach) {
    condition.mach = *o.mach;
    condition.speed.reset();
  }
  for (const auto& [flag, value] : {std::pair{"--eas", o.eas}, std::pair{"--cas", o.cas}}) {
    if (!value) continue;
    if (!std::isfinite(*value) || *value <= 0)
      throw InputError(std::string(flag) + " must be > 0 m/s, got " + FormatNumber(*value));
    if (!std::isfinite(condition.altitude) || condition.altitude < 0 ||
        condition.altitude > kIsaCeiling)
      continue;  // ResolveCondition refuses the altitude
    const AtmosphereState<double> atm = Isa(condition.altitude);
    const bool equivalent = std::string_view(flag) == "--eas";
    const double rho = condition.density.value_or(atm.density);
    condition.speed = equivalent ? TrueAirspeedFromEquivalent(*value, rho)
                                 : TrueAirspeedFromCalibrated(*value, atm);
    condition.mach.reset();
  }
  if (o.gamma_deg) condition.gamma = *o.gamma_deg * kDegToRad;
}

void AddTrimOptions(CLI::App* cmd, TrimOptions& o, bool loading) {
  auto* turn = cmd->add_option("--turn-rate", o.turn_rate_deg,
                               "Coordinated level turn (beta = 0) at this rate, deg/s");
  auto* bank =
      cmd->add_option("--bank", o.bank_deg, "Coordinated turn (beta = 0) at this bank, deg");
  auto* slip = cmd->add_option("--sideslip", o.sideslip_deg, "Steady-heading sideslip, deg");
  auto* pull =
      cmd->add_option("--load-factor", o.load_factor, "Symmetric pull-up at this load factor");
  turn->excludes(bank)->excludes(slip)->excludes(pull);
  bank->excludes(slip)->excludes(pull);
  slip->excludes(pull);
  cmd->add_flag("--glide", o.glide,
                "Glide: the flight-path angle solved, the throttle fixed (0, or --throttle)");
  cmd->add_option("--throttle", o.throttle,
                  "Glide at this fixed throttle (0..1), the flight-path angle solved");
  if (loading) AddLoadingOptions(cmd, o.loading);
}

Case LoadCase(const CommonOptions& options, const TrimOptions& trim) {
  Case c = LoadCase(options);
  const Loading loading = LoadingOf(trim.loading);
  c.aircraft = InFlagTerms([&] { return AircraftAtLoading(c.aircraft, loading); });
  return c;
}

TrimRequest MakeTrimRequest(const Case& c, const TrimOptions& o) {
  TrimRequest r;
  r.condition = c.condition;
  r.given = c.given;
  if (o.turn_rate_deg) r.turn_rate = *o.turn_rate_deg * kDegToRad;
  if (o.bank_deg) r.bank = *o.bank_deg * kDegToRad;
  if (o.sideslip_deg) r.sideslip = *o.sideslip_deg * kDegToRad;
  r.load_factor = o.load_factor;
  r.glide = o.glide;
  r.throttle = o.throttle;
  return r;
}

OperatingPoint OperatingPointOf(const Case& c, const TrimOptions& trim) {
  return InFlagTerms([&] { return TrimAt(c.aircraft, MakeTrimRequest(c, trim)); });
}

void WriteConditionJson(JsonWriter& json, const FlightCondition& fc) {
  json.BeginObject()
      .Field("altitude", fc.altitude)
      .Field("speed", fc.speed)
      .Field("mach", fc.mach)
      .Field("density", fc.density)
      .Field("gamma", fc.gamma)
      .EndObject();
}

void WriteTrimJson(JsonWriter& json, const TrimResult& t) {
  json.BeginObject()
      .Field("alpha", t.alpha)
      .Field("beta", t.beta)
      .Field("theta", t.theta)
      .Field("phi", t.phi)
      .Field("elevator", t.elevator)
      .Field("aileron", t.aileron)
      .Field("rudder", t.rudder)
      .Field("throttle", t.throttle)
      .Field("thrust", t.thrust)
      .Field("residual", t.residual)
      .Field("turn_rate", t.turn_rate)
      .Field("load_factor", t.load_factor)
      .EndObject();
}

void BeginCaseJson(JsonWriter& json, const std::string& aircraft_name,
                   const FlightCondition& condition, const std::optional<TrimResult>& trim) {
  json.BeginObject().Field("aircraft", aircraft_name).Key("condition");
  WriteConditionJson(json, condition);
  json.Key("trim");
  if (trim)
    WriteTrimJson(json, *trim);
  else
    json.Null();
}

std::string ConditionText(const FlightCondition& fc) {
  return "condition  altitude " + TableValue(fc.altitude, "m", 1) + ", speed " +
         TableValue(fc.speed, "m/s", 2) + fmt::format(", Mach {:.4f}, density ", fc.mach) +
         TableValue(fc.density, "kg/m^3", 5) +
         fmt::format(", gamma {:.2f} deg\n", fc.gamma / kDegToRad);
}

namespace {
double Display(double v) { return std::abs(v) < 5e-9 ? 0.0 : v; }
double deg(double rad) { return Display(rad / kDegToRad); }
}  // namespace

std::string TrimText(const TrimResult& t) {
  static const char* kKinds[] = {"straight flight", "coordinated turn (beta = 0)",
                                 "steady-heading sideslip", "symmetric pull-up"};
  // Degrees for display; values that round to zero print as 0, not -0.
  std::string s =
      fmt::format("trim       {}{}\n", kKinds[static_cast<int>(t.kind)],
                  t.glide ? ", gliding (flight-path angle solved, throttle fixed)" : "");
  s += fmt::format("  alpha        {:10.4f} deg\n", deg(t.alpha));
  s += fmt::format("  beta         {:10.4f} deg\n", deg(t.beta));
  s += fmt::format("  theta        {:10.4f} deg\n", deg(t.theta));
  s += fmt::format("  phi          {:10.4f} deg\n", deg(t.phi));
  s += fmt::format("  elevator     {:10.4f} deg\n", deg(t.elevator));
  s += fmt::format("  aileron      {:10.4f} deg\n", deg(t.aileron));
  s += fmt::format("  rudder       {:10.4f} deg\n", deg(t.rudder));
  s += fmt::format("  throttle     {:10.4f}\n", Display(t.throttle));
  s += "  thrust       " + TableValue(t.thrust, "N", 1, 10) + "\n";
  s += fmt::format("  turn rate    {:10.4f} deg/s\n", deg(t.turn_rate));
  s += fmt::format("  load factor  {:10.4f}\n", t.load_factor);
  if (t.glide && t.condition.gamma < 0)  // L/D of a power-off glide; with thrust, distance/height
    s += fmt::format("  glide ratio  {:10.4f} (-1/tan gamma)\n", -1 / std::tan(t.condition.gamma));
  s += fmt::format("  residual     {:10.2e} (largest body acceleration, m/s^2 or rad/s^2)\n",
                   t.residual);
  return s;
}

}  // namespace flightsim::cli
