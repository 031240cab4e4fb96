// Output signals on the command line: --output nz (and the others) in tf, freq and loop, and
// --outputs columns in the response CSV; each flag's errors name it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

const std::string kNavion = " " + Data("navion.yaml");

TEST(CliOutputSignalCommands, TfAndFreqTakeAnOutputSignal) {
  const CliResult tf = RunCli("tf" + kNavion + " --input elevator --output nz");
  ASSERT_EQ(tf.status, 0) << tf.err;
  EXPECT_NE(tf.out.find("nz / elevator (g per rad)"), std::string::npos) << tf.out;
  const CliResult sensor =
      RunCli("tf" + kNavion + " --input elevator --output nz_sensor --sensor-x 3 --json");
  ASSERT_EQ(sensor.status, 0) << sensor.err;
  EXPECT_NE(sensor.out.find("\"output\": \"nz_sensor\""), std::string::npos) << sensor.out;
  for (const char* output : {"gamma", "altitude"}) {
    const CliResult freq =
        RunCli("freq" + kNavion + " --input elevator --output " + std::string(output));
    EXPECT_EQ(freq.status, 0) << output << ": " << freq.err;
  }
  const CliResult ay = RunCli("freq" + kNavion + " --input rudder --output ay");
  EXPECT_EQ(ay.status, 0) << ay.err;
}

TEST(CliOutputSignalCommands, LoopClosesOnABlendOfNzAndPitchRate) {
  const CliResult r =
      RunCli("loop" + kNavion + " --input elevator --measure nz=1,q=0.5 --pid -0.05,-0.02,0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1*nz+0.5*q"), std::string::npos) << r.out;
  ExpectCliError("loop" + kNavion + " --input elevator --output nz --pid -0.05,0,0 --nonlinear", 1,
                 "--actuator-lag: the nonlinear loop on nz (which reads the deflection");
}

TEST(CliOutputSignalCommands, ErrorsNameTheFlag) {
  ExpectCliError("tf" + kNavion + " --input elevator --output nz --sensor-x 2", 1,
                 "--sensor-x: places the nz_sensor output; give --output nz_sensor (got nz)");
  ExpectCliError("tf" + kNavion + " --input aileron --output nz", 1,
                 "--input aileron and --output nz are decoupled");
  ExpectCliError("tf" + kNavion + " --input elevator --output flaps", 1,
                 "--output: unknown signal 'flaps'; legal: outputs u, w, q, theta, alpha, V, v, "
                 "p, r, phi, psi, beta, nz, nz_sensor, altitude, gamma, ay");
  ExpectCliError("tf " + Data("b747-derivatives.yaml") + " --input elevator --output nz", 1,
                 "is a stability-derivatives file; the output signals nz, nz_sensor");
  ExpectCliError("step" + kNavion + " --input elevator --amplitude 1 --outputs", 1,
                 "--outputs: adds the output-signal columns to the CSV; give --csv FILE");
  ExpectCliError("step" + kNavion + " --input elevator --amplitude 1 --csv - --sensor-x 1", 1,
                 "--sensor-x: places the nz_sensor column of --outputs; give --outputs");
}

TEST(CliOutputSignalCommands, ResponseCsvGetsTheOutputColumnsWithTheFlag) {
  const std::string step =
      "step" + kNavion + " --input elevator --amplitude 1 --start 0.5 --duration 1";
  const CliResult plain = RunCli(step + " --rate 10 --csv -");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const std::string header = plain.out.substr(0, plain.out.find('\n'));
  EXPECT_EQ(header,
            "t,x,y,z,u,v,w,p,q,r,phi,theta,psi,V,alpha,beta,altitude,elevator,aileron,rudder,"
            "throttle");
  const CliResult with = RunCli(step + " --rate 10 --csv - --outputs --sensor-x 2");
  ASSERT_EQ(with.status, 0) << with.err;
  EXPECT_EQ(with.out.substr(0, with.out.find('\n')), header + ",nz,nz_sensor,gamma,ay");
  // The interface's columns are the same numbers with and without the flag.
  const auto a = ParseCsv(plain.out), b = ParseCsv(with.out);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < a[k].size(); ++i) EXPECT_EQ(a[k][i], b[k][i]);
  // Level trim, before the step: nz = cos(theta0) along the body z axis (the trim's residual,
  // ~1e-9 g, and the CSV's 10 digits: 1e-8).
  EXPECT_NEAR(b[0][21], std::cos(b[0][11]), 1e-8);
  // The step at 0.5 s: nz jumps at once (the D term), before the states move.
  EXPECT_GT(b[5][21] - b[4][21], 1e-3);
  const CliResult compare = RunCli(step + " --rate 10 --csv - --outputs --compare");
  ASSERT_EQ(compare.status, 0) << compare.err;
  const std::string h = compare.out.substr(0, compare.out.find('\n'));
  EXPECT_EQ(h.substr(h.size() - 60), ",nz,nz_sensor,gamma,ay,lin_nz,lin_nz_sensor,lin_gamma,lin_ay")
      << h;
}

}  // namespace
}  // namespace flightsim::testing
