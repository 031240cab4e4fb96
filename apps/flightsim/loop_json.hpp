// The JSON fields of a loop's headline margins, shared by `loop` and `loop --spec`.
#pragma once

#include <optional>

#include "flightsim/loop.hpp"
#include "json.hpp"

namespace flightsim::cli {

// gain_margin_db, phase_crossover, phase_margin_deg, gain_crossover (null: no crossover).
inline void WriteHeadlineMargins(JsonWriter& json, const StabilityMargins& m) {
  const auto gm = [&](double PhaseCrossover::*f) {
    return m.gain_margin ? std::optional<double>((*m.gain_margin).*f) : std::nullopt;
  };
  const auto pm = [&](double GainCrossover::*f) {
    return m.phase_margin ? std::optional<double>((*m.phase_margin).*f) : std::nullopt;
  };
  json.Field("gain_margin_db", gm(&PhaseCrossover::gain_margin_db))
      .Field("phase_crossover", gm(&PhaseCrossover::frequency))
      .Field("phase_margin_deg", pm(&GainCrossover::phase_margin_deg))
      .Field("gain_crossover", pm(&GainCrossover::frequency));
}

}  // namespace flightsim::cli
