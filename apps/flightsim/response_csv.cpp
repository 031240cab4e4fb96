// The CSV of a time response: the interface's columns, the linear run's and the output signals.
#include "flightsim/digits.hpp"
#include "flightsim/response_signals.hpp"
#include "response_report.hpp"

namespace flightsim::cli {

std::string RunsCsv(const Runs& runs, const std::vector<CsvColumn>& outputs) {
  std::vector<CsvColumn> extra;
  if (runs.Both())
    for (int i = 0; i < kResponseControls; ++i) {
      CsvColumn column{std::string("lin_") + kResponseSignalNames[i], {}};
      for (std::size_t k = 0; k < runs.Size(); ++k)
        column.values.push_back(ResponseSignalsAt(*runs.linear, k)[i]);
      extra.push_back(column);
    }
  extra.insert(extra.end(), outputs.begin(), outputs.end());
  return ResponseCsv(runs.Main(), extra);
}

// The --outputs columns: each run's output signals (ResponseOutputsOf), the main run's first,
// lin_* after under --compare.
std::vector<CsvColumn> OutputColumns(const ResponseOutputs& outputs, bool both) {
  std::vector<CsvColumn> columns;
  auto add = [&](const std::vector<ResponseOutputVector>& values, const std::string& prefix) {
    for (int i = 0; i < kNumResponseOutputs; ++i) {
      CsvColumn column{prefix + kResponseOutputNames[i], {}};
      for (const ResponseOutputVector& v : values) column.values.push_back(v[i]);
      columns.push_back(column);
    }
  };
  if (!outputs.nonlinear.empty()) add(outputs.nonlinear, "");
  if (!outputs.linear.empty()) add(outputs.linear, both ? "lin_" : "");
  return columns;
}

std::string ResponseCsv(const SimulationResult& r, const std::vector<CsvColumn>& extra) {
  std::string out = "t";
  for (const char* name : kResponseSignalNames) out.append(",").append(name);
  for (const CsvColumn& c : extra) out.append(",").append(c.name);
  out += '\n';
  // Room reserved for the longest rows, not filled (a resize would zero and fault in all of it
  // before a byte is written): each row is written in place into a buffer with room for its
  // longest numbers (and the words WriteDigits stores past the last), then appended, so only
  // what the CSV takes is ever touched.
  const std::size_t columns = 1 + kNumResponseSignals + extra.size(),
                    longest_row = columns * (MaxDigitsChars(10) + 1);
  out.reserve(out.size() + r.trajectory.t.size() * longest_row);
  std::vector<char> row(longest_row + kDigitsRoom);
  for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
    char* p = row.data();
    const auto column = [&p](double v) {
      *p++ = ',';
      p = WriteDigits(p, v == 0.0 ? 0.0 : v, 10);  // -0 prints as 0
    };
    p = WriteDigits(p, r.trajectory.t[k], 10);
    for (double v : ResponseSignalsAt(r, k)) column(v);
    for (const CsvColumn& c : extra) column(c.values[k]);
    *p++ = '\n';
    out.append(row.data(), p);
  }
  return out;
}
}  // namespace flightsim::cli
