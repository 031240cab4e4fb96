// JSBSim's flight-control components at their steady state (what FGFCS's components give when
// their inputs have been held long enough), compiled to the flat program: each as its Run()
// in src/models/flight_control/*.cpp computes it (JSBSim 1.3.1; master agrees), with the
// dynamics of filters, kinematic travel and actuators settled:
//   a lag passes its input; a lead-lag (c1 s + c2)/(c3 s + c4) and a second-order filter
//   (c1 s^2 + c2 s + c3)/(c4 s^2 + c5 s + c6) give their DC gains c2/c4 and c3/c6; a washout
//   gives 0; a kinematic component its input scaled and constrained to its travel; an actuator
//   its input through its dead band and bias; a <delay> changes nothing. An integrator, a PID
//   and a filter with a pole at 0 have no steady state: refused.
#include <functional>
#include <utility>
#include <vector>

#include "jsbsim_program_emit.hpp"

namespace flightsim::jsbsim::detail {

using daveml::Op;

namespace {

class ComponentCompiler {
 public:
  ComponentCompiler(Registry& registry, const Element& c, const std::string& file)
      : c_(c), file_(file), e_(registry, file) {
    for (const auto& child : c.children)
      if (child->name == "input") inputs_.push_back(child.get());
  }

  // Pushes the component's output.
  void Output() {
    const std::string& type = c_.name;
    if (type == "fcs_function") {
      FcsFunction();
    } else if (type == "summer") {
      Summer();
    } else if (type == "pure_gain" || type == "scheduled_gain" || type == "aerosurface_scale") {
      Gain();
    } else if (type == "switch") {
      Switch();
    } else if (type == "kinematic") {
      Kinematic();
    } else if (type == "lag_filter") {
      OneInput();
      Input();
    } else if (type == "lead_lag_filter") {
      DcGain("c2", "c4");
    } else if (type == "second_order_filter") {
      DcGain("c3", "c6");
    } else if (type == "washout_filter") {
      OneInput();
      e_.Push(0.0);
    } else if (type == "deadband") {
      DeadBand();
    } else if (type == "actuator") {
      Actuator();
    } else if (type == "integrator" || type == "pid") {
      Fail(c_, "<" + type + "> has no steady state (flightsim evaluates the FCS at rest)");
    } else {
      Fail(c_, "flight-control component not supported by flightsim at steady state");
    }
    Clip();
  }

  Emitter& emitter() { return e_; }

 private:
  [[noreturn]] void Fail(const Element& e, const std::string& what) const {
    detail::Fail(file_, e, what);
  }

  // CheckInputNodes(1, 1, element).
  void OneInput() const {
    if (inputs_.size() != 1)
      Fail(c_, "has " + std::to_string(inputs_.size()) + " <input>, JSBSim takes exactly 1");
  }
  void Input(std::size_t i = 0) { e_.Property(*inputs_[i], inputs_[i]->text); }

  const Element& Required(const Element& e, const char* name) const {
    const Element* child = e.Child(name);
    if (child == nullptr) Fail(e, std::string("<") + name + "> missing");
    return *child;
  }
  double Number(const Element& e, const char* name) const {
    return NumberOf(file_, Required(e, name));
  }
  // A <gain>, <c1>, <min>, ...: a number or a property (FGParameterValue).
  void ParameterOf(const Element& e) { e_.Parameter(e, e.text); }

  // FGFCSFunction::Run: the function's value, times the input when there is one.
  void FcsFunction() {
    e_.FunctionBody(Required(c_, "function"));
    if (!inputs_.empty()) {
      Input();
      e_.Emit(Op::kMul, -1);
    }
  }

  // FGSummer::Run: the inputs' sum plus the bias.
  void Summer() {
    e_.Push(0.0);
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      Input(i);
      e_.Emit(Op::kAdd, -1);
    }
    if (const Element* bias = c_.Child("bias")) {
      e_.Push(NumberOf(file_, *bias));
      e_.Emit(Op::kAdd, -1);
    }
  }

  // FGGain::Run.
  void Gain() {
    OneInput();
    const Element* gain = c_.Child("gain");
    auto push_gain = [&] {
      if (gain != nullptr)
        ParameterOf(*gain);
      else
        e_.Push(1.0);
    };
    if (c_.name == "pure_gain") {  // Gain * Input
      push_gain();
      Input();
      e_.Emit(Op::kMul, -1);
    } else if (c_.name == "scheduled_gain") {  // Gain * SchedGain * Input
      push_gain();
      e_.Table(Required(c_, "table"));
      e_.Emit(Op::kMul, -1);
      Input();
      e_.Emit(Op::kMul, -1);
    } else {
      AerosurfaceScale();
      push_gain();
      e_.Emit(Op::kMul, -1);
    }
  }

  void AerosurfaceScale() {
    double in_min = -1.0, in_max = 1.0;
    if (const Element* domain = c_.Child("domain"))
      if (domain->Child("min") != nullptr && domain->Child("max") != nullptr) {
        in_max = Number(*domain, "max");
        in_min = Number(*domain, "min");
      }
    const Element& range = Required(c_, "range");
    const double out_max = Number(range, "max");
    const double out_min = Number(range, "min");
    bool zero_centered = true;
    if (const Element* z = c_.Child("zero_centered")) {
      const std::string v = xml::Trim(z->text);
      zero_centered = !(v == "0" || v == "false");
    }
    if (!zero_centered) {  // OutMin + ((Input - InMin) / (InMax - InMin)) * (OutMax - OutMin)
      e_.Push(out_min);
      Input();
      e_.Push(in_min);
      e_.Emit(Op::kSub, -1);
      e_.Push(in_max - in_min);
      e_.Emit(Op::kDiv, -1);
      e_.Push(out_max - out_min);
      e_.Emit(Op::kMul, -1);
      e_.Emit(Op::kAdd, -1);
      return;
    }
    // 0 at 0, (Input / InMax) * OutMax above, (Input / InMin) * OutMin below: branches on
    // the input, the derivative one-sided at 0.
    const int base = e_.depth();
    std::vector<int> exits;
    Input();
    e_.Push(0.0);
    e_.Emit(Op::kEq, -1);
    const int nonzero = e_.Here();
    e_.Emit(Op::kJumpIfFalse, -1);
    e_.Push(0.0);
    exits.push_back(e_.Here());
    e_.Emit(Op::kJump, 0);
    e_.set_depth(base);
    e_.Patch(nonzero, e_.Here());
    Input();
    e_.Push(0.0);
    e_.Emit(Op::kGt, -1);
    const int negative = e_.Here();
    e_.Emit(Op::kJumpIfFalse, -1);
    Input();
    e_.Push(in_max);
    e_.Emit(Op::kDiv, -1);
    e_.Push(out_max);
    e_.Emit(Op::kMul, -1);
    exits.push_back(e_.Here());
    e_.Emit(Op::kJump, 0);
    e_.set_depth(base);
    e_.Patch(negative, e_.Here());
    Input();
    e_.Push(in_min);
    e_.Emit(Op::kDiv, -1);
    e_.Push(out_min);
    e_.Emit(Op::kMul, -1);
    for (const int x : exits) e_.Patch(x, e_.Here());
  }

  // FGCondition::Evaluate as 0 or 1: "PROPERTY OP VALUE" lines and nested conditions of the
  // same element name, all of them (logic="AND", the default: their product) or any (OR:
  // their sum > 0).
  void Condition(const Element& test) {
    const std::string* logic = test.Attribute("logic");
    if (logic != nullptr && *logic != "AND" && *logic != "OR")
      Fail(test, "logic '" + *logic + "' is not AND or OR");
    const bool all = logic == nullptr || *logic == "AND";
    int terms = 0;
    auto combine = [&] {
      if (++terms > 1) e_.Emit(all ? Op::kMul : Op::kAdd, -1);
    };
    std::size_t start = 0;
    while (start < test.text.size()) {
      std::size_t end = test.text.find('\n', start);
      if (end == std::string::npos) end = test.text.size();
      const std::string line = xml::Trim(std::string_view(test.text).substr(start, end - start));
      start = end + 1;
      if (line.empty()) continue;
      Comparison(test, line);
      combine();
    }
    for (const auto& nested : test.children) {
      if (nested->name != test.name) Fail(*nested, "not a condition inside <" + test.name + ">");
      Condition(*nested);
      combine();
    }
    if (terms == 0) Fail(test, "empty condition");
    if (!all) {
      e_.Push(0.0);
      e_.Emit(Op::kGt, -1);
    }
  }

  // "PROPERTY OP VALUE" (FGCondition's second constructor): the property (a sign allowed), a
  // comparison of its table, a number or a property.
  void Comparison(const Element& at, const std::string& line) {
    std::vector<std::string> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
    if (tokens.size() != 3)
      Fail(at, "condition '" + line + "' has " + std::to_string(tokens.size()) +
                   " words, needs 3 (property, comparison, value)");
    struct Comparisons {
      const char* a;
      const char* b;
      const char* c;
      Op op;
    };
    constexpr Comparisons kComparisons[] = {
        {"==", "EQ", "eq", Op::kEq}, {"!=", "NE", "ne", Op::kNe}, {">", "GT", "gt", Op::kGt},
        {">=", "GE", "ge", Op::kGe}, {"<", "LT", "lt", Op::kLt},  {"<=", "LE", "le", Op::kLe},
    };
    const std::string& op = tokens[1];
    for (const Comparisons& k : kComparisons) {
      if (op != k.a && op != k.b && op != k.c) continue;
      e_.Property(at, tokens[0]);
      e_.Parameter(at, tokens[2]);
      e_.Emit(k.op, -1);
      return;
    }
    Fail(at, "comparison '" + op + "' is not one of == != > >= < <= (or EQ NE GT GE LT LE)");
  }

  // FGSwitch::Run: the value of the first test that passes, else the default's (else 0).
  void Switch() {
    const Element* fallback = nullptr;
    std::vector<int> exits;
    const int base = e_.depth();
    for (const auto& child : c_.children) {
      const Element& t = *child;
      if (t.name == "default") {
        if (fallback != nullptr) Fail(t, "second <default>");
        fallback = &t;
        continue;
      }
      if (t.name != "test") continue;
      Condition(t);
      const int fail = e_.Here();
      e_.Emit(Op::kJumpIfFalse, -1);
      TestValue(t);
      exits.push_back(e_.Here());
      e_.Emit(Op::kJump, 0);
      e_.set_depth(base);
      e_.Patch(fail, e_.Here());
    }
    if (fallback != nullptr)
      TestValue(*fallback);
    else
      e_.Push(0.0);
    for (const int x : exits) e_.Patch(x, e_.Here());
  }
  void TestValue(const Element& t) {
    const std::string* value = t.Attribute("value");
    if (value == nullptr || xml::Trim(*value).empty()) Fail(t, "value missing");
    e_.Parameter(t, *value);
  }

  // FGKinemat::Run in trim (Output = Input): the input times the last detent (unless
  // <noscale/>), constrained to the first and last detents.
  void Kinematic() {
    OneInput();
    const Element& traverse = Required(c_, "traverse");
    std::vector<double> detents;
    for (const auto& s : traverse.children)
      if (s->name == "setting") detents.push_back(Number(*s, "position"));
    if (detents.size() <= 1) Fail(traverse, "needs more than 1 <setting>");
    Input();
    if (c_.Child("noscale") == nullptr) {
      e_.Push(detents.back());
      e_.Emit(Op::kMul, -1);
    }
    e_.Emit(Op::kClamp, 0, 0, detents.front(), detents.back());
  }

  // The DC gain of a filter, numerator / denominator coefficient, times the input.
  void DcGain(const char* numerator, const char* denominator) {
    OneInput();
    const Element& den = Required(c_, denominator);
    if (const std::optional<double> x = xml::ParseNumber(xml::Trim(den.text)); x && *x == 0.0)
      Fail(den, "is 0: a pole at 0 (an integrator) has no steady state");
    Input();
    ParameterOf(Required(c_, numerator));
    e_.Emit(Op::kMul, -1);
    ParameterOf(den);
    e_.Emit(Op::kDiv, -1);
  }

  // 0 inside [-w/2, w/2], the input less w/2 beyond, times a gain (FGDeadBand::Run,
  // FGActuator::Deadband). `push_input` and `push_half` push the input and w/2.
  void DeadBandOf(const std::function<void()>& push_input, const std::function<void()>& push_half,
                  double gain) {
    const int base = e_.depth();
    std::vector<int> exits;
    for (const bool below : {true, false}) {
      push_input();
      push_half();
      if (below) e_.Emit(Op::kNeg, 0);
      e_.Emit(below ? Op::kLt : Op::kGt, -1);
      const int skip = e_.Here();
      e_.Emit(Op::kJumpIfFalse, -1);
      push_input();
      push_half();
      e_.Emit(below ? Op::kAdd : Op::kSub, -1);
      if (gain != 1.0) {
        e_.Push(gain);
        e_.Emit(Op::kMul, -1);
      }
      exits.push_back(e_.Here());
      e_.Emit(Op::kJump, 0);
      e_.set_depth(base);
      e_.Patch(skip, e_.Here());
    }
    e_.Push(0.0);
    for (const int x : exits) e_.Patch(x, e_.Here());
  }

  void DeadBand() {
    OneInput();
    const Element& width = Required(c_, "width");
    const double gain = c_.Child("gain") != nullptr ? Number(c_, "gain") : 1.0;
    DeadBandOf([&] { Input(); },
               [&] {
                 e_.Push(0.5);
                 ParameterOf(width);
                 e_.Emit(Op::kMul, -1);
               },
               gain);
  }

  // FGActuator::Run at rest: lag and rate limit settled, then dead band and bias.
  void Actuator() {
    OneInput();
    if (const Element* h = c_.Child("hysteresis_width"); h != nullptr && NumberOf(file_, *h) != 0.0)
      Fail(*h, "an actuator's hysteresis has no single steady state (it depends on the past)");
    const double width = c_.Child("deadband_width") != nullptr ? Number(c_, "deadband_width") : 0.0;
    if (width != 0.0)
      DeadBandOf([&] { Input(); }, [&] { e_.Push(width / 2.0); }, 1.0);
    else
      Input();
    if (const Element* bias = c_.Child("bias"); bias != nullptr) {
      const double b = NumberOf(file_, *bias);
      if (b != 0.0) {
        e_.Push(b);
        e_.Emit(Op::kAdd, -1);
      }
    }
  }

  // FGFCSComponent::Clip: <clipto> <min>, <max> (numbers or properties), type="cyclic".
  void Clip() {
    const Element* clip = c_.Child("clipto");
    if (clip == nullptr) return;
    ParameterOf(Required(*clip, "min"));
    ParameterOf(Required(*clip, "max"));
    const std::string* type = clip->Attribute("type");
    e_.Emit(type != nullptr && *type == "cyclic" ? Op::kClipCyclic : Op::kClip, -2);
  }

  const Element& c_;
  const std::string& file_;
  Emitter e_;
  std::vector<const Element*> inputs_;
};

}  // namespace

void DefineComponent(Registry& registry, const Element& component, const std::string& file) {
  const std::string* name = component.Attribute("name");
  const int named =
      registry.SlotOf(BoundName(file, component, ComponentProperty(name != nullptr ? *name : "")));
  std::vector<std::pair<int, const Element*>> outputs;
  for (const auto& out : component.children)
    if (out->name == "output") {
      const int slot = registry.SlotOf(PropertyName(file, *out, out->text));
      if (slot != named) outputs.emplace_back(slot, out.get());
    }
  const std::string where = Where(file, component);
  ComponentCompiler compiler(registry, component, file);
  compiler.Output();
  if (outputs.empty()) {
    registry.Define(named, compiler.emitter().Finish(named), where, true);
    return;
  }
  // FGFCSComponent::SetOutput writes the component's own Output to its name's property and to
  // each <output>: the value goes to a slot of the component's own, which they copy, so an
  // <output> keeps it where another component writes the same name (the P-51D's two
  // fcs/sine-wave-generator, each with its own output).
  const int value =
      registry.SlotOf("<" + component.name + ">@" + file + ":" + std::to_string(component.line));
  registry.Define(value, compiler.emitter().Finish(value), where);
  outputs.emplace_back(named, &component);
  for (const auto& [slot, at] : outputs) {
    Emitter load(registry, file);
    load.Emit(Op::kLoad, +1, value);
    Fragment copy = load.Finish(slot);
    copy.reads.push_back(Read{value, Where(file, *at)});
    registry.Define(slot, std::move(copy), Where(file, *at), true);
  }
}

}  // namespace flightsim::jsbsim::detail
