// flightsim modes: trim (or the analytic model of a derivative file), linearize, eigen-analysis,
// named modes with their figures, approximations, handling qualities, and the free response to
// an initial perturbation (--perturb).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"
#include "linear_block.hpp"
#include "modes_report.hpp"
#include "number_flags.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "plot_free_response.hpp"
#include "units.hpp"

namespace flightsim::cli {

namespace {

// --perturb names: block (0 longitudinal, 1 lateral), state index, and the factor from the
// command-line unit (m/s, deg, deg/s) to the model's state.
struct PerturbTarget {
  int block, index;
  bool angle;        // degrees -> rad
  bool speed_scale;  // an angle of the air velocity: times V (alpha -> w, beta -> v)
  bool rate;         // an angular rate, deg/s
};
const std::map<std::string, PerturbTarget>& PerturbTargets() {
  static const std::map<std::string, PerturbTarget> k = {
      {"u", {0, 0, false, false, false}},  {"alpha", {0, 1, true, true, false}},
      {"q", {0, 2, true, false, true}},    {"theta", {0, 3, true, false, false}},
      {"beta", {1, 0, true, true, false}}, {"p", {1, 1, true, false, true}},
      {"r", {1, 2, true, false, true}},    {"phi", {1, 3, true, false, false}},
      {"psi", {1, 4, true, false, false}}};
  return k;
}

struct Perturbation {
  Eigen::Vector4d longitudinal = Eigen::Vector4d::Zero();
  Eigen::Matrix<double, 5, 1> lateral = Eigen::Matrix<double, 5, 1>::Zero();
  std::vector<std::pair<std::string, double>> given;  // as typed, for the output
};

Perturbation ParsePerturbations(const std::vector<std::string>& items, const ReferenceFlight& r) {
  Perturbation p;
  for (const std::string& list : items) {
    if (list.empty() || list.back() == ',')
      throw InputError("--perturb: '" + list +
                       "' must be NAME=NUMBER[,NAME=NUMBER...], e.g. alpha=2");
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
      const size_t eq = item.find('=');
      const std::string name = item.substr(0, eq);
      const auto it = PerturbTargets().find(name);
      if (it == PerturbTargets().end())
        throw InputError(
            "--perturb: unknown state '" + name +
            "'; allowed: u (m/s), alpha, theta, beta, phi, psi (deg), q, p, r (deg/s)");
      const Decimal number =
          eq == std::string::npos ? Decimal{} : ReadDecimal(std::string_view(item).substr(eq + 1));
      if (number.fit == DecimalFit::kNotDecimal)
        throw InputError("--perturb: '" + item + "' must be NAME=NUMBER, e.g. alpha=2");
      if (number.fit != DecimalFit::kFits)
        throw InputError("--perturb: the value of '" + item + "' " + DecimalFitText(number.fit));
      const double value = number.value;
      for (const auto& g : p.given)
        if (g.first == name) throw InputError("--perturb: '" + name + "' given twice");
      const PerturbTarget& t = it->second;
      // A small perturbation: angles within 90 deg, rates within 360 deg/s, u within u0.
      const std::string unit = !t.angle ? "m/s" : t.rate ? "deg/s" : "deg";
      const double limit = !t.angle ? r.u0 : t.rate ? 360.0 : 90.0;
      if (!(std::abs(value) <= limit))
        throw InputError("--perturb: " + name + "=" + FormatNumber(value) + " must be within +-" +
                         FormatNumber(limit) + " " + unit +
                         (t.angle ? "" : " (the reference speed)"));
      // Linear: alpha ~ w cos(alpha0)/V in body axes, w/V in stability axes; beta ~ v/V.
      double x = value * (t.angle ? kDegToRad : 1.0);
      if (t.speed_scale) x *= r.u0 / (t.block == 0 ? std::cos(r.alpha0) : 1.0);
      (t.block == 0 ? p.longitudinal[t.index] : p.lateral[t.index]) += x;
      p.given.emplace_back(name, value);
    }
  }
  return p;
}

std::string ResponseCsv(const FreeResponse& r) {
  std::string s = "t,u,w,q,theta,v,p,r,phi,psi\n";
  for (size_t i = 0; i < r.t.size(); ++i) {
    s += fmt::format("{:.6g}", r.t[i]);
    for (int k = 0; k < 4; ++k) s += fmt::format(",{:.9g}", r.longitudinal[i][k]);
    for (int k = 0; k < 5; ++k) s += fmt::format(",{:.9g}", r.lateral[i][k]);
    s += "\n";
  }
  return s;
}

std::string ResponseText(const FreeResponse& r) {
  const std::string speed = InTableUnits(0, "m/s").unit;  // u, w, v
  std::string s = fmt::format(
      "\nfree response (modal superposition, perturbations from trim)\n"
      "       t s {:>8} {:>8}  q deg/s  theta deg {:>8}  p deg/s  r deg/s  phi deg  psi deg\n",
      "u " + speed, "w " + speed, "v " + speed);
  auto v = [](double si) { return InTableUnits(si, "m/s").value; };
  const double d = 1.0 / kDegToRad;
  for (size_t i = 0; i < r.t.size(); ++i) {
    const Eigen::Vector4d& lo = r.longitudinal[i];
    const Eigen::Matrix<double, 5, 1>& la = r.lateral[i];
    s += fmt::format(
        "{:9.2f} {:8.4f} {:8.4f} {:8.4f} {:10.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f}\n",
        r.t[i], v(lo[0]), v(lo[1]), lo[2] * d, lo[3] * d, v(la[0]), la[1] * d, la[2] * d, la[3] * d,
        la[4] * d);
  }
  return s;
}

}  // namespace

void AddModesCommand(CLI::App& app) {
  struct Options {
    CommonOptions common;
    TrimOptions trim;
    std::string axes = "stability";
    std::optional<std::string> aircraft_class, category;
    std::vector<std::string> perturb;
    double duration = 60.0, rate = 10.0;
    std::optional<std::string> csv;
    std::string plot;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "modes",
      "Trim, linearize, eigen-analysis: named modes, figures, approximations, handling qualities");
  AddCommonOptions(cmd, o->common);
  AddTrimOptions(cmd, o->trim);
  AddUnitsOption(cmd);
  cmd->add_option("--axes", o->axes, "Axes of the perturbation variables: stability or body")
      ->check(CLI::IsMember({"stability", "body"}));
  cmd->add_option("--class", o->aircraft_class,
                  "MIL-F-8785C class I, II, III or IV (default: the file's)")
      ->check(CLI::IsMember({"I", "II", "III", "IV"}));
  cmd->add_option("--category", o->category,
                  "MIL-F-8785C flight-phase category A, B or C (default: the file's)")
      ->check(CLI::IsMember({"A", "B", "C"}));
  cmd->add_option("--perturb", o->perturb,
                  "Free response to NAME=VALUE[,...]: u (m/s), alpha, theta, beta, phi, psi (deg), "
                  "q, p, r (deg/s)");
  CLI::Option* duration =
      cmd->add_option("--duration", o->duration, "Free-response duration, s (with --perturb)")
          ->check(Positive());
  CLI::Option* rate =
      cmd->add_option("--rate", o->rate, "Free-response output rate, Hz (with --perturb)")
          ->check(Positive());
  cmd->add_option("--csv", o->csv, "Write the free response as CSV to FILE ('-': stdout)");
  cmd->add_option("--plot", o->plot,
                  "Draw the free response: FILE.svg, FILE.png or - (terminal); needs --perturb");
  cmd->callback([o, duration, rate] {
    if (o->csv && o->perturb.empty())
      throw InputError("--csv: needs --perturb (it writes the free response)");
    if (!o->plot.empty() && o->perturb.empty())
      throw InputError("--plot: needs --perturb (it draws the free response)");
    for (const CLI::Option* free_response : {duration, rate})
      if (free_response->count() > 0 && o->perturb.empty())
        throw InputError(free_response->get_name() +
                         ": needs --perturb (it sets the free response; without it it would "
                         "have no effect)");
    RequireJsonAloneOnStdout(o->common, o->plot);
    if (o->csv && *o->csv == "-" && o->plot == "-")
      throw InputError("--csv - and --plot - both write on stdout: choose one");
    const Case c = LoadCase(o->common, o->trim);
    const ModesAnalysis a = AnalyzeModes(c.aircraft, OperatingPointOf(c, o->trim),
                                         o->axes == "body" ? Axes::kBody : Axes::kStability);
    // Handling qualities where a class and a category are known.
    std::optional<FlyingQualities> fq = c.aircraft.flying_qualities;
    if (o->aircraft_class || o->category) {
      if (!fq && !(o->aircraft_class && o->category))
        throw InputError("--class/--category: the file has no flying_qualities; give both");
      if (!fq) fq = FlyingQualities{};
      if (o->aircraft_class)
        fq->aircraft_class = *o->aircraft_class == "I"     ? 1
                             : *o->aircraft_class == "II"  ? 2
                             : *o->aircraft_class == "III" ? 3
                                                           : 4;
      if (o->category) fq->category = (*o->category)[0];
    }
    std::vector<Verdict> verdicts;
    if (fq) verdicts = HandlingQualities(a.modes, *fq, a.n_alpha);
    std::optional<FreeResponse> response;
    if (!o->perturb.empty()) {
      const Perturbation p = ParsePerturbations(o->perturb, a.linear.reference);
      response = ModalFreeResponse(a.modes, p.longitudinal, p.lateral, o->duration, o->rate);
      if (o->csv) WriteFileAtomically(*o->csv, ResponseCsv(*response));
      if (!o->plot.empty()) {
        std::string title = c.aircraft.name + ": free response to";
        const char* separator = " ";
        for (const auto& [name, value] : p.given) {
          const PerturbTarget& t = PerturbTargets().at(name);
          title += fmt::format("{}{} = {:g} {}", separator, name, value,
                               !t.angle ? "m/s"
                               : t.rate ? "deg/s"
                                        : "deg");
          separator = ", ";
        }
        DrawPlot(FreeResponsePlot(
                     title + " (modal superposition)",
                     PlotConditionText(a.condition.altitude, a.condition.speed, a.condition.mach),
                     *response, !p.longitudinal.isZero(0), !p.lateral.isZero(0), o->axes),
                 o->plot);
      }
      if ((o->csv && *o->csv == "-") || o->plot == "-") return;
    }
    if (o->common.json) {
      JsonWriter json;
      BeginCaseJson(json, c.aircraft.name, a.condition, a.trim);
      WriteModesJson(json, a);
      if (fq) {
        json.Key("handling_qualities");
        WriteHandlingQualitiesJson(json, *fq, verdicts);
      }
      if (response && !o->csv) {
        json.Key("free_response").BeginObject().Key("t").BeginArray();
        for (double t : response->t) json.Value(t);
        json.EndArray();
        for (int k = 0; k < 9; ++k) {
          json.Key(k < 4 ? kLongitudinalStates[k] : kLateralStates[k - 4]).BeginArray();
          for (size_t i = 0; i < response->t.size(); ++i)
            json.Value(k < 4 ? response->longitudinal[i][k] : response->lateral[i][k - 4]);
          json.EndArray();
        }
        json.EndObject();
      }
      json.EndObject();
      std::cout << json.str() << "\n";
      return;
    }
    std::string s = c.aircraft.name + "\n" + ConditionText(a.condition) + ModesText(a);
    if (fq) s += HandlingQualitiesText(*fq, verdicts);
    if (response && !o->csv) s += ResponseText(*response);
    std::cout << s;
  });
}

}  // namespace flightsim::cli
