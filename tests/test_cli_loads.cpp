// flightsim loads end to end: the states file's keys reach the right fields, the answer is the
// dynamics' own loads, and a bad states file is one line naming the state and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/dynamics.hpp"

namespace flightsim::testing {
namespace {

std::string WriteStates(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "loads_" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

// One state of the docs' format at the ISA of `altitude` (so the dynamics' own path, which flies
// the ISA, gives the reference), every other field distinct so a swap of two shows.
std::string IsaState(double altitude) {
  const AtmosphereState<double> a = Isa(altitude);
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "{\"altitude\": %.17g, \"density_altitude\": %.17g, \"temperature\": %.17g, "
                "\"pressure\": %.17g, \"density\": %.17g, \"speed_of_sound\": %.17g, "
                "\"uvw\": [55.0, 2.0, 4.0], \"pqr\": [0.05, -0.02, 0.03], \"alphadot\": 0.04, "
                "\"elevator\": -0.03, \"aileron\": 0.02, \"rudder\": -0.01, \"throttle\": 0.7}",
                altitude, altitude, a.temperature, a.pressure, a.density, a.speed_of_sound);
  return buf;
}

std::vector<double> Numbers(const std::string& text) {
  static const std::regex number(R"([-+]?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
  std::vector<double> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

// The answer is the dynamics' loads at the same state (EvaluateLoads, the path the trim and the
// linearization take, the ISA at altitude = -z): aero + prop of the CLI against their sum.
TEST(CliLoads, EqualTheDynamicsLoadsAtTheIsa) {
  const std::string file = Data("cessna172.yaml");
  const std::string states =
      WriteStates("good", "{\"states\": [" + IsaState(1524.0) + ", " + IsaState(3000.0) + "]}");
  const CliResult r = RunCli("loads " + file + " --states " + states + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);  // one document, one line
  const std::size_t at = r.out.find("\"states\"");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::vector<double> v = Numbers(r.out.substr(at));
  ASSERT_EQ(v.size(), 2u * 12u) << r.out;  // per state: aero force, moment, prop force, moment
  const Aircraft ac = LoadAircraft(file).aircraft;
  for (int s = 0; s < 2; ++s) {
    StateVector<double> x = StateVector<double>::Zero();
    x[kZ] = -(s == 0 ? 1524.0 : 3000.0);
    x.segment<3>(kU) << 55.0, 2.0, 4.0;
    x.segment<3>(kP) << 0.05, -0.02, 0.03;
    ControlVector<double> u;
    u << -0.03, 0.02, -0.01, 0.7;
    const AeroLoads<double> ref = EvaluateLoads(ac, x, u, Environment{}, 0.04);
    for (int k = 0; k < 3; ++k) {
      const double* p = &v[12 * s];
      // JSON prints 12 significant digits: 1e-11 of the state's largest force or moment.
      const double force_tol = 1e-11 * ref.force_B.cwiseAbs().maxCoeff();
      const double moment_tol = 1e-11 * ref.moment_B.cwiseAbs().maxCoeff();
      EXPECT_NEAR(p[k] + p[6 + k], ref.force_B[k], force_tol) << "state " << s << " force " << k;
      EXPECT_NEAR(p[3 + k] + p[9 + k], ref.moment_B[k], moment_tol)
          << "state " << s << " moment " << k;
    }
  }
  // The table: a header line, the column names, two rows a state.
  const CliResult table = RunCli("loads " + file + " --states " + states);
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("2 states; body axes"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("aero"), std::string::npos);
  EXPECT_NE(table.out.find("prop"), std::string::npos);
  // --units imperial: lbf and lbf ft (1 lbf = 0.45359237 kg x 9.80665 m/s^2, 1 ft = 0.3048 m,
  // exact); the first state's aero Z and M, printed to 6 digits: 1e-5 relative.
  const CliResult imperial = RunCli("loads " + file + " --states " + states + " --units imperial");
  ASSERT_EQ(imperial.status, 0) << imperial.err;
  EXPECT_NE(imperial.out.find("forces lbf, moments lbf ft"), std::string::npos) << imperial.out;
  const std::size_t row = imperial.out.find("    0  aero");
  ASSERT_NE(row, std::string::npos) << imperial.out;
  const std::vector<double> w = Numbers(imperial.out.substr(row + 11));
  const double lbf = 0.45359237 * 9.80665;
  ASSERT_GE(w.size(), 6u);
  EXPECT_NEAR(w[2], v[2] / lbf, 1e-5 * std::abs(v[2] / lbf));
  EXPECT_NEAR(w[4], v[4] / (lbf * 0.3048), 1e-5 * std::abs(v[4] / (lbf * 0.3048)));
}

TEST(CliLoads, BadStatesFileIsOneLineNamingTheStateAndKey) {
  const std::string file = Data("cessna172.yaml");
  const std::string good = IsaState(1524.0);
  const auto states = [&](const std::string& name, const std::string& second) {
    return WriteStates(name, "{\"states\": [" + good + ", " + second + "]}");
  };
  const std::string negative =
      states("negative", Replace(good, "\"density\": 1.", "\"density\": -1."));
  const std::string unknown =
      states("unknown", Replace(good, "\"throttle\": 0.7", "\"thrott\": 0.7"));
  const std::string missing = states("missing", Replace(good, ", \"throttle\": 0.7", ""));
  const std::string repeated =
      states("repeated", Replace(good, "\"throttle\": 0.7", "\"throttle\": 0.7, \"rudder\": 0.1"));
  const std::string short_uvw = states("uvw", Replace(good, "[55.0, 2.0, 4.0]", "[55.0, 2.0]"));
  const std::string still = states("still", Replace(good, "[55.0, 2.0, 4.0]", "[0, 0, 0]"));
  const std::string empty = WriteStates("empty", "{\"states\": []}");
  const std::string not_json = WriteStates("garbage", "{\"states\": [1, 2");
  const CliErrorCase cases[] = {
      {"loads " + file + " --states " + negative, 1,
       negative + ":1: states[1].density: must be in (0, 10] kg/m^3, got -1."},
      {"loads " + file + " --states " + unknown, 1,
       "states[1].thrott: unknown key (did you mean 'throttle'?)"},
      {"loads " + file + " --states " + missing, 1, "states[1].throttle: required key is missing"},
      {"loads " + file + " --states " + repeated, 1, "states[1].rudder: duplicate key"},
      {"loads " + file + " --states " + short_uvw, 1,
       "states[1].uvw: expected a list of 3 numbers"},
      {"loads " + file + " --states " + still, 1, "states[1].uvw: must have a nonzero airspeed"},
      {"loads " + file + " --states " + empty, 1, "states: expected a non-empty list"},
      {"loads " + file + " --states " + not_json, 1, not_json},
      {"loads " + file + " --states " + ::testing::TempDir() + "no-such.json", 1, "no-such.json"},
      {"loads " + file + " --states " + ::testing::TempDir(), 1,
       "is a directory, expected a states file"},
      {"loads " + file, 1, "--states is required"},
      {"loads " + Data("b747-derivatives.yaml") + " --states " + negative, 1,
       "the aircraft has no `aerodynamics`"},
  };
  for (const CliErrorCase& c : cases) ExpectCliError(c.args, c.status, c.message);
}

// The library's own check names the API's fields (LoadsState::...), never a flag or a file key.
TEST(LoadsAt, NonPhysicalStateNamesTheField) {
  const Aircraft ac = LoadAircraft(Data("cessna172.yaml")).aircraft;
  LoadsState s;
  s.ambient = IsaAmbientAir(1000.0, Environment{});
  s.v_B << 50.0, 0.0, 2.0;
  EXPECT_NO_THROW(LoadsAt(ac, s));
  const auto message = [&ac](const LoadsState& bad) {
    try {
      LoadsAt(ac, bad);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  LoadsState bad = s;
  bad.ambient.density = 0.0;
  EXPECT_EQ(message(bad), "LoadsState::ambient.density must be finite and > 0, got 0");
  bad = s;
  bad.v_B.setZero();
  EXPECT_EQ(message(bad), "LoadsState::v_B must be finite with a nonzero airspeed");
  bad = s;
  bad.u[kRudder] = std::nan("");
  EXPECT_EQ(message(bad), "LoadsState::u must be finite");
}

}  // namespace
}  // namespace flightsim::testing
