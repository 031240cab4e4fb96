// flightsim tf: the transfer function of one control to one signal (notes eqs. 6.14, 7.3):
// polynomials, poles, zeros, gains, the partial fractions (eqs. 6.9-6.12), the step figures
// and a pole-zero map.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/linear_response.hpp"
#include "flightsim/transfer.hpp"
#include "linear_block.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"

namespace flightsim::cli {
namespace {

using Complex = std::complex<double>;

std::string PolynomialText(const std::vector<double>& c) {
  std::string s;
  const int degree = static_cast<int>(c.size()) - 1;
  for (int k = 0; k <= degree; ++k) {
    const double v = c[k];
    if (v == 0.0 && degree > 0) continue;
    const int power = degree - k;
    const std::string mag = fmt::format("{:.6g}", std::abs(v));
    s += s.empty() ? (v < 0 ? "-" : "") : (v < 0 ? " - " : " + ");
    if (power == 0) {
      s += mag;
    } else {
      s += (mag == "1" ? "s" : mag + " s") + (power > 1 ? fmt::format("^{}", power) : "");
    }
  }
  return s.empty() ? "0" : s;
}

std::string ComplexText(Complex z) {
  if (z.imag() == 0.0) return fmt::format("{:.6g}", z.real());
  return fmt::format("{:.6g} {} {:.6g}i", z.real(), z.imag() < 0 ? "-" : "+", std::abs(z.imag()));
}

// omega_n and zeta of a root, as engineers quote a pole or zero pair.
std::string RootText(Complex z) {
  const double wn = std::abs(z);
  if (z.imag() == 0.0 || wn == 0.0) return ComplexText(z);
  return fmt::format("{:<28} omega_n {:.6g} rad/s, zeta {:.4g}", ComplexText(z), wn,
                     -z.real() / wn);
}

void WriteComplexJson(JsonWriter& json, Complex z) {
  json.BeginObject().Field("re", z.real()).Field("im", z.imag()).EndObject();
}

// `tf` with its output multiplied by `factor` (the table units': BlockInTableUnits): the
// numerator and the gains scaled, the poles and zeros the same.
TransferFunction Scaled(TransferFunction tf, double factor) {
  for (double& c : tf.numerator) c *= factor;
  tf.gain *= factor;
  if (tf.dc_gain) *tf.dc_gain *= factor;
  return tf;
}

// The table of `block`, lc's block in the table units (BlockInTableUnits), and its `tf`.
std::string Text(const LinearCase& lc, const StateSpace& block, const TransferFunction& tf,
                 bool residues) {
  std::string s = lc.c.aircraft.name + "\n" + lc.reference_text;
  s += "transfer function " + BlockText(block) + "\n";
  s += fmt::format("  numerator    {}\n", PolynomialText(tf.numerator));
  s += fmt::format("  denominator  {}\n", PolynomialText(tf.denominator));
  s += fmt::format("  gain         {:.6g} (leading coefficients, relative degree {})\n", tf.gain,
                   tf.relative_degree);
  s += tf.dc_gain ? fmt::format("  DC gain      {:.6g}\n", *tf.dc_gain)
                  : "  DC gain      infinite (pole at s = 0)\n";
  s += "  poles (1/s)\n";
  for (Complex p : tf.poles) s += "    " + RootText(p) + "\n";
  s += "  zeros (1/s)\n";
  if (tf.zeros.empty()) s += "    none (finite)\n";
  for (Complex z : tf.zeros) s += "    " + RootText(z) + "\n";
  if (residues) {
    const PartialFractions pf = PartialFractionExpansion(tf);
    s += "  partial fractions  G(s) = direct + sum c / (s - p)^k\n";
    if (pf.direct != 0.0) s += fmt::format("    direct {:.6g}\n", pf.direct);
    for (const PartialFractionTerm& t : pf.terms)
      s += fmt::format("    p {:<30} k {}  c {}\n", ComplexText(t.pole), t.power,
                       ComplexText(t.coefficient));
  }
  bool stable = !tf.poles.empty();
  for (Complex p : tf.poles) stable = stable && p.real() < 0;
  if (stable && tf.dc_gain && *tf.dc_gain != 0.0) {
    const StepGrid grid = StepGridFor(tf.poles);
    const StepFigures f =
        ComputeStepFigures(StepResponse(block, grid.duration, grid.dt), *tf.dc_gain);
    auto opt = [](const std::optional<double>& v, const char* unit) {
      return v ? fmt::format("{:.4g} {}", *v, unit) : std::string("none");
    };
    s += "  unit step (linear, exact)\n";
    s += fmt::format("    final value     {:.6g} (= DC gain, eq. 6.6)\n", f.final_value);
    s += fmt::format("    rise time       {} (10-90%)\n", opt(f.rise_time, "s"));
    s += fmt::format("    settling time   {} (2% band)\n", opt(f.settling_time, "s"));
    s += fmt::format("    overshoot       {}\n", opt(f.overshoot_percent, "%"));
    s += fmt::format("    peak            {:.6g} at {:.4g} s\n", f.peak, f.peak_time);
  } else {
    s += "  unit step: no figures (the response does not settle to a nonzero value)\n";
  }
  return s;
}

void WriteJson(const LinearCase& lc, const TransferFunction& tf, bool residues) {
  JsonWriter json;
  json.BeginObject().Field("input", lc.block.input).Field("output", lc.block.output);
  json.Key("numerator").BeginArray();
  for (double c : tf.numerator) json.Value(c);
  json.EndArray().Key("denominator").BeginArray();
  for (double c : tf.denominator) json.Value(c);
  json.EndArray().Key("poles").BeginArray();
  for (Complex p : tf.poles) WriteComplexJson(json, p);
  json.EndArray().Key("zeros").BeginArray();
  for (Complex z : tf.zeros) WriteComplexJson(json, z);
  json.EndArray().Field("gain", tf.gain).Field("dc_gain", tf.dc_gain);
  if (residues) {
    const PartialFractions pf = PartialFractionExpansion(tf);
    json.Field("direct", pf.direct).Key("residues").BeginArray();
    for (const PartialFractionTerm& t : pf.terms) {
      json.BeginObject().Key("pole");
      WriteComplexJson(json, t.pole);
      json.Field("power", t.power).Key("coefficient");
      WriteComplexJson(json, t.coefficient);
      json.EndObject();
    }
    json.EndArray();
  }
  json.EndObject();
  std::cout << json.str() << "\n";
}

void DrawPoleZeroMap(const LinearCase& lc, const TransferFunction& tf, const std::string& path) {
  PlotSeries poles{"poles", {}, {}, false, 2}, zeros{"zeros", {}, {}, false, 6};
  for (Complex p : tf.poles) poles.x.push_back(p.real()), poles.y.push_back(p.imag());
  for (Complex z : tf.zeros) zeros.x.push_back(z.real()), zeros.y.push_back(z.imag());
  PlotPanel panel{
      "pole-zero map (1/s)", "real part (1/s)", "imaginary part (rad/s)", false, {poles}};
  FrameComplexPlane(panel, tf.poles, tf.zeros);
  PinFarPoints(panel, zeros, "zero");
  if (!zeros.x.empty()) panel.series.push_back(zeros);
  const Plot plot{lc.c.aircraft.name + ": " + BlockText(BlockInTableUnits(lc.block)),
                  {panel},
                  1,
                  PlotConditionText(lc.condition.altitude, lc.condition.speed, lc.condition.mach)};
  DrawPlot(plot, path);
}

}  // namespace

void AddTfCommand(CLI::App& app) {
  struct Options {
    CommonOptions common;
    TrimOptions trim;
    BlockOptions block;
    bool residues = false;
    std::string plot;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("tf",
                                     "Transfer function of --input to --output: numerator, "
                                     "denominator, poles, zeros, gains, step figures");
  AddCommonOptions(cmd, opts->common);
  AddTrimOptions(cmd, opts->trim);
  AddBlockOptions(cmd, opts->block);
  AddUnitsOption(cmd);
  cmd->add_flag("--residues", opts->residues, "Also the partial-fraction expansion (residues)");
  cmd->add_option("--plot", opts->plot, "Pole-zero map: FILE.svg, FILE.png or - (terminal)");
  cmd->callback([opts] {
    RequireJsonAloneOnStdout(opts->common, opts->plot);
    const LinearCase lc = LoadLinearCase(opts->common, opts->trim, opts->block);
    const TransferFunction tf = ComputeTransferFunction(lc.block);
    if (!opts->plot.empty()) DrawPoleZeroMap(lc, tf, opts->plot);
    if (opts->common.json) {
      WriteJson(lc, tf, opts->residues);
    } else {
      const StateSpace shown = BlockInTableUnits(lc.block);
      std::cout << Text(lc, shown, Scaled(tf, SignalInTableUnits(1.0, lc.block.output).value),
                        opts->residues);
    }
  });
}

}  // namespace flightsim::cli
