// Marks on the charts of the linear analysis: see plot_charts.hpp.
#include "plot_charts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace flightsim::cli {
namespace {

constexpr double kPiValue = 3.14159265358979323846;
constexpr int kGrey = 10, kDarkGrey = 9, kMarginColour = 2;  // palette colours (plot_script.cpp)

// A grid's label: dark grey, left out on the terminal.
PlotLabel GridLabel(const std::string& text, double x, double y, const std::string& align) {
  PlotLabel l{text, x, y, false, kDarkGrey, align};
  l.grid = true;
  return l;
}

PlotSeries Line(std::vector<double> x, std::vector<double> y, int colour, bool dashed, bool thin) {
  PlotSeries s{"", std::move(x), std::move(y), dashed};
  s.color = colour;
  s.thin = thin;
  return s;
}

std::pair<double, double> MinMax(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return {lo, hi};
}

}  // namespace

double InterpolateLog(const std::vector<double>& grid, const std::vector<double>& v, double w) {
  if (grid.empty() || !(w >= grid.front() && w <= grid.back())) return NAN;
  const std::size_t i = std::upper_bound(grid.begin(), grid.end(), w) - grid.begin();
  if (i >= grid.size()) return v.back();
  if (i == 0) return v.front();
  const double f = std::log(w / grid[i - 1]) / std::log(grid[i] / grid[i - 1]);
  return v[i - 1] + f * (v[i] - v[i - 1]);
}

void MarkBodeMargins(const BodeData& bode, const StabilityMargins& m, PlotPanel& magnitude,
                     PlotPanel& phase) {
  if (bode.frequency.empty()) return;
  const double w0 = bode.frequency.front(), w1 = bode.frequency.back();
  magnitude.series.push_back(Line({w0, w1}, {0, 0}, kDarkGrey, true, true));
  const auto inside = [&](double w) { return w > w0 && w <= w1; };
  const auto at_text = [](double w) {
    return w > 0 ? fmt::format("at ω {:.4g} rad/s", w) : std::string("at ω = 0 (DC)");
  };
  if (m.gain_margin) {
    const double w = m.gain_margin->frequency, gm = m.gain_margin->gain_margin_db;
    if (inside(w)) magnitude.series.push_back(Line({w, w}, {-gm, 0}, kMarginColour, false, false));
    magnitude.labels.push_back(
        {fmt::format("gain margin {:.2f} dB {}", gm, at_text(w)), 0.02, 0.06, true, kMarginColour});
  }
  // The -180 deg line next to the curve: at the gain crossover, arg G - PM; else the odd
  // multiple of 180 deg nearest the middle of the phase's span.
  const auto [lo, hi] = MinMax(bode.phase_deg);
  double reference = 360.0 * std::round((0.5 * (lo + hi) - 180.0) / 360.0) + 180.0;
  const bool pm = m.phase_margin && inside(m.phase_margin->frequency);
  double w = 0, at = 0;
  if (pm) {
    w = m.phase_margin->frequency;
    at = InterpolateLog(bode.frequency, bode.phase_deg, w);
    reference = 360.0 * std::round((at - m.phase_margin->phase_margin_deg - 180.0) / 360.0) + 180.0;
  }
  phase.series.push_back(Line({w0, w1}, {reference, reference}, kDarkGrey, true, true));
  if (pm) phase.series.push_back(Line({w, w}, {reference, at}, kMarginColour, false, false));
  if (m.phase_margin)
    phase.labels.push_back({fmt::format("phase margin {:.1f}° {}", m.phase_margin->phase_margin_deg,
                                        at_text(m.phase_margin->frequency)),
                            0.02, 0.06, true, kMarginColour});
}

void AddNicholsGrid(PlotPanel& nichols) {
  if (nichols.series.empty()) return;
  const auto [x_lo, x_hi] = MinMax(nichols.series.front().x);
  const auto [y_lo, y_hi] = MinMax(nichols.series.front().y);
  if (!std::isfinite(x_lo) || !std::isfinite(y_lo)) return;
  // The window: the curve's phase span widened to multiples of 45 deg around -180 deg at least,
  // and its gain span (at most 60 dB above and below 0 dB, where the contours are flat) widened to
  // multiples of 10 dB with 0 dB inside.
  nichols.x_range = {45.0 * std::floor(std::min(x_lo, -225.0) / 45.0),
                     45.0 * std::ceil(std::max(x_hi, -135.0) / 45.0)};
  nichols.y_range = {10.0 * std::floor(std::max(std::min(y_lo, -20.0), -60.0) / 10.0),
                     10.0 * std::ceil(std::min(std::max(y_hi, 20.0), 60.0) / 10.0)};
  nichols.x_tic = 45;
  const PlotRange& xr = nichols.x_range;
  // A contour in (arg L deg unwrapped, |L| dB), drawn once for every 360 deg shift that meets
  // the window.
  std::vector<PlotSeries> grid;
  auto add = [&](const std::vector<std::complex<double>>& closed_loop) {
    std::vector<double> x, y;
    double previous = NAN;
    for (const std::complex<double>& t : closed_loop) {
      const std::complex<double> l = t / (1.0 - t);
      double phase = std::arg(l) * 180.0 / kPiValue;
      if (std::isfinite(previous)) phase += 360.0 * std::round((previous - phase) / 360.0);
      previous = phase;
      x.push_back(phase);
      y.push_back(20.0 * std::log10(std::abs(l)));
    }
    const auto [lo, hi] = MinMax(x);
    PlotSeries s = Line({}, {}, kGrey, false, true);
    s.grid = true;
    for (double k = std::floor((xr.min - hi) / 360.0); lo + 360.0 * k <= xr.max; k += 1.0) {
      for (std::size_t i = 0; i < x.size(); ++i)
        s.x.push_back(x[i] + 360.0 * k), s.y.push_back(y[i]);
      s.x.push_back(NAN), s.y.push_back(NAN);
    }
    grid.push_back(s);
  };
  const double label_phase = 360.0 * std::round((0.5 * (xr.min + xr.max) + 180.0) / 360.0) - 180.0;
  for (double m_db : {6.0, 3.0, 1.0, 0.5, 0.25, -1.0, -3.0, -6.0, -12.0, -20.0, -40.0}) {
    const double m = std::pow(10.0, m_db / 20.0);
    std::vector<std::complex<double>> t;
    for (int i = 0; i <= 720; ++i)  // T = M e^{i theta}, theta from 0 to -360 deg
      t.push_back(std::polar(m, -2.0 * kPiValue * i / 720.0));
    add(t);
    // The label of a closed contour (M > 1) at its top, where arg L = -180 deg and L = -r with
    // r = M/(M-1); of an open one (M < 1) where it meets the left edge of the window.
    const PlotSeries& contour = grid.back();
    double x = label_phase, y = 20.0 * std::log10(m / (m - 1));
    if (m < 1) {
      const double edge = xr.min + 0.02 * (xr.max - xr.min);
      std::size_t best = 0;
      for (std::size_t i = 1; i < contour.x.size(); ++i)
        if (std::abs(contour.x[i] - edge) < std::abs(contour.x[best] - edge)) best = i;
      x = contour.x[best], y = contour.y[best];
    }
    // No label on top of another (the open contours crowd together near 0 dB).
    const double dy = 0.04 * (nichols.y_range.max - nichols.y_range.min);
    const bool crowded = std::any_of(nichols.labels.begin(), nichols.labels.end(),
                                     [&](const PlotLabel& l) { return std::abs(l.y - y) < dy; });
    if (!crowded && y > nichols.y_range.min && y < nichols.y_range.max)
      nichols.labels.push_back(GridLabel(fmt::format("{:g} dB", m_db), x + 2, y, "left"));
  }
  for (double psi : {-1.0, -5.0, -10.0, -20.0, -30.0, -60.0, -90.0, -120.0, -150.0, -180.0, -210.0,
                     -240.0, -270.0, -300.0, -330.0, -355.0}) {
    std::vector<std::complex<double>> t;
    for (int i = 0; i <= 400; ++i)  // T = rho e^{i psi}, rho from 1e-4 to 1e4
      t.push_back(std::polar(std::pow(10.0, -4.0 + 8.0 * i / 400.0), psi * kPiValue / 180.0));
    add(t);
  }
  // The contours behind the curve of L and its marks.
  nichols.series.insert(nichols.series.begin(), grid.begin(), grid.end());
}

void AddDirectionArrows(PlotPanel& panel, const PlotSeries& curve, int count, int colour) {
  const auto inside = [&](std::size_t i) {
    const double x = curve.x[i], y = curve.y[i];
    return std::isfinite(x) && std::isfinite(y) &&
           (!panel.x_range.Set() || (x >= panel.x_range.min && x <= panel.x_range.max)) &&
           (!panel.y_range.Set() || (y >= panel.y_range.min && y <= panel.y_range.max));
  };
  // The length of each segment with both ends inside, and the total.
  std::vector<double> length(curve.x.size(), 0.0);
  double total = 0;
  for (std::size_t i = 0; i + 1 < curve.x.size(); ++i)
    if (inside(i) && inside(i + 1))
      total += length[i] = std::hypot(curve.x[i + 1] - curve.x[i], curve.y[i + 1] - curve.y[i]);
  if (!(total > 0)) return;
  // Each arrow a short stretch of the segment where its share of the length falls.
  double run = 0;
  int next = 0;
  for (std::size_t i = 0; i + 1 < curve.x.size(); ++i) {
    for (; next < count && length[i] > 0 && run + length[i] >= total * (next + 0.5) / count;
         ++next) {
      const double f = (total * (next + 0.5) / count - run) / length[i];
      const double a = std::max(0.0, f - 0.15), b = std::min(1.0, f + 0.15);
      const double dx = curve.x[i + 1] - curve.x[i], dy = curve.y[i + 1] - curve.y[i];
      panel.arrows.push_back({curve.x[i] + a * dx, curve.y[i] + a * dy, curve.x[i] + b * dx,
                              curve.y[i] + b * dy, colour});
    }
    run += length[i];
  }
}

void FrameNyquist(PlotPanel& nyquist) {
  if (nyquist.series.empty()) return;
  const PlotSeries curve = nyquist.series.front();
  double x_lo = -1.25, x_hi = 1.25, y_lo = -1.25, y_hi = 1.25;  // the unit circle and -1
  for (std::size_t i = 0; i < curve.x.size(); ++i)
    if (std::hypot(curve.x[i], curve.y[i]) <= 3.0)
      x_lo = std::min(x_lo, curve.x[i]), x_hi = std::max(x_hi, curve.x[i]),
      y_lo = std::min(y_lo, curve.y[i]), y_hi = std::max(y_hi, curve.y[i]);
  const double pad = 0.05 * std::max(x_hi - x_lo, y_hi - y_lo);
  nyquist.x_range = {x_lo - pad, x_hi + pad};
  nyquist.y_range = {y_lo - pad, y_hi + pad};
  nyquist.equal_axes = true;
  PlotSeries circle = Line({}, {}, kDarkGrey, true, true);
  for (int i = 0; i <= 360; ++i)
    circle.x.push_back(std::cos(i * kPiValue / 180.0)),
        circle.y.push_back(std::sin(i * kPiValue / 180.0));
  nyquist.series.insert(nyquist.series.begin(), circle);
  PlotSeries minus_one{"", {-1.0}, {0.0}, false, 7};  // a filled circle
  minus_one.color = 2;
  nyquist.series.push_back(minus_one);
  nyquist.labels.push_back({"−1", -1.0, 0.1 * (y_hi - y_lo), false, 2, "center"});
  AddDirectionArrows(nyquist, curve, 3, 1);
}

namespace {

// A round step near `span` / 4: 1, 2 or 5 times a power of ten.
double RoundStep(double span) {
  const double raw = span / 4, decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / decade;
  return decade * (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10);
}

std::string ComplexText(std::complex<double> z) {
  return z.imag() == 0 ? fmt::format("{:.4g}", z.real())
                       : fmt::format("{:.4g} {} {:.4g}i", z.real(), z.imag() < 0 ? "-" : "+",
                                     std::abs(z.imag()));
}

// Whether a label at (x, y) would overlap `placed`: a label "ζ 0.3" is about 7 % of a panel's
// width wide and 5 % of its height tall.
bool ZetaLabelsCrowd(const PlotLabel& placed, double x, double y, const PlotRange& xr,
                     const PlotRange& yr) {
  return std::abs(placed.x - x) < 0.07 * (xr.max - xr.min) &&
         std::abs(placed.y - y) < 0.05 * (yr.max - yr.min);
}

}  // namespace

void FrameComplexPlane(PlotPanel& panel, const std::vector<std::complex<double>>& modes,
                       const std::vector<std::complex<double>>& others) {
  double largest = 0;
  for (const std::complex<double>& z : modes)
    if (std::isfinite(std::abs(z))) largest = std::max(largest, std::abs(z));
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  // the origin always in view
  auto include = [&](std::complex<double> z) {
    if (!std::isfinite(std::abs(z))) return;
    x_lo = std::min(x_lo, z.real()), x_hi = std::max(x_hi, z.real());
    y_lo = std::min(y_lo, z.imag()), y_hi = std::max(y_hi, z.imag());
  };
  for (const std::complex<double>& z : modes) include(z);
  for (const std::complex<double>& z : others)
    if (largest == 0 || std::abs(z) <= 3 * largest) include(z);
  double span_x = x_hi - x_lo, span_y = y_hi - y_lo;
  if (span_x == 0 && span_y == 0) span_x = span_y = 1;  // only the origin: a unit frame
  // A flat set (real roots, or a locus along the imaginary axis): the other side opened to
  // half the span, so the grid and the points read.
  if (span_y < 0.1 * span_x)
    y_lo -= 0.25 * span_x - 0.5 * span_y, y_hi += 0.25 * span_x - 0.5 * span_y;
  if (span_x < 0.1 * span_y)
    x_lo -= 0.25 * span_y - 0.5 * span_x, x_hi += 0.25 * span_y - 0.5 * span_x;
  span_x = x_hi - x_lo, span_y = y_hi - y_lo;
  panel.x_range = {x_lo - 0.1 * span_x, x_hi + 0.1 * span_x};
  panel.y_range = {y_lo - 0.1 * span_y, y_hi + 0.1 * span_y};
  const PlotRange &xr = panel.x_range, &yr = panel.y_range;
  // The grid, in the left half-plane: ζ lines from the origin to beyond the frame, ωn circles.
  std::vector<PlotSeries> grid;
  const double reach = 2 * std::hypot(std::max(-xr.min, xr.max), std::max(-yr.min, yr.max));
  PlotSeries lines = Line({}, {}, kGrey, true, true);
  lines.grid = true;
  std::vector<PlotLabel> zeta_labels;
  for (double zeta : {0.1, 0.2, 0.3, 0.5, 0.7, 0.9}) {
    const double c = std::sqrt(1 - zeta * zeta);
    for (double sign : {1.0, -1.0}) {
      lines.x.insert(lines.x.end(), {0.0, -zeta * reach, NAN});
      lines.y.insert(lines.y.end(), {0.0, sign * c * reach, NAN});
    }
    // The label where the line leaves the frame, inset: on the side with more room, else on
    // the other side, else none where both places crowd a label already placed (the lines of
    // small ζ leave a tall frame close together near the origin).
    const double more = yr.max >= -yr.min ? 1.0 : -1.0;
    for (double sign : {more, -more}) {
      const double t = std::min(xr.min / -zeta, (sign > 0 ? yr.max : yr.min) / (sign * c));
      if (!(t > 0)) continue;
      const double x = -0.9 * t * zeta, y = 0.9 * t * sign * c;
      if (std::none_of(zeta_labels.begin(), zeta_labels.end(),
                       [&](const PlotLabel& l) { return ZetaLabelsCrowd(l, x, y, xr, yr); })) {
        zeta_labels.push_back(GridLabel(fmt::format("ζ {:g}", zeta), x, y, "center"));
        break;
      }
    }
  }
  panel.labels.insert(panel.labels.end(), zeta_labels.begin(), zeta_labels.end());
  grid.push_back(lines);
  if (xr.min < 0) {
    const double outer = std::hypot(xr.min, std::max(-yr.min, yr.max));
    const double step = RoundStep(outer);
    PlotSeries circles = Line({}, {}, kGrey, true, true);
    circles.grid = true;
    for (double r = step; r < outer; r += step) {
      for (int i = 0; i <= 90; ++i) {
        const double a = kPiValue / 2 + kPiValue * i / 90;
        circles.x.push_back(r * std::cos(a)), circles.y.push_back(r * std::sin(a));
      }
      circles.x.push_back(NAN), circles.y.push_back(NAN);
      // The label at the bottom of the frame where the circle meets the real axis, clear of the
      // axis's tick labels; else where it meets the imaginary axis, left of it.
      if (-r > xr.min + 0.06 * (xr.max - xr.min))
        panel.labels.push_back(
            GridLabel(fmt::format("ωn {:g}", r), -r, yr.min + 0.04 * (yr.max - yr.min), "center"));
      else if (r < yr.max)
        panel.labels.push_back(
            GridLabel(fmt::format("ωn {:g}", r), -0.01 * (xr.max - xr.min), r, "right"));
    }
    grid.push_back(circles);
  }
  panel.series.insert(panel.series.begin(), grid.begin(), grid.end());
}

void PinFarPoints(PlotPanel& panel, PlotSeries& series, const std::string& name) {
  if (!panel.x_range.Set() || !panel.y_range.Set()) return;
  const PlotRange &xr = panel.x_range, &yr = panel.y_range;
  const double inset_x = 0.03 * (xr.max - xr.min), inset_y = 0.03 * (yr.max - yr.min);
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    const double x = series.x[i], y = series.y[i];
    if (x >= xr.min && x <= xr.max && y >= yr.min && y <= yr.max) continue;
    const double px = std::clamp(x, xr.min + inset_x, xr.max - inset_x);
    const double py = std::clamp(y, yr.min + inset_y, yr.max - inset_y);
    series.x[i] = px, series.y[i] = py;
    const std::string beyond = std::string(x < xr.min   ? "←"
                                           : x > xr.max ? "→"
                                                        : "") +
                               (y < yr.min   ? "↓"
                                : y > yr.max ? "↑"
                                             : "");
    const bool left = px < 0.5 * (xr.min + xr.max);
    panel.labels.push_back({name + " " + ComplexText({x, y}) + " " + beyond,
                            px + (left ? inset_x : -inset_x), py + inset_y, false, 0,
                            left ? "left" : "right"});
  }
}

}  // namespace flightsim::cli
