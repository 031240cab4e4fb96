// The CSV reader of input histories (what the sim command reads). The text is fed in chunks
// and parsed line by line, so memory is bounded by the rows kept (kMaxInputRows), never by
// the size of the file (read by input_file.hpp's reader: a regular file, up to its cap).
#include "flightsim/inputs.hpp"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"
#include "input_file.hpp"

namespace flightsim {
namespace {

constexpr const char* kColumns[] = {"t",        "elevator", "aileron", "rudder",
                                    "throttle", "wind_x",   "wind_y",  "wind_z"};
constexpr int kNumColumns = 8;
constexpr const char* kLegalColumns =
    "t, elevator, aileron, rudder, throttle, wind_x, wind_y, wind_z";
constexpr const char* kLegalNumber =
    "legal: a decimal number such as -0.02, 15 or 1.5e-3 (no hex, inf or nan)";
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr std::size_t kMaxShownBytes = 40;  // of a cell echoed in a message

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(Trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

// A cell as a message shows it, quoted: bytes outside printable ASCII (control characters,
// binary, any byte of a multi-byte character) as \xNN, so a message stays one readable line;
// cut after kMaxShownBytes.
std::string Shown(const std::string& cell) {
  std::string out = "'";
  for (std::size_t i = 0; i < cell.size() && i < kMaxShownBytes; ++i) {
    const unsigned char c = static_cast<unsigned char>(cell[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  out += "'";
  if (cell.size() > kMaxShownBytes) out += " (" + std::to_string(cell.size()) + " bytes)";
  return out;
}

// Parses the text fed to it, one complete line at a time; Finish() takes the last line and
// returns the history. Every error is an InputError "FILE:LINE: what" (or "FILE: what").
class InputsCsvParser {
 public:
  explicit InputsCsvParser(std::string file_name) : file_(std::move(file_name)) {}

  void Feed(std::string_view chunk) {
    bytes_ += chunk.size();
    if (bytes_ > kMaxInputsFileBytes)
      throw InputError(file_ + ": larger than " + std::to_string(kMaxInputsFileBytes >> 20) +
                       " MiB, the cap of an inputs file (" + std::to_string(kMaxInputRows) +
                       " rows of eight numbers at full precision fit)");
    while (!chunk.empty()) {
      const std::size_t newline = chunk.find('\n');
      const std::size_t take = newline == std::string_view::npos ? chunk.size() : newline;
      if (pending_.size() + take > kMaxInputLineBytes)
        Fail(line_number_ + 1, "line longer than " + std::to_string(kMaxInputLineBytes) +
                                   " bytes, the cap of a line (a row of eight numbers is under "
                                   "300)");
      pending_.append(chunk.data(), take);
      if (newline == std::string_view::npos) return;
      chunk.remove_prefix(newline + 1);
      Line(pending_);
      pending_.clear();
    }
  }

  InputHistory Finish() {
    if (!pending_.empty()) Line(pending_);
    if (column_of_cell_.empty())
      Fail(std::max(line_number_, 1L),
           "no header line (columns: " + std::string(kLegalColumns) + ")");
    if (rows_.empty()) Fail(line_number_, "no data rows after the header");
    const double end = rows_.back().t;
    if (end != 0.0 && end < kMinInputHistoryEnd)
      Fail(last_row_line_, "the history ends at t = " + FormatNumber(end) +
                               " s; legal: t = 0 (a constant input) or >= " +
                               FormatNumber(kMinInputHistoryEnd) + " s");
    return InputHistory(std::move(rows_));
  }

 private:
  [[noreturn]] void Fail(long line, const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line) + ": " + what);
  }

  void Line(std::string& line) {
    ++line_number_;
    if (line_number_ == 1 && line.compare(0, kUtf8Bom.size(), kUtf8Bom) == 0)
      line.erase(0, kUtf8Bom.size());
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') return;
    if (column_of_cell_.empty())
      Header(line);
    else
      Row(line);
  }

  void Header(const std::string& line) {
    bool seen[kNumColumns] = {};
    for (const std::string& name : SplitCommas(line)) {
      int index = -1;
      for (int c = 0; c < kNumColumns; ++c)
        if (name == kColumns[c]) index = c;
      if (index < 0)
        Fail(line_number_, "unknown column " + Shown(name) + " (columns: " + kLegalColumns + ")");
      if (seen[index]) Fail(line_number_, "column '" + name + "' appears twice");
      seen[index] = true;
      column_of_cell_.push_back(index);
    }
    if (!seen[0]) Fail(line_number_, "the header needs a 't' column (s)");
  }

  void Row(const std::string& line) {
    const std::vector<std::string> cells = SplitCommas(line);
    if (cells.size() != column_of_cell_.size())
      Fail(line_number_, "expected " + std::to_string(column_of_cell_.size()) + " values, got " +
                             std::to_string(cells.size()));
    if (rows_.size() == kMaxInputRows)
      Fail(line_number_, "more than " + std::to_string(kMaxInputRows) +
                             " data rows, the cap of an inputs file (1000 s at 1 kHz)");
    InputRow row;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const int c = column_of_cell_[i];
      const double v = Number(cells[i], kColumns[c]);
      if (c > 0) CheckMagnitude(c, v);
      if (c == 0)
        row.t = v;
      else if (c <= kNumControls)
        row.controls[c - 1] = v;
      else
        row.wind_E[c - 1 - kNumControls] = v;
    }
    if (row.t < 0.0) Fail(line_number_, "t must be >= 0 s, got " + FormatNumber(row.t));
    if (row.t > kMaxInputTime)
      Fail(line_number_, "t must be <= " + FormatNumber(kMaxInputTime) +
                             " s (11.6 days; a response lasts minutes), got " +
                             FormatNumber(row.t));
    if (!rows_.empty()) {
      const double before = rows_.back().t;
      if (!(row.t > before))
        Fail(line_number_, "t must increase from row to row, got " + FormatNumber(row.t) +
                               " after " + FormatNumber(before));
      // Rows written 1 us apart in decimal are accepted: each time carries half an ulp of
      // rounding from its decimal form, so the slack is an ulp of the later time.
      const double ulp = std::nextafter(row.t, DBL_MAX) - row.t;
      if (row.t - before < kMinInputRowStep - ulp)
        Fail(line_number_, "t must increase by at least " + FormatNumber(kMinInputRowStep) +
                               " s from row to row (a 1 MHz history), got " + FormatNumber(row.t) +
                               " after " + FormatNumber(before));
    }
    rows_.push_back(row);
    last_row_line_ = line_number_;
  }

  // The bounds of kMaxInputControlAngle, kMaxInputThrottle, kMaxWindSpeed (inputs.hpp).
  void CheckMagnitude(int column, double v) const {
    const int control = column - 1;
    const bool wind = control >= kNumControls;
    const bool throttle = control == kThrottle;
    const double max = wind ? kMaxWindSpeed : throttle ? kMaxInputThrottle : kMaxInputControlAngle;
    if (std::abs(v) <= max) return;
    const char* why = wind ? " m/s (past the strongest winds of the atmosphere)"
                      : throttle
                          ? " (the whole throttle range)"
                          : " rad (a half turn; the aircraft's control limits are checked when "
                            "the history is flown)";
    Fail(line_number_, std::string(kColumns[column]) +
                           (wind ? ": must be within +-" : ": an increment must be within +-") +
                           FormatNumber(max) + why + ", got " + FormatNumber(v));
  }

  double Number(const std::string& cell, const char* column) const {
    auto not_finite = [&](const std::string& legal) {
      Fail(line_number_,
           std::string(column) + ": " + Shown(cell) + " is not a finite number; " + legal);
    };
    if (!IsDecimalNumber(cell)) not_finite(kLegalNumber);
    errno = 0;
    const double v = std::strtod(cell.c_str(), nullptr);
    if (errno == ERANGE && std::abs(v) <= DBL_MIN)
      Fail(line_number_,
           std::string(column) + ": " + Shown(cell) +
               " is too small for a double; legal: 0 or a magnitude >= " + FormatNumber(DBL_MIN));
    if (errno == ERANGE || !std::isfinite(v))
      not_finite("legal: a magnitude <= " + FormatNumber(DBL_MAX));
    return v;
  }

  const std::string file_;
  std::size_t bytes_ = 0;
  long line_number_ = 0;  // of the last complete line
  long last_row_line_ = 0;
  std::string pending_;              // the line being read
  std::vector<int> column_of_cell_;  // header cell -> index in kColumns
  std::vector<InputRow> rows_;
};

}  // namespace

InputHistory ParseInputHistory(std::string_view text, const std::string& file_name) {
  InputsCsvParser parser(file_name);
  parser.Feed(text);
  return parser.Finish();
}

InputHistory LoadInputHistory(const std::string& path) {
  InputsCsvParser parser(path);
  const std::string rows =
      std::to_string(kMaxInputRows) + " rows of eight numbers at full precision fit";
  detail::ReadInputFileChunks(path, {"inputs CSV file", "an", kMaxInputsFileBytes, rows.c_str()},
                              [&](std::string_view chunk) { parser.Feed(chunk); });
  return parser.Finish();
}

}  // namespace flightsim
