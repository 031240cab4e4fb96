// Closed-loop poles followed along a gain k (private to src/): the branches of a closed loop
// A(k) tracked from one gain to the next by nearest poles, and the names of the poles at a
// gain carried along their branches from k = 0. Used by the root locus of one loop
// (root_locus.cpp, k in series with the controller) and by the loop spec's pole names
// (loop_spec_modes.cpp, every controller gain scaled by k).
#pragma once

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace flightsim::detail {

// The poles of the closed loop at gain k (any order); throws InputError where the loop has no
// solution at k (an algebraic loop).
using PolesAtGain = std::function<std::vector<std::complex<double>>(double)>;
// Sees each accepted piece (k0, poles at k0, k1, poles at k1) of a step, branches in order.
using OnPiece = std::function<void(double, const std::vector<std::complex<double>>&, double,
                                   const std::vector<std::complex<double>>&)>;

// The poles of `next` in the order of the branches' previous poles: each branch, in turn, takes
// the nearest pole not yet taken.
std::vector<std::complex<double>> TrackPoles(const std::vector<std::complex<double>>& previous,
                                             std::vector<std::complex<double>> next);

// One step of the branches from (k0, p0) to k1, halved (to at most 2^10 pieces) until every
// pole moves by less than a third of its distance to the nearest other pole, so that the
// nearest-pole assignment follows each branch; `on_piece` sees every accepted piece. Returns
// the poles at k1 in the branches' order.
std::vector<std::complex<double>> FollowPoles(const PolesAtGain& poles, double k0,
                                              const std::vector<std::complex<double>>& p0,
                                              double k1, const OnPiece& on_piece);

// The names of the poles `at` (in their order) of the loop at gain k: the names of the
// branches they lie on, followed from k = 0 where the poles p0 carry the names names0. A pair
// takes its upper root's name.
std::vector<std::string> NamesByContinuation(const PolesAtGain& poles,
                                             const std::vector<std::complex<double>>& p0,
                                             const std::vector<std::string>& names0, double k,
                                             const std::vector<std::complex<double>>& at);

}  // namespace flightsim::detail
