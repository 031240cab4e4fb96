// The analysis facade (analysis.hpp) on the bundled aircraft: each call gives exactly what the
// lower-level calls it stands for give (the same arithmetic in the same order, so the
// comparisons are exact), whatever the aircraft's model kind; errors name API fields.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/flightsim.hpp"

namespace flightsim::testing {
namespace {

const Aircraft& Cruise747() { return testing::BundledAircraft("b747-cruise.yaml"); }
const Aircraft& Derivatives747() { return testing::BundledAircraft("b747-derivatives.yaml"); }

// The field a ReferenceConditionError names, or "" when f does not throw one.
template <typename F>
std::string RefusedField(F f) {
  try {
    f();
  } catch (const ReferenceConditionError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(e.field() + ": ", 0), 0u) << e.what();
    return e.field();
  }
  return "";
}

void ExpectSameModel(const LinearizedAircraft& a, const LinearizedAircraft& b) {
  EXPECT_EQ(a.axes, b.axes);
  EXPECT_EQ(a.longitudinal.A, b.longitudinal.A);
  EXPECT_EQ(a.longitudinal.B, b.longitudinal.B);
  EXPECT_EQ(a.lateral.A, b.lateral.A);
  EXPECT_EQ(a.lateral.B, b.lateral.B);
  ASSERT_EQ(a.A_full.has_value(), b.A_full.has_value());
  if (a.A_full) {
    EXPECT_EQ(*a.A_full, *b.A_full);
  }
}

void ExpectSameModes(const BlockModes& a, const BlockModes& b) {
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_EQ(a.modes[i].name, b.modes[i].name);
    EXPECT_EQ(a.modes[i].dimensional.eigenvalue, b.modes[i].dimensional.eigenvalue);
  }
}

TEST(Analysis, TrimAtABuildUpIsTheTrim) {
  TrimRequest request;
  request.bank = 20 * kDegToRad;
  const OperatingPoint op = TrimAt(Cruise747(), request);
  const TrimResult direct = Trim(Cruise747(), request);
  ASSERT_TRUE(op.trim);
  EXPECT_EQ(op.trim->x, direct.x);
  EXPECT_EQ(op.trim->u, direct.u);
  EXPECT_EQ(op.condition.speed, direct.condition.speed);
  // The start condition of a build-up is the file's.
  EXPECT_EQ(StartCondition(Cruise747()).speed, Cruise747().condition.speed);
}

TEST(Analysis, TrimAtADerivativeSetIsItsReferenceCondition) {
  const Aircraft& ac = Derivatives747();
  const StabilityDerivatives& sd = *ac.stability_derivatives;
  const OperatingPoint op = TrimAt(ac, TrimRequest{});
  EXPECT_FALSE(op.trim);
  EXPECT_EQ(op.condition.altitude, sd.altitude);
  EXPECT_EQ(op.condition.speed, sd.speed);
  const Condition start = StartCondition(ac);
  EXPECT_EQ(start.speed, sd.speed);
  EXPECT_EQ(start.density, sd.density);
  // The start condition asked for explicitly is the same request.
  TrimRequest same;
  same.condition = start;
  EXPECT_EQ(TrimAt(ac, same).condition.density, op.condition.density);
}

TEST(Analysis, ADerivativeSetRefusesOtherConditionsAndTrimsNamingTheField) {
  const Aircraft& ac = Derivatives747();
  auto with = [&](auto change) {
    TrimRequest r;
    r.condition = StartCondition(ac);
    change(r);
    return [&ac, r] { TrimAt(ac, r); };
  };
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.condition->altitude += 1000; })),
            "Condition::altitude");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.condition->density = 0.5; })),
            "Condition::density");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) {
              r.condition->speed.reset();
              r.condition->mach = 0.6;
            })),
            "Condition::mach");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.condition->speed = 200; })),
            "Condition::speed");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.condition->gamma = 0.05; })),
            "Condition::gamma");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.turn_rate = 0.01; })),
            "TrimRequest::turn_rate");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.bank = 0.3; })), "TrimRequest::bank");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.sideslip = 0.05; })), "TrimRequest::sideslip");
  EXPECT_EQ(RefusedField(with([](TrimRequest& r) { r.load_factor = 2; })),
            "TrimRequest::load_factor");
}

TEST(Analysis, LinearModelAtIsTheJacobianOrTheAnalyticModel) {
  const OperatingPoint op = TrimAt(Cruise747(), TrimRequest{});
  for (Axes axes : {Axes::kStability, Axes::kBody})
    ExpectSameModel(LinearModelAt(Cruise747(), op, axes), Linearize(Cruise747(), *op.trim, axes));

  const Aircraft& sd = Derivatives747();
  const OperatingPoint ref = TrimAt(sd, TrimRequest{});
  ExpectSameModel(LinearModelAt(sd, ref, Axes::kStability), AnalyticModel(sd));
  // The analytic model exists in stability axes only.
  EXPECT_EQ(RefusedField([&] { LinearModelAt(sd, ref, Axes::kBody); }), "axes");
  EXPECT_EQ(LinearModelAt(sd, ref, Axes::kBody, AxesRule::kModelsOwn).axes, Axes::kStability);
  // A build-up needs its trim.
  EXPECT_THROW(LinearModelAt(Cruise747(), OperatingPoint{op.condition, {}}, Axes::kBody),
               InputError);
}

TEST(Analysis, DerivativesAtAreComputedAtTheTrimOrTheFilesSet) {
  const OperatingPoint op = TrimAt(Cruise747(), TrimRequest{});
  EXPECT_EQ(DerivativesAt(Cruise747(), op).nondimensional.Cma,
            ComputeStabilityDerivatives(Cruise747(), *op.trim).nondimensional.Cma);
  const Aircraft& sd = Derivatives747();
  EXPECT_EQ(DerivativesAt(sd, TrimAt(sd, TrimRequest{})).dimensional.Mq,
            FileStabilityDerivatives(sd).dimensional.Mq);
}

TEST(Analysis, AnalyzeModesOfBothKinds) {
  const OperatingPoint op = TrimAt(Cruise747(), TrimRequest{});
  const ModesAnalysis a = AnalyzeModes(Cruise747(), op, Axes::kStability);
  const AircraftModes direct = Modes(Linearize(Cruise747(), *op.trim, Axes::kStability));
  ExpectSameModes(a.modes.longitudinal, direct.longitudinal);
  ExpectSameModes(a.modes.lateral, direct.lateral);
  ASSERT_TRUE(a.derivatives && a.n_alpha);
  EXPECT_FALSE(a.longitudinal_approximations.empty());
  EXPECT_FALSE(a.lateral_approximations.empty());
  // n_alpha = CL_alpha / Cw0 with CL_alpha = -Cza - CD0: Etkin's 747 (Table 6.5, the values of
  // b747-derivatives.yaml) gives (4.920 - 0.043) / 0.654 = 7.457 per rad. The build-up file's
  // derivatives, computed at its trim, reproduce Etkin's to the 3-4 digits they are given in:
  // 0.1% relative.
  const double etkin = (4.920 - 0.043) / 0.654;
  EXPECT_NEAR(*a.n_alpha, etkin, 1e-3 * etkin);

  const Aircraft& sd = Derivatives747();
  const ModesAnalysis b = AnalyzeModes(sd, TrimAt(sd, TrimRequest{}), Axes::kBody);
  EXPECT_FALSE(b.trim);
  EXPECT_EQ(b.linear.axes, Axes::kStability);  // the derivative set's own axes
  const AircraftModes analytic = Modes(AnalyticModel(sd));
  ExpectSameModes(b.modes.longitudinal, analytic.longitudinal);
  ExpectSameModes(b.modes.lateral, analytic.lateral);
  EXPECT_EQ(b.derivatives->Cma, sd.stability_derivatives->Cma);
}

TEST(Analysis, AnalyzeModesRefusesACoupledTrim) {
  TrimRequest bank;
  bank.bank = 30 * kDegToRad;
  EXPECT_THROW(AnalyzeModes(Cruise747(), TrimAt(Cruise747(), bank), Axes::kStability),
               CoupledFlightError);
}

TEST(Analysis, SimulateResponseRunsTheModelsOfTheOperatingPoint) {
  const OperatingPoint op = TrimAt(Cruise747(), TrimRequest{});
  ResponseRequest request;
  request.inputs = StepInput(kElevator, -0.5 * kDegToRad, 0.0);
  request.options.duration = 5;
  request.linear = true;  // and nonlinear: the comparison
  const ResponseRuns runs = SimulateResponse(Cruise747(), op, request);
  ASSERT_TRUE(runs.nonlinear && runs.linear);
  EXPECT_EQ(runs.nonlinear->trajectory.t, runs.linear->trajectory.t);
  const SimulationResult linear =
      SimulateLinear(Cruise747(), *op.trim, Linearize(Cruise747(), *op.trim, Axes::kBody),
                     request.inputs, request.options);
  EXPECT_EQ(runs.linear->trajectory.x, linear.trajectory.x);

  const Aircraft& sd = Derivatives747();
  const OperatingPoint ref = TrimAt(sd, TrimRequest{});
  EXPECT_THROW(
      {
        try {
          SimulateResponse(sd, ref, request);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("ResponseRequest::nonlinear"), std::string::npos);
          throw;
        }
      },
      InputError);
  request.nonlinear = false;
  const ResponseRuns reference = SimulateResponse(sd, ref, request);
  EXPECT_FALSE(reference.nonlinear);
  EXPECT_EQ(reference.start.x, ReferenceTrim(AnalyticFullModel(sd), ref.condition).x);
}

TEST(Analysis, LoopPlantAtMeasuresInBodyAxes) {
  const OperatingPoint op = TrimAt(Cruise747(), TrimRequest{});
  const LoopPlant plant = LoopPlantAt(Cruise747(), op, "elevator", {{"theta", 1.0}});
  const LoopPlant direct =
      MakeLoopPlant(Linearize(Cruise747(), *op.trim, Axes::kBody), "elevator", {{"theta", 1.0}});
  EXPECT_EQ(plant.block.A, direct.block.A);
  EXPECT_EQ(plant.block.C, direct.block.C);
}

SweepRequest Grid() {
  SweepRequest r;
  r.base = StartCondition(Cruise747());
  r.altitudes = {0, 6000, 12000};
  r.speeds = {200, 260};
  return r;
}

TEST(Analysis, SweepInGridOrderWithAFailingPoint) {
  std::vector<SweepPoint> points;
  Sweep(Cruise747(), Grid(), [&](const SweepPoint& p) { points.push_back(p); });
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[1].altitude, 0);
  EXPECT_EQ(*points[1].speed, 260);
  EXPECT_EQ(points[2].altitude, 6000);
  // 260 m/s at sea level needs more thrust than the 747 has (README's sweep example).
  EXPECT_FALSE(points[1].modes);
  EXPECT_FALSE(points[1].error.empty());
  ASSERT_TRUE(points[1].condition);
  // Each point is TrimAt and the modes at its condition.
  const SweepPoint& p = points[4];
  ASSERT_TRUE(p.modes && p.trim);
  TrimRequest at;
  at.condition = Grid().base;
  at.condition->altitude = 12000;
  at.condition->density.reset();  // a sweep point is at its ISA altitude
  at.condition->speed = 200;
  const OperatingPoint op = TrimAt(Cruise747(), at);
  EXPECT_EQ(p.trim->x, op.trim->x);
  ExpectSameModes(p.modes->lateral,
                  Modes(LinearModelAt(Cruise747(), op, Axes::kStability)).lateral);
}

TEST(Analysis, SweepThreadsAreCappedAndDoNotChangeTheResult) {
  std::vector<SweepPoint> one, many;
  SweepRequest r = Grid();
  r.threads = 1;
  Sweep(Cruise747(), r, [&](const SweepPoint& p) { one.push_back(p); });
  r.threads = 200;  // more than any machine here: capped to the cores
  Sweep(Cruise747(), r, [&](const SweepPoint& p) { many.push_back(p); });
  ASSERT_EQ(one.size(), many.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].error, many[i].error);
    if (one[i].trim) {
      EXPECT_EQ(one[i].trim->x, many[i].trim->x);
    }
  }
}

TEST(Analysis, SweepStopsCleanlyWhenTheSinkThrows) {
  // Past one batch (64 points a thread), so the exception leaves between batches with the
  // workers joined; an unjoined thread would end the test binary in std::terminate.
  SweepRequest r;
  r.base = StartCondition(Cruise747());
  r.altitudes = {9000};
  for (int i = 0; i < 300; ++i) r.speeds.push_back(200 + 0.1 * i);
  int seen = 0;
  EXPECT_THROW(Sweep(Cruise747(), r,
                     [&](const SweepPoint&) {
                       if (++seen == 3) throw std::runtime_error("sink full");
                     }),
               std::runtime_error);
  EXPECT_EQ(seen, 3);
}

TEST(Analysis, SweepRefusesWhatItCannotDo) {
  auto message = [](const Aircraft& ac, const SweepRequest& r) {
    try {
      Sweep(ac, r, [](const SweepPoint&) {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SweepRequest big = Grid();
  big.altitudes.assign(kMaxSweepPoints / 2 + 1, 1000.0);
  EXPECT_NE(message(Cruise747(), big).find("SweepRequest::altitudes"), std::string::npos);
  SweepRequest both = Grid();
  both.machs = {0.6};
  EXPECT_NE(message(Cruise747(), both).find("SweepRequest::speeds and ::machs"), std::string::npos);
  EXPECT_NE(message(Derivatives747(), Grid()).find("needs `aerodynamics`"), std::string::npos);
}

}  // namespace
}  // namespace flightsim::testing
