// Gridded tables of 1 to 4 independent variables: linear interpolation on a rectilinear grid,
// one extrapolation rule per side of each axis, templated on the scalar (double, ceres::Jet).
// The evaluation allocates nothing: a bisection per axis, then the 2^d corners of the cell.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "flightsim/errors.hpp"

namespace flightsim {

inline constexpr int kMaxTableDimensions = 4;
// The most grid points a table may have (4,194,304, 32 MiB of values; the F-16's largest has
// 84): a table's size is checked against it, product by product, before it is used, so four
// axes of 65,536 breakpoints (2^64 points) cannot wrap to 0.
inline constexpr std::size_t kMaxTablePoints = std::size_t{1} << 22;

// What a table does when an independent variable leaves its breakpoints on one side.
enum class Extrapolation {
  kHold,    // the end value (the variable is clipped to the end breakpoint; zero slope)
  kLinear,  // extend the end cell's slope
  kRefuse,  // NoSolutionError naming the table, the axis and the value
};

struct TableAxis {
  std::string name;                 // the independent variable, for messages
  std::vector<double> breakpoints;  // strictly increasing, at least 2
  Extrapolation below = Extrapolation::kHold;
  Extrapolation above = Extrapolation::kHold;
};

// values are row-major: the last axis changes fastest (as DAVE-ML's dataTable).
struct GriddedTable {
  std::string name;
  std::vector<TableAxis> axes;
  std::vector<double> values;
};

// The grid points of these axes of at least 2 breakpoints each (the product of their counts), or
// 0 when it is above kMaxTablePoints (never computed past it, so it does not wrap).
inline std::size_t GridPoints(const std::vector<TableAxis>& axes) {
  std::size_t size = 1;
  for (const TableAxis& axis : axes) {
    const std::size_t n = axis.breakpoints.size();
    if (n != 0 && size > kMaxTablePoints / n) return 0;
    size *= n;
  }
  return size <= kMaxTablePoints ? size : 0;
}

// "3 x 4 x 65536": the breakpoint counts of the axes, for messages.
inline std::string GridText(const std::vector<TableAxis>& axes) {
  std::string s;
  for (const TableAxis& axis : axes)
    s += (s.empty() ? "" : " x ") + std::to_string(axis.breakpoints.size());
  return s;
}

// Why the table cannot be evaluated (empty when it can): dimension, breakpoints, size, values.
inline std::string TableProblem(const GriddedTable& table) {
  const std::size_t d = table.axes.size();
  if (d < 1 || d > kMaxTableDimensions)
    return "has " + std::to_string(d) + " independent variables, legal 1 to " +
           std::to_string(kMaxTableDimensions);
  for (const TableAxis& axis : table.axes) {
    const std::vector<double>& b = axis.breakpoints;
    if (b.size() < 2)
      return "axis '" + axis.name + "' has " + std::to_string(b.size()) +
             " breakpoints, needs at least 2";
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!std::isfinite(b[i]))
        return "axis '" + axis.name + "' breakpoint " + std::to_string(i + 1) + " is not finite";
      if (i > 0 && !(b[i] > b[i - 1]))
        return "axis '" + axis.name + "' breakpoints not strictly increasing (" +
               FormatNumber(b[i]) + " after " + FormatNumber(b[i - 1]) + ")";
    }
  }
  const std::size_t size = GridPoints(table.axes);
  if (size == 0)
    return "has " + GridText(table.axes) + " breakpoints, more than " +
           std::to_string(kMaxTablePoints) + " grid points";
  if (table.values.size() != size)
    return "has " + std::to_string(table.values.size()) + " values, its breakpoints need " +
           std::to_string(size);
  for (std::size_t i = 0; i < size; ++i)
    if (!std::isfinite(table.values[i])) return "value " + std::to_string(i + 1) + " is not finite";
  return {};
}

namespace table_detail {

template <typename T>
double PartValue(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return x.a;  // ceres::Jet
  }
}

}  // namespace table_detail

// Where x lies on an axis: the cell [b[cell], b[cell+1]] (found by bisection) and x's fraction
// of it. Outside the breakpoints the axis's rule decides: the end cell with the fraction held at
// 0 or 1, or beyond it; kRefuse (and NaN) throw NoSolutionError naming `table`. Several tables
// on the same breakpoints and variable can share one location (as DAVE-ML's breakpointDefs
// intend).
template <typename T>
void LocateOnAxis(const TableAxis& axis, const T& x, const std::string& table, int& cell, T& frac) {
  const std::vector<double>& b = axis.breakpoints;
  const int n = static_cast<int>(b.size());
  const double xv = table_detail::PartValue(x);
  if (!(xv >= b.front()) || !(xv <= b.back())) {
    const bool below = !(xv >= b.front());
    const Extrapolation rule = below ? axis.below : axis.above;
    if (rule == Extrapolation::kRefuse || xv != xv)
      throw NoSolutionError("table '" + table + "': " + axis.name + " = " + FormatNumber(xv) +
                            " outside its breakpoints [" + FormatNumber(b.front()) + ", " +
                            FormatNumber(b.back()) + "]");
    cell = below ? 0 : n - 2;
    if (rule == Extrapolation::kHold) {
      frac = T(below ? 0.0 : 1.0);
      return;
    }
  } else {
    // Bisection without branches on the data (a conditional move per step): the cells
    // [lo, lo + len) hold x, b[lo] <= x <= b[lo + len].
    int lo = 0, len = n - 1;
    while (len > 1) {
      const int half = len / 2;
      lo = xv < b[lo + half] ? lo : lo + half;
      len -= half;
    }
    cell = lo;
  }
  frac = (x - b[cell]) / (b[cell + 1] - b[cell]);
}

namespace table_detail {

// The d-linear interpolation with d known to the compiler, so its loops unroll.
template <int D, typename T>
T InterpolateCell(const GriddedTable& table, const int* cell, const T* frac) {
  std::array<std::size_t, D> stride{};
  std::size_t s = 1, base = 0;
  for (int k = D - 1; k >= 0; --k) {
    stride[k] = s;
    base += cell[k] * s;
    s *= table.axes[k].breakpoints.size();
  }
  const double* values = table.values.data() + base;
  T sum = T(0.0);
  for (int corner = 0; corner < (1 << D); ++corner) {
    std::size_t offset = 0;
    T weight = T(1.0);
    for (int k = 0; k < D; ++k) {
      const bool upper = (corner >> k) & 1;
      offset += upper ? stride[k] : 0;
      weight = weight * (upper ? frac[k] : T(1.0) - frac[k]);
    }
    sum = sum + weight * values[offset];
  }
  return sum;
}

}  // namespace table_detail

// The table's value in the cells LocateOnAxis found, one per axis in the axes' order.
template <typename T>
T InterpolateAt(const GriddedTable& table, const int* cell, const T* frac) {
  switch (table.axes.size()) {
    case 1:
      return table_detail::InterpolateCell<1>(table, cell, frac);
    case 2:
      return table_detail::InterpolateCell<2>(table, cell, frac);
    case 3:
      return table_detail::InterpolateCell<3>(table, cell, frac);
    default:
      return table_detail::InterpolateCell<4>(table, cell, frac);
  }
}

// The table's value at x[0..d-1] (one per axis, in the axes' order). The table must have
// passed TableProblem.
template <typename T>
T InterpolateTable(const GriddedTable& table, const T* x) {
  const int d = static_cast<int>(table.axes.size());
  std::array<int, kMaxTableDimensions> cell{};
  std::array<T, kMaxTableDimensions> frac;
  for (int k = 0; k < d; ++k) LocateOnAxis(table.axes[k], x[k], table.name, cell[k], frac[k]);
  return InterpolateAt(table, cell.data(), frac.data());
}

}  // namespace flightsim
