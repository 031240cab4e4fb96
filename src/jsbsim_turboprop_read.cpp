// JSBSim's <turboprop_engine>: FGTurboProp::Load (src/jsbsim_turboprop_read.hpp).
#include "jsbsim_turboprop_read.hpp"

#include <vector>

#include "jsbsim_engine_elements.hpp"

namespace flightsim::jsbsim {
namespace {

// EnginePowerVC: a <function name="EnginePowerVC"> holding one <table>, or (deprecated in JSBSim)
// a <table name="EnginePowerVC">, of atmosphere/P-psf and velocities/ve-kts.
void ReadPowerVc(const xml::Element& e, const std::string& file, TurbopropEngine* t) {
  const xml::Element* table = nullptr;
  for (const auto& c : e.children) {
    const std::string* name = c->Attribute("name");
    if (c->name != "function" || name == nullptr || *name != "EnginePowerVC") continue;
    for (const auto& f : c->children) {
      if (f->name == "description") continue;
      if (f->name != "table" || table != nullptr)
        Fail(file, *f,
             "flightsim reads an EnginePowerVC function that is one <table> of atmosphere/P-psf "
             "and velocities/ve-kts, not <" +
                 f->name + ">");
      table = f.get();
    }
    if (table == nullptr) Fail(file, *c, "holds no <table>");
    break;
  }
  if (table == nullptr) table = NamedTable(e, "EnginePowerVC");
  // JSBSim dereferences EnginePowerVC unchecked (FGTurboProp::Run)
  if (table == nullptr) Fail(file, e, "no EnginePowerVC function or table");
  std::vector<const xml::Element*> vars(2, nullptr);  // row, column
  for (const auto& c : table->children) {
    if (c->name != "independentVar") continue;
    const std::string* lookup = c->Attribute("lookup");
    const std::size_t k = lookup != nullptr && *lookup == "column" ? 1 : 0;
    if ((lookup != nullptr && *lookup != "row" && *lookup != "column") || vars[k] != nullptr)
      Fail(file, *c,
           "EnginePowerVC: flightsim reads a table of one or two variables (row, column)");
    vars[k] = c.get();
  }
  if (vars[0] == nullptr) Fail(file, *table, "EnginePowerVC needs an independentVar");
  for (const xml::Element* v : vars) {
    if (v == nullptr) continue;
    const std::string property = xml::Trim(v->text);
    if (property == "atmosphere/P-psf") {
      t->power_vc_inputs.push_back(TurbopropPowerInput::kPressurePsf);
    } else if (property == "velocities/ve-kts") {
      t->power_vc_inputs.push_back(TurbopropPowerInput::kVeKts);
    } else {
      Fail(file, *v,
           "property '" + property +
               "': flightsim's EnginePowerVC reads atmosphere/P-psf and velocities/ve-kts only");
    }
  }
  t->power_vc = ReadGrid(*table, file, "EnginePowerVC", t->power_vc_inputs.size());
}

}  // namespace

TurbopropEngine ReadTurboprop(const xml::Element& e, const std::string& file) {
  TurbopropEngine t;
  // FGTurboProp::Load reads every number without a unit conversion (FindElementValueAsNumber):
  // maxpower in hp, ielumaxtorque in ft lbf, whatever their unit attribute says.
  t.idle_n1 = Plain(e, "idlen1", t.idle_n1, file);
  t.max_n1 = Plain(e, "maxn1", t.max_n1, file);
  if (e.Child("maxpower") == nullptr)
    Fail(file, e, "no <maxpower> (hp; JSBSim leaves the engine's power cap undefined without one)");
  t.max_power_hp = Plain(e, "maxpower", 0.0, file);
  if (!(t.max_power_hp > 0.0)) Fail(file, *e.Child("maxpower"), "must be > 0 hp");
  if (!(t.max_n1 > t.idle_n1))
    Fail(file, e.Child("maxn1") ? *e.Child("maxn1") : e, "maxn1 must be > idlen1");
  t.ielu_max_torque_ftlbf = Plain(e, "ielumaxtorque", t.ielu_max_torque_ftlbf, file);
  ReadPowerVc(e, file, &t);
  const xml::Element* rpm_n1 = NamedTable(e, "EnginePowerRPM_N1");
  // JSBSim dereferences EnginePowerRPM_N1 unchecked (FGTurboProp::Run)
  if (rpm_n1 == nullptr) Fail(file, e, "no <table name=\"EnginePowerRPM_N1\">");
  t.power_rpm_n1 = ReadGrid(*rpm_n1, file, "EnginePowerRPM_N1", 2);
  return t;
}

}  // namespace flightsim::jsbsim
