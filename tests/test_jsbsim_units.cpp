// JSBSim's unit attributes to SI (src/jsbsim_units.hpp) against hand values. JSBSim's factors
// are from its convert table (FGXMLElement.cpp, Element::Element); the SI ones are the exact
// definitions (NIST SP 811 B.8: 1 ft = 0.3048 m, 1 in = 0.0254 m, 1 lb = 0.45359237 kg,
// 1 lbf = 4.4482216152605 N). Where JSBSim's factor is rounded (1 M = 3.2808399 FT, 1 N =
// 0.22482 LBS, 1 SLUG = 14.59390 KG, 1 KG*M2 = 1/1.35594 SLUG*FT2) the expected value is
// JSBSim's, worked out by hand below, not the exact conversion: flightsim must hold what JSBSim
// holds. Tolerances are relative 1e-14, a few ulps of the double products.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "../src/jsbsim_units.hpp"
#include "../src/xml_tree.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::jsbsim {
namespace {

constexpr double kRel = 1e-14;

std::unique_ptr<xml::Element> Parse(const std::string& text) {
  return xml::ReadTree(text, "t.xml");
}

double Value(const std::string& text, Quantity q) { return ValueInSi(*Parse(text), q, "t.xml"); }

void ExpectNear(double got, double want) { EXPECT_NEAR(got, want, kRel * std::fabs(want)); }

TEST(JsbsimUnits, ValueWithoutUnitIsInTheReadersInternalUnit) {
  ExpectNear(Value("<wingspan>35.8</wingspan>", Quantity::kLengthFt), 35.8 * 0.3048);
  ExpectNear(Value("<x>100</x>", Quantity::kLengthIn), 2.54);
  ExpectNear(Value("<emptywt>1000</emptywt>", Quantity::kWeight), 453.59237);
  ExpectNear(Value("<milthrust>1</milthrust>", Quantity::kForce), 4.4482216152605);
  // 1 slug ft^2 = (4.4482216152605 / 0.3048) kg x 0.3048^2 m^2 = 1.3558179483314 kg m^2
  ExpectNear(Value("<ixx>1</ixx>", Quantity::kInertia), 1.3558179483314003);
  // JSBSim's horsepower is 550 ft lbf/s (FGJSBBase::hptoftlbssec): 745.6998715822702 W
  ExpectNear(Value("<maxhp>1</maxhp>", Quantity::kPowerHp), 745.6998715822702);
  ExpectNear(Value("<minmp>10</minmp>", Quantity::kPressureInHg), 33863.8);  // inhgtopa
}

TEST(JsbsimUnits, UnitAttributeUsesJsbsimsFactors) {
  // 10 M = 32.808399 FT (JSBSim), x 0.3048 = 10.0000000152 m (exactly 10 in SI).
  ExpectNear(Value("<wingspan unit=\"M\">10</wingspan>", Quantity::kLengthFt), 10.0000000152);
  ExpectNear(Value("<chord unit=\"IN\">60</chord>", Quantity::kLengthFt), 5.0 * 0.3048);
  ExpectNear(Value("<wingarea unit=\"M2\">1</wingarea>", Quantity::kArea),
             3.2808399 * 3.2808399 * 0.3048 * 0.3048);
  ExpectNear(Value("<x unit=\"FT\">2</x>", Quantity::kLengthIn), 24 * 0.0254);
  // 1000 N = 224.82 LBS (JSBSim's 0.22482) = 1000.0491835 N.
  ExpectNear(Value("<milthrust unit=\"N\">1000</milthrust>", Quantity::kForce), 1000.0491835428655);
  ExpectNear(Value("<weight unit=\"KG\">75</weight>", Quantity::kWeight), 75.0);
  // 1 SLUG = 14.59390 KG in JSBSim's table (14.5939029 exactly).
  ExpectNear(Value("<weight unit=\"SLUG\">1</weight>", Quantity::kWeight), 14.5939);
  // 1 KG*M2 = 1/1.35594 SLUG*FT2 = 0.99990998741 kg m^2.
  ExpectNear(Value("<ixx unit=\"KG*M2\">1</ixx>", Quantity::kInertia), 0.9999099874119802);
  ExpectNear(Value("<wing_incidence unit=\"DEG\">90</wing_incidence>", Quantity::kAngleRad),
             std::acos(-1.0) / 2);
  // 1000 WATTS = 1.341022 HP (JSBSim) = 1000.0000668 W with the 550 ft lbf/s horsepower.
  ExpectNear(Value("<maxhp unit=\"WATTS\">1000</maxhp>", Quantity::kPowerHp), 1000.0000668110052);
  ExpectNear(Value("<power unit=\"HP\">1</power>", Quantity::kPowerWatts), 1.0 / 0.001341022);
  ExpectNear(Value("<static-fmep unit=\"INHG\">1</static-fmep>", Quantity::kPressurePa), 3386.0);
}

TEST(JsbsimUnits, TripletReadsXyzOrRollPitchYawWithTheUnitOnTheParent) {
  const auto loc = Parse("<location unit=\"M\"><x>1</x><z>-2</z></location>");
  const Vector3<double> r = LocationInSi(*loc, "t.xml");
  ExpectNear(r.x(), 3.2808399 * 12 * 0.0254);
  EXPECT_EQ(r.y(), 0.0);  // missing: 0, as FindElementTripletConvertTo
  ExpectNear(r.z(), -2 * 3.2808399 * 12 * 0.0254);
  const auto orient =
      Parse("<orient unit=\"DEG\"><roll>0</roll><pitch>2</pitch><yaw>-3</yaw></orient>");
  const Vector3<double> a = TripletInSi(*orient, Quantity::kAngleRad, "t.xml");
  const double deg = std::acos(-1.0) / 180;
  EXPECT_EQ(a.x(), 0.0);
  ExpectNear(a.y(), 2 * deg);
  ExpectNear(a.z(), -3 * deg);
}

TEST(JsbsimUnits, StructuralToBodyAxes) {
  // x aft, y right, z up -> x forward, y right, z down, from the CG.
  const Vector3<double> b = BodyFromStructural({3.0, 1.0, 0.5}, {2.0, 0.0, 1.0});
  EXPECT_EQ(b, Vector3<double>(-1.0, 1.0, 0.5));
}

TEST(JsbsimUnits, UnknownUnitIsOneLineNamingFileLineElementAndTheKnownUnits) {
  const auto doc = Parse("<metrics>\n<wingspan unit=\"YD\">10</wingspan></metrics>");
  try {
    ValueInSi(*doc->Child("wingspan"), Quantity::kLengthFt, "t.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "t.xml:2: wingspan: unit 'YD' is not a length unit JSBSim knows (known: FT, M, "
                 "CM, KM, IN)");
  }
}

TEST(JsbsimUnits, UnitJsbsimCannotConvertToTheInternalUnitIsRefused) {
  // JSBSim has CM -> FT but no CM -> IN: a location in CM fails in JSBSim too.
  EXPECT_THROW(LocationInSi(*Parse("<location unit=\"CM\"><x>1</x></location>"), "t.xml"),
               InputError);
  // Units are case-sensitive in JSBSim's table.
  EXPECT_THROW(Value("<x unit=\"in\">1</x>", Quantity::kLengthIn), InputError);
}

TEST(JsbsimUnits, TextThatIsNotOneNumberIsRefused) {
  EXPECT_THROW(Value("<wingspan>ten</wingspan>", Quantity::kLengthFt), InputError);
  EXPECT_THROW(Value("<wingspan>1 2</wingspan>", Quantity::kLengthFt), InputError);
  EXPECT_THROW(Value("<wingspan></wingspan>", Quantity::kLengthFt), InputError);
}

}  // namespace
}  // namespace flightsim::jsbsim
