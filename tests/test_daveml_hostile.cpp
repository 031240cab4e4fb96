// Hostile DAVE-ML models (issue 27 items 2, 4, 5): files inside the reader's documented limits
// that crashed it (stack overflow, a table size that wraps to 0), took minutes (a look-up by
// varID linear in the variables) or gigabytes (entities, a table copied per use). Every input
// is generated here; each test failed (crashed, ran for minutes or threw std::bad_alloc)
// before the fix.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <functional>
#include <string>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/daveml.hpp"
#include "flightsim/tables.hpp"
#include "tables_fixtures.hpp"

namespace flightsim {
namespace {

std::string Dave(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<DAVEfunc>\n" + body + "</DAVEfunc>\n";
}

std::string Variable(const std::string& id, const std::string& inside = "") {
  return "<variableDef name=\"" + id + "\" varID=\"" + id + "\" units=\"nd\">" + inside +
         "</variableDef>\n";
}

// The message of the InputError `f` throws (the test fails when it throws nothing else).
std::string InputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

// The InputError of loading data/f16.yaml with `dml_text` as its mass model (a temporary file),
// the file's path in the message written `shown_as`.
std::string F16WithMassModel(const std::string& dml_text, const std::string& shown_as) {
  const std::string dml =
      ::testing::TempDir() + "flightsim_mass_" + std::to_string(getpid()) + ".dml";
  std::ofstream(dml) << dml_text;
  std::string yaml = testing::FileText(testing::DataFile("f16.yaml"));
  const std::string inertia = "daveml: F16_inertia.dml";
  yaml.replace(yaml.find(inertia), inertia.size(), "daveml: " + dml);
  std::string message = InputErrorOf([&] { ParseAircraft(yaml, testing::DataFile("f16.yaml")); });
  std::remove(dml.c_str());
  for (std::size_t at = message.find(dml); at != std::string::npos; at = message.find(dml))
    message.replace(at, dml.size(), shown_as);
  return message;
}

// Runs f on a thread of `stack_bytes` of stack (a Python or Dask worker may have as little as
// a few hundred kB), rethrowing what it throws. Over the stack it dies of SIGSEGV, as the
// reader did.
void OnSmallStack(std::size_t stack_bytes, const std::function<void()>& f) {
  struct Call {
    const std::function<void()>* f;
    std::exception_ptr error;
  } call{&f, nullptr};
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, stack_bytes), 0);
  pthread_t thread;
  const auto run = [](void* p) -> void* {
    auto* c = static_cast<Call*>(p);
    try {
      (*c->f)();
    } catch (...) {
      c->error = std::current_exception();
    }
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, &call), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
  if (call.error) std::rethrow_exception(call.error);
}

constexpr std::size_t kSmallStack = 256 * 1024;

// x_i = x_{i+1} + 1 + 1 + ... (`depth` applies nested, each adding 1), the last an input: the
// first variable's definition needs every other one, in the file's reverse order.
std::string DeepChain(int variables, int depth) {
  std::string body;
  for (int i = 0; i + 1 < variables; ++i) {
    std::string math = "<ci>x" + std::to_string(i + 1) + "</ci>";
    for (int d = 0; d < depth; ++d) math = "<apply><plus/>" + math + "<cn>1</cn></apply>";
    body +=
        Variable("x" + std::to_string(i), "<calculation><math>" + math + "</math></calculation>");
  }
  return Dave(body + Variable("x" + std::to_string(variables - 1), "<isInput/>"));
}

TEST(DavemlHostile, TwoThousandVariablesEachAHundredAppliesDeepCompileOnASmallStack) {
  // The model: inside the element-depth (200) and dependency-chain (2000) limits, it
  // overflowed the 8 MiB main stack (a recursion per variable of the chain and per apply); now
  // work stacks.
  const std::string xml = DeepChain(2000, 100);
  daveml::Model m;
  OnSmallStack(kSmallStack, [&] { m = daveml::ParseModel(xml, "deep.dml"); });
  daveml::Workspace<double> w(m);
  w.slots[m.Slot("x1999")] = 0.5;
  daveml::Evaluate(m, w);
  // Each variable adds 100 ones: x0 = 0.5 + 1999 * 100, exact in binary.
  EXPECT_EQ(w.slots[m.Slot("x0")], 0.5 + 1999 * 100);
  // One more variable is past the chain limit, refused at the use that passes it (the ci of
  // x2000 in x1999, on line 3 + 1999).
  EXPECT_EQ(InputErrorOf([] { daveml::ParseModel(DeepChain(2001, 1), "long.dml"); }),
            "long.dml:2002: ci: dependency chain longer than 2000");
}

TEST(DavemlHostile, ExpressionsNestedToTheDepthLimitCompileOnASmallStack) {
  // One expression as deep as the tree allows (the root, variableDef, calculation and math
  // take 4 of the 200 levels): alternating piecewise and minus, so both kinds of node nest.
  // piecewise(piece(v, 1 > 0)) is v; minus(v) is -v: 48 of each around x leave x = 3.
  std::string math = "<ci>x</ci>";
  for (int d = 0; d < 48; ++d)
    math = "<piecewise><piece><apply><minus/>" + math +
           "</apply><apply><gt/><cn>1</cn><cn>0</cn></apply></piece></piecewise>";
  const std::string xml =
      Dave(Variable("x", "<isInput/>") +
           Variable("y", "<calculation><math>" + math + "</math></calculation>"));
  daveml::Model m;
  OnSmallStack(kSmallStack, [&] { m = daveml::ParseModel(xml, "nested.dml"); });
  daveml::Workspace<double> w(m);
  w.slots[m.Slot("x")] = 3.0;
  daveml::Evaluate(m, w);
  EXPECT_EQ(w.slots[m.Slot("y")], 3.0);  // (-1)^48 x
  // One level deeper is the tree's limit, refused with the line of the element.
  std::string nest = "<ci>x</ci>";
  for (int d = 0; d < 197; ++d) nest = "<apply><abs/>" + nest + "</apply>";
  EXPECT_EQ(InputErrorOf([&] {
              daveml::ParseModel(
                  Dave(Variable("x", "<isInput/>") +
                       Variable("y", "<calculation><math>" + nest + "</math></calculation>")),
                  "deep.dml");
            }),
            "deep.dml:4: elements nested deeper than 200");
}

// A griddedTableDef of one function on `axes` breakpoint sets of `n` breakpoints each, with
// `values` as its dataTable.
std::string BigTable(int axes, int n, const std::string& values) {
  std::string bp;
  for (int i = 0; i < n; ++i) bp += std::to_string(i) + " ";
  std::string body, refs, inputs;
  for (int a = 0; a < axes; ++a) {
    const std::string x = "x" + std::to_string(a);
    body += Variable(x, "<isInput/>");
    body += "<breakpointDef bpID=\"B" + x + "\"><bpVals>" + bp + "</bpVals></breakpointDef>\n";
    refs += "<bpRef bpID=\"B" + x + "\"/>";
    inputs += "<independentVarRef varID=\"" + x + "\"/>";
  }
  body += Variable("y", "<isOutput/>");
  body += "<griddedTableDef gtID=\"T\"><breakpointRefs>" + refs + "</breakpointRefs>\n<dataTable>" +
          values + "</dataTable></griddedTableDef>\n";
  body += "<function name=\"f\">" + inputs +
          "<dependentVarRef varID=\"y\"/><functionDefn><griddedTableRef gtID=\"T\"/>"
          "</functionDefn></function>\n";
  return Dave(body);
}

TEST(DavemlHostile, ATableOf2To64PointsIsRefusedNotWrappedToZero) {
  // 4 x 65,536 breakpoints: the product of the counts wrapped to 0, matched the empty
  // dataTable, and the first look-up read past the values.
  EXPECT_EQ(InputErrorOf([] { daveml::ParseModel(BigTable(4, 65536, ""), "huge.dml"); }),
            "huge.dml:12: griddedTableDef: table 'f' on 65536 x 65536 x 65536 x 65536 breakpoints "
            "has more than 4194304 points, the most a table may have");
  // The same through an aircraft's mass properties (and so Python's load): the error at the key.
  const std::string message = F16WithMassModel(BigTable(4, 65536, ""), "huge.dml");
  EXPECT_NE(message.find("mass_properties.daveml: huge.dml:12: griddedTableDef: table 'f'"),
            std::string::npos)
      << message;
  // Just over the limit on two axes (2049 x 2049 = 4,198,401 points): refused before its values
  // are read.
  EXPECT_NE(InputErrorOf([] {
              daveml::ParseModel(BigTable(2, 2049, "1"), "big.dml");
            }).find("table 'f' on 2049 x 2049 breakpoints has more than 4194304 points"),
            std::string::npos);
}

// The message of loading data/f16.yaml with its mass model's `from` text replaced by `to`,
// from the key's name on.
std::string F16WithInertiaEdited(const std::string& from, const std::string& to) {
  std::string dml_text = testing::FileText(testing::DataFile("F16_inertia.dml"));
  const std::size_t at = dml_text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return {};
  dml_text.replace(at, from.size(), to);
  const std::string message = F16WithMassModel(dml_text, "F16_inertia.dml");
  const std::string key = "mass_properties.outputs: ";
  const std::size_t k = message.find(key);
  return k == std::string::npos ? message : message.substr(k + key.size());
}

TEST(DavemlHostile, AMassModelsOutputsAreFiniteAndInTheFilesOwnRanges) {
  // A mass of 1e300 slug, an Ixz of 1.5e308 slug ft^2 (past a double in SI: inf) and a centre of
  // mass 1e4 ft off were taken as they came (#27 item 6); now each is refused at load, naming
  // the output and the range the aircraft file's own `mass`, `inertia` and `cg_from_mrc` have.
  EXPECT_EQ(F16WithInertiaEdited("initialValue=\"637.1595\"", "initialValue=\"1e300\"")
                .substr(0, 100),  // the value's first 15 digits: 1e300 slug in kg
            "mass from F16_inertia.dml must be in [0.01, 1e+07] kg (10 g to 15x the An-225), "
            "got 1.45939029372063");
  EXPECT_EQ(F16WithInertiaEdited("initialValue=\"982.0\"", "initialValue=\"1.5e308\""),
            "Ixz from F16_inertia.dml must be a finite number, got inf");
  EXPECT_EQ(
      F16WithInertiaEdited("sign=\"RT\" initialValue=\"0\"", "sign=\"RT\" initialValue=\"1e4\""),
      "cg_y from F16_inertia.dml must be in [-1000, 1000] m (on the airframe), got 3048");
}

TEST(DavemlHostile, TableProblemRefusesAGridPastTheLimitWithoutWrapping) {
  GriddedTable t;
  TableAxis a;
  a.name = "x";
  for (int i = 0; i < 65536; ++i) a.breakpoints.push_back(i);
  t.axes = {a, a, a, a};
  EXPECT_EQ(TableProblem(t),
            "has 65536 x 65536 x 65536 x 65536 breakpoints, more than 4194304 grid points");
  EXPECT_EQ(GridPoints(t.axes), 0u);
  t.axes = {a, a};  // 2^32 points: past the limit, the product not wrapped either
  EXPECT_EQ(GridPoints(t.axes), 0u);
  a.breakpoints.resize(2048);
  t.axes = {a, a};
  EXPECT_EQ(GridPoints(t.axes), 2048u * 2048u);  // exactly at the limit: accepted
}

TEST(DavemlHostile, AYamlTableGridPastTheLimitIsRefusedAtItsBreakpoints) {
  // 4 axes of 4096 breakpoints (2^48 points; 16,384 YAML nodes, inside the node limit).
  std::string axis = "[0";
  for (int i = 1; i < 4096; ++i) axis += ", " + std::to_string(i);
  axis += "]";
  std::string tables = testing::SmallTables("hold");
  const std::string cl =
      "      - breakpoints: { alpha: [0.0, 0.1, 0.3] }\n"
      "        values: [1.0, 3.0, 4.0]\n";
  tables.replace(tables.find(cl), cl.size(),
                 "      - breakpoints: { alpha: " + axis + ", beta: " + axis + ", mach: " + axis +
                     ", elevator: " + axis + " }\n        values: []\n");
  const std::string message =
      InputErrorOf([&] { testing::ParseTables(testing::NavionWithAerodynamics(tables)); });
  EXPECT_NE(message.find("aerodynamics.tables.CL[0].breakpoints: the breakpoints (4096 alpha x "
                         "4096 beta x 4096 mach x 4096 elevator) make more than 4194304 grid "
                         "points, the most a table may have"),
            std::string::npos)
      << message;
}

TEST(DavemlHostile, TwoHundredThousandVariablesLoadWithHashedLookUps) {
  // The 14 MB file: 200,000 variableDefs. The look-up by varID (each new varID checked
  // against the earlier ones, each ci resolved) was a scan of the variables: 125 s; now a hash
  // map built at load (about a second; no time asserted). 180,000 constants, then 20,000
  // calculations w_i = w_{i/2} + 1 (w_0 the input): w_i = w_0 + floor(log2 i) + 1, and no
  // dependency chain is long.
  std::string body = Variable("w0", "<isInput/>");
  for (int i = 1; i < 180000; ++i)
    body += "<variableDef name=\"n" + std::to_string(i) + "\" varID=\"v" + std::to_string(i) +
            "\" units=\"nd\" initialValue=\"" + std::to_string(i) + "\"/>\n";
  for (int i = 1; i < 20001; ++i)
    body += "<variableDef name=\"w" + std::to_string(i) + "\" varID=\"w" + std::to_string(i) +
            "\" units=\"nd\"><calculation><math><apply><plus/><ci>w" + std::to_string(i / 2) +
            "</ci><cn>1</cn></apply></math></calculation></variableDef>\n";
  const daveml::Model m = daveml::ParseModel(Dave(body), "many.dml");
  ASSERT_EQ(m.variables.size(), 200000u);
  EXPECT_EQ(m.slot_of_id.size(), m.variables.size());  // every varID in the index
  EXPECT_EQ(m.Slot("v179999"), 179999);
  EXPECT_EQ(m.SlotNamed("n123456"), 123456);
  EXPECT_EQ(m.Slot("nosuch"), -1);
  daveml::Workspace<double> w(m);
  w.slots[m.Slot("w0")] = 0.0;
  daveml::Evaluate(m, w);
  EXPECT_EQ(w.slots[m.Slot("v123456")], 123456.0);
  EXPECT_EQ(w.slots[m.Slot("w20000")], 15.0);  // 2^14 <= 20000 < 2^15
}

TEST(DavemlHostile, EntityDeclarationsAreRefusedAndAnExternalDtdIsNeverRead) {
  // A 5 MB entity referenced 95 times (inside expat's amplification factor of 100) took 1.5 GB
  // and ended in std::bad_alloc; the declaration itself is now refused, before any use.
  const std::string body = Dave(Variable("x", "<isInput/><description>&big;&big;</description>"));
  const std::string declared = "<?xml version=\"1.0\"?>\n<!DOCTYPE DAVEfunc [\n<!ENTITY big \"" +
                               std::string(5 << 20, 'a') + "\">\n]>\n" +
                               body.substr(body.find("<DAVEfunc>"));
  EXPECT_EQ(InputErrorOf([&] { daveml::ParseModel(declared, "e.dml"); }),
            "e.dml:3: entity declarations are not read");
  // Parameter entities and external ones alike (an external one is never fetched either).
  for (const std::string decl : {"<!ENTITY % p \"x\">", "<!ENTITY f SYSTEM \"/etc/passwd\">"})
    EXPECT_EQ(InputErrorOf([&] {
                daveml::ParseModel("<!DOCTYPE DAVEfunc [" + decl + "]>\n<DAVEfunc/>", "e.dml");
              }),
              "e.dml:1: entity declarations are not read");
  // A DOCTYPE with only an external identifier, as the NASA files have, is read and its DTD
  // (here a URL that does not exist) never fetched.
  const daveml::Model m = daveml::ParseModel(
      "<!DOCTYPE DAVEfunc PUBLIC \"-//AIAA//DTD DAVE-ML 2.0//EN\" "
      "\"http://nosuch.invalid/DAVEfunc.dtd\">\n" +
          Dave(Variable("x", "<isInput/>")).substr(22),
      "dtd.dml");
  EXPECT_EQ(m.variables.size(), 1u);
}

// `functions` functions of one 1000 x 1000 griddedTableDef; their inputs x and y, or, with
// `distinct`, x_i and y_i of their own.
std::string SharedTable(int functions, bool distinct) {
  std::string bp, values;
  for (int i = 0; i < 1000; ++i) bp += std::to_string(i) + " ";
  for (int i = 0; i < 1000 * 1000; ++i) values += i % 7 == 0 ? "1 " : "0 ";
  std::string body = Variable("x", "<isInput/>") + Variable("y", "<isInput/>");
  body += "<breakpointDef bpID=\"B\"><bpVals>" + bp + "</bpVals></breakpointDef>\n";
  body +=
      "<griddedTableDef gtID=\"T\"><breakpointRefs><bpRef bpID=\"B\"/><bpRef bpID=\"B\"/>"
      "</breakpointRefs>\n<dataTable>" +
      values + "</dataTable></griddedTableDef>\n";
  for (int i = 0; i < functions; ++i) {
    const std::string n = std::to_string(i);
    const std::string x = distinct ? "x" + n : "x", y = distinct ? "y" + n : "y";
    if (distinct) body += Variable(x, "<isInput/>") + Variable(y, "<isInput/>");
    body += Variable("f" + n);
    body += "<function name=\"f" + n + "\"><independentVarRef varID=\"" + x +
            "\"/><independentVarRef varID=\"" + y + "\"/><dependentVarRef varID=\"f" + n +
            "\"/><functionDefn><griddedTableRef gtID=\"T\"/></functionDefn></function>\n";
  }
  return Dave(body);
}

TEST(DavemlHostile, OneTableUsedByThreeThousandFunctionsIsHeldOnce) {
  // It was copied per function: 2.8 GB, then std::bad_alloc. Now the functions share it.
  const daveml::Model m = daveml::ParseModel(SharedTable(3000, false), "shared.dml");
  EXPECT_EQ(m.tables.size(), 1u);
  EXPECT_EQ(m.lookups.size(), 2u);  // x and y on B
  daveml::Workspace<double> w(m);
  w.slots[m.Slot("x")] = 0.0;
  w.slots[m.Slot("y")] = 7.0;  // point 7 of row 0: 7 % 7 == 0, so 1
  daveml::Evaluate(m, w);
  EXPECT_EQ(w.slots[m.Slot("f2999")], 1.0);
  // On inputs of their own each function holds a copy: past kMaxModelNumbers (8,388,608, 8
  // copies of 1,002,000 numbers plus the look-ups' breakpoints) the model is refused at the
  // function that passes it. Line: 2 + 2 inputs + the breakpoints + the table (2 lines) = 7,
  // then 4 lines per function; the 9th (f8) passes the limit at line 7 + 8 * 4 + 4 = 43.
  EXPECT_EQ(InputErrorOf([] { daveml::ParseModel(SharedTable(20, true), "copies.dml"); }),
            "copies.dml:43: function: the model's tables and breakpoints would hold more than "
            "8388608 numbers (a table its functions use on different inputs counts once per use)");
}

TEST(DavemlHostile, MoreThanAMillionElementsAreRefused) {
  // 16 million empty elements fit in 64 MiB and took 2.4 GB as a tree; the tree now stops at
  // kMaxElements (1,048,576: about 150 MB).
  std::string body;
  body.reserve(5 * 1100000);
  for (int i = 0; i < 1100000; ++i) body += "<a/>\n";
  EXPECT_EQ(InputErrorOf([&] { daveml::ParseModel(Dave(body), "many.dml"); }),
            "many.dml:1048578: more than 1048576 elements");  // the root is the first
}

#if defined(__SANITIZE_ADDRESS__)
#define FLIGHTSIM_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define FLIGHTSIM_SANITIZED 1
#endif
#endif

#ifndef FLIGHTSIM_SANITIZED
// Parses `xml` with `spare` bytes of address space left (setrlimit: for a child process only):
// exit 1 with the InputError on stderr, 0 when it loads.
[[noreturn]] void ParseWithLittleMemory(const std::string& xml, std::size_t spare) {
  long pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  const rlim_t limit = static_cast<rlim_t>(pages) * sysconf(_SC_PAGESIZE) + spare;
  const rlimit r{limit, limit};
  setrlimit(RLIMIT_AS, &r);
  try {
    daveml::ParseModel(xml, "big.dml");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::_Exit(1);
  }
  std::_Exit(0);
}
#endif

TEST(DavemlHostileDeathTest, OutOfMemoryIsAOneLineInputErrorNamingTheModel) {
#ifdef FLIGHTSIM_SANITIZED
  GTEST_SKIP() << "a sanitizer reserves terabytes of address space: no address-space limit";
#else
  // In a child process limited to 64 MB more address space than it has, a model needing
  // more (a million elements, about 150 MB of tree): std::bad_alloc reached the user as
  // "internal error"; now an InputError naming the file.
  std::string body;
  for (int i = 0; i < 1000000; ++i) body += "<a/>\n";
  const std::string xml = Dave(body);
  EXPECT_EXIT(
      ParseWithLittleMemory(xml, 64 << 20), ::testing::ExitedWithCode(1),
      "big.dml: the model \\([0-9]+ bytes of XML\\) does not fit in the memory left to this "
      "process");
#endif
}

}  // namespace
}  // namespace flightsim
