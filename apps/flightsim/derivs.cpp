// flightsim derivs: nondimensional (notes Table 3.2) and dimensional (Tables 3.3, 3.4; eqs.
// 3.17, 3.19) stability and control derivatives, stability axes: computed at trim for a
// build-up aircraft, or those of a stability-derivative file.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "derivs_configuration.hpp"
#include "flightsim/analysis.hpp"
#include "round_off.hpp"
#include "units.hpp"

namespace flightsim::cli {

void AddDerivsCommand(CLI::App& app) {
  struct Options {
    CommonOptions common;
    TrimOptions trim;
    bool from_configuration = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "derivs", "Stability and control derivatives at trim (nondimensional and dimensional)");
  AddCommonOptions(cmd, opts->common);
  AddTrimOptions(cmd, opts->trim);
  AddUnitsOption(cmd);
  cmd->add_flag("--from-configuration", opts->from_configuration,
                "The estimates of the file's `configuration` block (notes ch. 4) instead");
  cmd->callback([opts] {
    const Case c = LoadCase(opts->common, opts->trim);
    if (opts->from_configuration) {
      std::cout << DerivsFromConfigurationText(c, opts->common.json);
      return;
    }
    const OperatingPoint tc = OperatingPointOf(c, opts->trim);
    const StabilityDerivativeSet set = DerivativesAt(c.aircraft, tc);
    const std::vector<DerivativeRow> rows = DerivativeRows(set);
    const ReferenceFlight& ref = set.reference;
    if (opts->common.json) {
      JsonWriter json;
      BeginCaseJson(json, c.aircraft.name, tc.condition, tc.trim);
      json.Key("reference")
          .BeginObject()
          .Field("u0", ref.u0)
          .Field("theta0", ref.theta0)
          .Field("density", ref.rho)
          .Field("Cw0", ref.Cw0)
          .EndObject();
      json.Key("nondimensional")
          .BeginObject()
          .Field("CL0", set.nondimensional.CL0)
          .Field("CD0", set.nondimensional.CD0);
      for (const DerivativeRow& r : rows) json.Field(r.nondimensional, r.nondimensional_value);
      json.EndObject().Key("dimensional").BeginObject();
      for (const DerivativeRow& r : rows) json.Field(r.dimensional, r.dimensional_value);
      json.EndObject().EndObject();
      std::cout << json.str() << "\n";
      return;
    }
    std::string out = c.aircraft.name + "\n" + ConditionText(tc.condition);
    out += tc.trim ? TrimText(*tc.trim) : "derivatives  from the file (no trim)\n";
    out += "reference  stability axes, u0 " + TableValue(ref.u0, "m/s", 2) +
           fmt::format(", theta0 {:.4f} deg, density ",
                       std::abs(ref.theta0) < 5e-11 ? 0.0 : ref.theta0 / kDegToRad) +
           TableValue(ref.rho, "kg/m^3", 5) +
           fmt::format(", Cw0 {:.5f}, CL0 {:.5f}, CD0 {:.5f}\n", ref.Cw0, set.nondimensional.CL0,
                       set.nondimensional.CD0);
    // Round-off prints as 0: a nondimensional derivative below 1e-12 of its group's largest, a
    // dimensional one below 1e-12 of its group's largest in the same unit.
    auto scale = [&rows](const DerivativeRow& of, bool dimensional) {
      double largest = 0;
      for (const DerivativeRow& r : rows)
        if (r.group == of.group && (!dimensional || r.unit == of.unit))
          largest = std::max(largest,
                             std::abs(dimensional ? r.dimensional_value : r.nondimensional_value));
      return largest;
    };
    std::string group;
    for (const DerivativeRow& r : rows) {
      if (r.group != group) {
        group = r.group;
        out += fmt::format("\n{:<14} {:>13}   {:<7} {:>14}\n", group, "nondim.", "", "dimensional");
      }
      const Shown dimensional =
          InTableUnits(WithoutRoundOff(r.dimensional_value, scale(r, true)), r.unit);
      out += fmt::format("  {:<12} {:>13.6g}   {:<7} {:>14.6g} {}\n", r.nondimensional,
                         WithoutRoundOff(r.nondimensional_value, scale(r, false)), r.dimensional,
                         dimensional.value, dimensional.unit);
    }
    std::cout << out;
  });
}

}  // namespace flightsim::cli
