// The compensator of a loop spec in its two stages (private to src/loop_spec*.cpp): the
// feedback lags from the measured m = y + n to z, and the PID elements from [z, r] to c, each
// element loop.hpp's Compensator with e = r - z.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/loop_spec.hpp"

namespace flightsim::detail {

struct SpecStages {
  Eigen::MatrixXd As, Bs, Cs, Ds;              // xs' = As xs + Bs m,  z = Cs xs + Ds m
  Eigen::MatrixXd Aj, Bjz, Bjr, Cj, Djz, Djr;  // xj' = Aj xj + Bjz z + Bjr r, c = Cj xj + ...
  std::vector<std::string> states;             // the lags, then the elements' states
  // Each element's integral: (its index among the elements' states, the control it drives).
  std::vector<std::pair<int, int>> integrals;
};

SpecStages MakeSpecStages(const LoopSpec& spec);

}  // namespace flightsim::detail
