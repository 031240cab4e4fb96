// Control inputs and wind disturbances of a response, as functions of time (notes ch. 6).
//
// Conventions (the CLI and the README say the same):
// - controls are INCREMENTS from the trim: elevator, aileron, rudder in rad, throttle in units
//   of dp (0..1); the simulated control is trim + increment, and must stay within the
//   aircraft's control limits;
// - wind is ABSOLUTE, earth axes, m/s (the trim is flown in still air relative to the air
//   mass, so the wind at t = 0 carries the aircraft and its changes, the gusts, disturb it).
// A history is piecewise linear in time between its rows, held constant before the first and
// after the last; two rows at the same time make a jump (right-continuous: the later row holds
// from that time on).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

struct InputRow {
  double t = 0;                                                    // s
  ControlVector<double> controls = ControlVector<double>::Zero();  // increments from trim
  Eigen::Vector3d wind_E = Eigen::Vector3d::Zero();                // m/s, earth axes
};

struct InputValue {
  ControlVector<double> controls;  // increments from trim
  Eigen::Vector3d wind_E;          // m/s
  Eigen::Vector3d wind_rate_E;     // m/s^2, slope of the wind between rows
};

class InputHistory {
 public:
  // Rows in non-decreasing time (equal times are a jump). Throws InputError otherwise.
  explicit InputHistory(std::vector<InputRow> rows) : rows_(std::move(rows)) {
    if (rows_.empty()) throw InputError("input history: needs at least one row");
    for (std::size_t i = 1; i < rows_.size(); ++i)
      if (!(rows_[i].t >= rows_[i - 1].t))
        throw InputError("input history: times must not decrease");
    for (const InputRow& r : rows_) times_.push_back(r.t);
  }

  InputValue At(double t) const {
    // Last row with time <= t: right-continuous across a jump.
    const std::size_t above = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
    if (above == 0) return Hold(rows_.front());
    if (above == rows_.size()) return Hold(rows_.back());
    const InputRow& a = rows_[above - 1];
    const InputRow& b = rows_[above];  // b.t > t >= a.t, so b.t > a.t
    const double s = (t - a.t) / (b.t - a.t);
    return {a.controls + s * (b.controls - a.controls), a.wind_E + s * (b.wind_E - a.wind_E),
            (b.wind_E - a.wind_E) / (b.t - a.t)};
  }

  // The distinct row times: where the history jumps or kinks (the integrator restarts there).
  std::vector<double> Breakpoints() const {
    std::vector<double> b = times_;
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
  }

  // Adds a constant wind (earth axes, m/s) to every row.
  void AddWind(const Eigen::Vector3d& wind_E) {
    for (InputRow& r : rows_) r.wind_E += wind_E;
  }

  const std::vector<InputRow>& rows() const { return rows_; }

 private:
  static InputValue Hold(const InputRow& r) {
    return {r.controls, r.wind_E, Eigen::Vector3d::Zero()};
  }
  std::vector<InputRow> rows_;
  std::vector<double> times_;
};

// Default widths: an impulse short against the fastest rigid-body mode (a short period or roll
// mode of ~1 s), a doublet of the order of the short-period period.
inline constexpr double kDefaultImpulseWidth = 0.1;  // s
inline constexpr double kDefaultDoubletWidth = 2.0;  // s, whole doublet (two halves)

// Step of `amplitude` in `control` from time `start` on (notes eq. 6.17).
inline InputHistory StepInput(int control, double amplitude, double start) {
  if (!std::isfinite(start))
    throw InputError("StepInput(start) must be finite, got " + FormatNumber(start));
  InputRow before, after;
  before.t = after.t = start;
  after.controls[control] = amplitude;
  return InputHistory({before, after});
}

// Impulse of strength `area` (rad s, or throttle s): the pulse of notes eq. (6.18), height
// area / width for `width` seconds from `start` (unit area per unit strength).
inline InputHistory ImpulseInput(int control, double area, double width, double start) {
  if (!std::isfinite(start))
    throw InputError("ImpulseInput(start) must be finite, got " + FormatNumber(start));
  if (!(width > 0.0)) throw InputError("ImpulseInput(width) must be > 0 s");
  InputRow r0, r1, r2, r3;
  r0.t = r1.t = start;
  r2.t = r3.t = start + width;
  r1.controls[control] = r2.controls[control] = area / width;
  return InputHistory({r0, r1, r2, r3});
}

// Doublet: +amplitude for width/2 from `start`, then -amplitude for width/2, then 0.
inline InputHistory DoubletInput(int control, double amplitude, double width, double start) {
  if (!std::isfinite(start))
    throw InputError("DoubletInput(start) must be finite, got " + FormatNumber(start));
  if (!(width > 0.0)) throw InputError("DoubletInput(width) must be > 0 s");
  std::vector<InputRow> rows(6);
  rows[0].t = rows[1].t = start;
  rows[2].t = rows[3].t = start + width / 2;
  rows[4].t = rows[5].t = start + width;
  rows[1].controls[control] = rows[2].controls[control] = amplitude;
  rows[3].controls[control] = rows[4].controls[control] = -amplitude;
  return InputHistory(rows);
}

// Index of a control by its interface name (elevator, aileron, rudder, throttle).
inline std::optional<int> ControlIndexOf(const std::string& name) {
  for (int i = 0; i < kNumControls; ++i)
    if (name == kControlNames[i]) return i;
  return std::nullopt;
}

// Caps and bounds of an inputs CSV file (ParseInputHistory, LoadInputHistory).
// Rows: the simulation restarts its integrator at every row, ~18 us of CPU a row (measured with
// the Navion, a 1e5-row 10 kHz history), so 1e6 rows (1000 s at 1 kHz, 100 s at 10 kHz) take
// ~20 s and ~70 MB of rows; beyond that an input is better decimated.
inline constexpr std::size_t kMaxInputRows = 1'000'000;
// Bytes: 1e6 rows of eight numbers at full precision (%.17g, ~25 bytes a cell) fit; a line
// (a row of eight numbers is under 300 bytes, comments included) is capped separately, so a
// source without newlines (/dev/zero) stops after 64 KiB, not after the whole cap.
inline constexpr std::size_t kMaxInputsFileBytes = std::size_t{256} << 20;  // 256 MiB
inline constexpr std::size_t kMaxInputLineBytes = 65536;
// Times: consecutive rows at least 1 us apart (a 1 MHz history; the fastest rigid-body modes
// take ~1 s, actuators ~10 ms: closer rows are rounding noise, not a signal), and a history
// that ends at t = 0 (a constant input) or at t >= 1 ms (`sim` runs until the last row; a
// shorter run is three orders of magnitude shorter than any mode, not a response).
inline constexpr double kMinInputRowStep = 1e-6;     // s
inline constexpr double kMinInputHistoryEnd = 1e-3;  // s
inline constexpr double kMaxInputTime = 1e6;         // s, 11.6 days
// Values: bounds that keep the interpolation and the wind's rate finite, far past anything
// physical (the aircraft's control limits are checked when the history is flown): a control
// surface increment within a half turn, throttle within its whole range, and each wind
// component within kMaxWindSpeed.
inline constexpr double kMaxInputControlAngle = kPi;  // rad
inline constexpr double kMaxInputThrottle = 1.0;      // of the 0..1 range
// The strongest wind (m/s: each component in a file, the magnitude of what is flown) a history
// may hold: past the strongest winds of the atmosphere (jet-stream cores ~100 m/s, tornadoes
// ~130 m/s). Far beyond it the air-relative speed leaves every model's range, and near 1e300
// the arithmetic overflows.
inline constexpr double kMaxWindSpeed = 150;

// Parses a history from the text of a CSV file (`file_name` only names it in messages): a
// header line naming `t` (s) and any of `elevator`, `aileron`, `rudder` (rad), `throttle`
// (0..1) increments from trim and `wind_x`, `wind_y`, `wind_z` (m/s, earth axes), an optional
// UTF-8 byte-order mark before it; then one row of decimal numbers per line (no hex, inf or
// nan), t strictly increasing, each value within the bounds above. Blank lines and lines starting
// with `#` are skipped. Throws InputError with file:line, the column and the legal form or range.
InputHistory ParseInputHistory(std::string_view text, const std::string& file_name);

// Reads a history from a CSV file in the form of ParseInputHistory, through the same parser, in
// chunks: a regular file only (a directory, a FIFO or a device such as /dev/zero is refused
// before a byte is read), its size capped at kMaxInputsFileBytes as it is read, a read error
// named as such.
InputHistory LoadInputHistory(const std::string& path);

}  // namespace flightsim
