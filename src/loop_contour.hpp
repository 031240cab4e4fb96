// The argument count along the Nyquist contour (private to src/loop*.cpp): one piece shared by
// the SISO Nyquist criterion (loop.cpp, on 1 + L) and the loop spec's generalized one
// (loop_spec.cpp, on det(I + F H)).
#pragma once

#include <complex>
#include <functional>

namespace flightsim::detail {

// The change of arg f(s) (rad, counter-clockwise positive) as s runs up Re s = sigma0 from
// w = 0 to w_max: a grid of 321 log-spaced points from 1e-3 sigma0, each step subdivided until
// the argument moves by less than 0.3 rad.
double ArgumentChangeAlongContour(
    const std::function<std::complex<double>(std::complex<double>)>& f, double sigma0,
    double w_max);

}  // namespace flightsim::detail
