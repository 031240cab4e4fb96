#include "flag_vocabulary.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <initializer_list>
#include <iterator>
#include <string_view>

namespace flightsim::cli {
namespace {

struct Word {
  std::string_view field;  // as the library writes it
  std::string_view flag;   // as the command line writes it
  // Whether a message's text is rewritten (false: a field a ReferenceConditionError names, too
  // common a word to replace in a sentence: "axes").
  bool in_text = true;
};

// Every API field a library message or a ReferenceConditionError names, with the flag that
// sets it. Longer fields first where one is the start of another (ModalFreeResponse(duration,
// rate) before its parts).
constexpr Word kVocabulary[] = {
    {"Condition::altitude", "--altitude"},
    {"Condition::density", "--altitude"},
    {"Condition::mach", "--mach"},
    {"Condition::speed", "--speed"},
    {"axes", "--axes body", false},
    {"TrimRequest::turn_rate", "--turn-rate"},
    {"TrimRequest::bank", "--bank"},
    {"TrimRequest::sideslip", "--sideslip"},
    {"TrimRequest::load_factor", "--load-factor"},
    {"Loading::cg_mac", "--cg"},
    {"Loading::mass", "--mass"},
    {"Loading::cg", "--cg"},
    {"TrimRequest::glide", "--glide"},
    {"TrimRequest::throttle", "--throttle"},
    {"OutputSignalsAt: sensor_x", "--sensor-x"},
    {"Condition::gamma", "--gamma"},
    {"SimulationOptions::duration", "--duration"},
    {"SimulationOptions::rate", "--rate"},
    {"IntegrationSpan::t_final", "--duration"},
    {"IntegrationSpan::rate", "--rate"},
    {"IntegratorOptions::rtol", "--rtol"},
    {"IntegratorOptions::atol", "--atol"},
    {"IntegratorOptions::method", "--method"},
    {"InputHistory::AddWind", "--wind"},
    {"SimulateLinear:", "--linear, --compare:"},
    {"StepInput(start)", "--start"},
    {"ImpulseInput(start)", "--start"},
    {"DoubletInput(start)", "--start"},
    {"ImpulseInput(width)", "--width"},
    {"DoubletInput(width)", "--width"},
    {"ModalFreeResponse(duration, rate)", "--duration/--rate"},
    {"ModalFreeResponse(duration)", "--duration"},
    {"ModalFreeResponse(rate)", "--rate"},
    {"LogSpace(w_min)", "--wmin"},
    {"LogSpace(w_max)", "--wmax"},
    {"LogSpace(points)", "--points"},
    {"SweepCg(h_begin, h_end, h_step)", "--cg"},
    {"MakeStateSpace(input)", "--input"},
    {"MakeStateSpace(output)", "--output"},
    {"OutputSignalBlock(input)", "--input"},
    {"OutputSignalBlock(output)", "--output"},
    {"LoopDesign::kp/ki/kd", "--pid"},
    {"LoopDesign::derivative_filter", "--derivative-filter"},
    {"LoopDesign::sensor_gain", "--sensor-gain"},
    {"LoopDesign::sensor_lag", "--sensor-lag"},
    {"LoopDesign::washout", "--washout"},
    {"LoopDesign::actuator_lag", "--actuator-lag"},
    {"LoopDesign::sign", "--sign"},
    {"MakeLoopPlant(measure): the gain of", "--measure: the gain of"},
    {"MakeLoopPlant(measure)", "--output/--measure"},
    {"SimulateClosedLoop(measure)", "--output/--measure"},
    {"OutputSignalBlockAt(measure)", "--output/--measure"},
    {"RegulatorResponsesOf(disturbance)", "--disturbance"},
    {"SimulateClosedLoop(reference)", "--reference"},
    {"ReferenceStep(amplitude)", "--reference"},
    {"SimulateClosedLoop(input)", "--input"},
};

// Alternatives the library names together because it cannot tell which one was set.
struct Alternatives {
  std::string_view fields;
  std::initializer_list<std::string_view> flags;
};
const Alternatives kAlternatives[] = {
    {"TrimRequest::bank/turn_rate/sideslip", {"--bank", "--turn-rate", "--sideslip"}},
};

bool Given(const CLI::App& app, std::string_view flag) {
  for (const CLI::App* command : app.get_subcommands()) {
    const CLI::Option* option = command->get_option_no_throw(std::string(flag));
    if (option && option->count() > 0) return true;
  }
  return false;
}

void ReplaceAll(std::string& s, std::string_view from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

}  // namespace

std::string InCliWords(const std::string& message, const CLI::App& app) {
  std::string s = message;
  for (const Alternatives& a : kAlternatives) {
    std::string given;
    for (std::string_view flag : a.flags)
      if (Given(app, flag)) given += (given.empty() ? "" : "/") + std::string(flag);
    if (given.empty()) ReplaceAll(s, std::string(a.fields) + ": ", "");
    ReplaceAll(s, a.fields, given);
  }
  for (const Word& w : kVocabulary)
    if (w.in_text) ReplaceAll(s, w.field, std::string(w.flag));
  return s;
}

std::string FlagOfField(const std::string& field) {
  for (const Word& w : kVocabulary)
    if (w.field == field) return std::string(w.flag);
  return field;
}

}  // namespace flightsim::cli
