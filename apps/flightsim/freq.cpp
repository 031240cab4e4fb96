// flightsim freq: the frequency response (Bode) of one transfer function (notes eq. 6.24): a
// summary with the gain crossovers, resonances and bandwidth, the data as CSV or JSON, and the
// Bode plots.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/transfer.hpp"
#include "linear_block.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

// The frequency response of one block (in the table units: BlockInTableUnits), its table.
struct Response {
  StateSpace block;
  TransferFunction tf;
  HessenbergRealization h;
  BodeData bode;
  BodeFigures figures;
};

Response ResponseOf(const StateSpace& block, const std::vector<double>& grid) {
  Response r{block, ComputeTransferFunction(block), MakeHessenbergRealization(block), {}, {}};
  r.bode = Bode(r.h, r.tf, grid);
  r.figures = ComputeBodeFigures(r.h, r.tf, r.bode);
  return r;
}

std::string Text(const LinearCase& lc, const Response& r) {
  const TransferFunction& tf = r.tf;
  const BodeData& bode = r.bode;
  const BodeFigures& fig = r.figures;
  std::string s = lc.c.aircraft.name + "\n" + lc.reference_text;
  s += fmt::format("frequency response {}, {} points {:.4g}..{:.4g} rad/s\n", BlockText(r.block),
                   bode.frequency.size(), bode.frequency.front(), bode.frequency.back());
  s += tf.dc_gain ? fmt::format("  DC gain            {:.6g} ({:.2f} dB)\n", *tf.dc_gain,
                                20 * std::log10(std::abs(*tf.dc_gain)))
                  : "  DC gain            infinite (pole at s = 0)\n";
  s += "  gain crossovers    ";
  if (fig.gain_crossovers.empty()) s += "none in the grid";
  for (size_t k = 0; k < fig.gain_crossovers.size(); ++k)
    s += fmt::format("{}{:.6g}", k ? ", " : "", fig.gain_crossovers[k]);
  s += fig.gain_crossovers.empty() ? "\n" : " rad/s (|G| = 0 dB)\n";
  s += "  resonances         ";
  if (fig.resonances.empty()) s += "none in the grid\n";
  for (size_t k = 0; k < fig.resonances.size(); ++k)
    s += fmt::format("{}{:.6g} rad/s, peak {:.2f} dB\n", k ? "                     " : "",
                     fig.resonances[k].frequency, fig.resonances[k].magnitude_db);
  s += fig.bandwidth
           ? fmt::format("  bandwidth          {:.6g} rad/s (|G| 3 dB below DC)\n", *fig.bandwidth)
           : "  bandwidth          none (DC gain 0 or infinite, or no drop in the grid)\n";
  const size_t n = bode.frequency.size(), rows = std::min<size_t>(n, 11);
  s += rows == n ? fmt::format("  table              all {} points\n", n)
                 : fmt::format(
                       "  table              {} of the {} points, evenly spaced in log w "
                       "(--csv for all)\n",
                       rows, n);
  s += "  frequency rad/s   magnitude dB   phase deg\n";
  for (size_t r = 0; r < rows; ++r) {
    const size_t k = rows == 1 ? 0 : r * (n - 1) / (rows - 1);
    s += fmt::format("  {:>15.6g} {:>14.3f} {:>11.2f}\n", bode.frequency[k], bode.magnitude_db[k],
                     bode.phase_deg[k]);
  }
  return s;
}

std::string Csv(const BodeData& bode) {
  std::string s = "frequency,magnitude_db,phase_deg\n";
  for (size_t k = 0; k < bode.frequency.size(); ++k)
    s += fmt::format("{:.10g},{:.10g},{:.10g}\n", bode.frequency[k], bode.magnitude_db[k],
                     bode.phase_deg[k]);
  return s;
}

void WriteJson(const LinearCase& lc, const BodeData& bode, const BodeFigures& fig) {
  JsonWriter json;
  json.BeginObject().Field("input", lc.block.input).Field("output", lc.block.output);
  auto array = [&](const char* key, const std::vector<double>& v) {
    json.Key(key).BeginArray();
    for (double x : v) json.Value(x);
    json.EndArray();
  };
  array("frequency", bode.frequency);
  array("magnitude_db", bode.magnitude_db);
  array("phase_deg", bode.phase_deg);
  array("gain_crossovers", fig.gain_crossovers);
  json.Key("resonances").BeginArray();
  for (const Resonance& r : fig.resonances)
    json.BeginObject()
        .Field("frequency", r.frequency)
        .Field("magnitude_db", r.magnitude_db)
        .EndObject();
  json.EndArray().Field("bandwidth", fig.bandwidth).EndObject();
  std::cout << json.str() << "\n";
}

void DrawBode(const LinearCase& lc, const StateSpace& block, const BodeData& bode,
              const StabilityMargins& margins, const std::string& path) {
  PlotPanel magnitude{"magnitude |G(iω)| (dB)",
                      "ω (rad/s)",
                      "|G(iω)| (dB)",
                      true,
                      {{"|G(iω)|", bode.frequency, bode.magnitude_db}}};
  PlotPanel phase{"phase arg G(iω) (deg)",
                  "ω (rad/s)",
                  "arg G(iω) (deg)",
                  true,
                  {{"arg G(iω)", bode.frequency, bode.phase_deg}}};
  phase.y_tic = PhaseTicStep(bode.phase_deg);
  MarkBodeMargins(bode, margins, magnitude, phase);
  const Plot plot{lc.c.aircraft.name + ": Bode, " + BlockText(block),
                  {magnitude, phase},
                  1,
                  PlotConditionText(lc.condition.altitude, lc.condition.speed, lc.condition.mach)};
  DrawPlot(plot, path);
}

}  // namespace

void AddFreqCommand(CLI::App& app) {
  struct Options {
    CommonOptions common;
    TrimOptions trim;
    BlockOptions block;
    double w_min = 1e-3, w_max = 1e2;
    int points = 200;
    std::string csv, plot;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "freq",
      "Frequency response (Bode) of --input to --output: crossovers, resonances, bandwidth");
  AddCommonOptions(cmd, opts->common);
  AddTrimOptions(cmd, opts->trim);
  AddBlockOptions(cmd, opts->block);
  AddUnitsOption(cmd);
  cmd->add_option("--wmin", opts->w_min, "Lowest frequency, rad/s")->capture_default_str();
  cmd->add_option("--wmax", opts->w_max, "Highest frequency, rad/s")->capture_default_str();
  cmd->add_option("--points", opts->points, "Frequencies, evenly spaced in log w")
      ->capture_default_str();
  cmd->add_option("--csv", opts->csv, "Write frequency,magnitude_db,phase_deg to FILE (- stdout)");
  cmd->add_option("--plot", opts->plot, "Bode plots: FILE.svg, FILE.png or - (terminal)");
  cmd->callback([opts] {
    RequireJsonAloneOnStdout(opts->common, opts->plot);
    if (opts->common.json && opts->csv == "-")
      throw InputError("--csv -: writes on stdout, which --json needs alone; give --csv FILE");
    const std::vector<double> grid = LogSpace(opts->w_min, opts->w_max, opts->points);
    const LinearCase lc = LoadLinearCase(opts->common, opts->trim, opts->block);
    // The CSV and JSON in SI; the table and the plot in the table units (--units).
    const Response si = ResponseOf(lc.block, grid);
    const StateSpace shown_block = BlockInTableUnits(lc.block);
    const Response shown = TableUnits() == UnitSystem::kSi ? si : ResponseOf(shown_block, grid);
    if (!opts->csv.empty()) WriteFileAtomically(opts->csv, Csv(si.bode));
    if (!opts->plot.empty())
      DrawBode(lc, shown.block,
               Bode(shown.h, shown.tf, PlotFrequencies(opts->w_min, opts->w_max, opts->points)),
               ComputeMargins(shown.h, shown.tf), opts->plot);
    if (opts->common.json)
      WriteJson(lc, si.bode, si.figures);
    else if (opts->csv != "-")
      std::cout << Text(lc, shown);
  });
}

}  // namespace flightsim::cli
