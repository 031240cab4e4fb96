// The inputs-CSV parser at the library level (ParseInputHistory, LoadInputHistory): each class
// of bad input of docs/bad-inputs.md "Input histories (round two)" gives one line naming the
// file, the line, the column and the legal form or range; the caps stop an endless source.
// The same classes through the real executable are in test_cli_inputs.cpp; the first round's
// cases are Inputs.* in test_simulation.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"

namespace flightsim::testing {
namespace {

std::string MessageOf(const std::string& text) {
  try {
    ParseInputHistory(text, "in.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Every byte of a message is printable ASCII: nothing echoed can break the line or reach the
// terminal raw.
bool IsPrintableAscii(const std::string& s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) return false;
  return true;
}

struct BadCsv {
  std::string name;
  std::string text;
  std::string message;  // the whole message
};

void PrintTo(const BadCsv& c, std::ostream* os) { *os << c.name; }

const std::string kNumberForm =
    " is not a finite number; legal: a decimal number such as -0.02, 15 or 1.5e-3 (no hex, inf "
    "or nan)";

std::vector<BadCsv> BadCases() {
  return {
      // Number forms strtod would take, or read only partly.
      {"Hex", "t,elevator\n0,0x10\n", "in.csv:2: elevator: '0x10'" + kNumberForm},
      {"Inf", "t,elevator\n0,inf\n", "in.csv:2: elevator: 'inf'" + kNumberForm},
      {"MinusInfinity", "t,wind_z\n0,-Infinity\n", "in.csv:2: wind_z: '-Infinity'" + kNumberForm},
      {"Nan", "t,rudder\n0,0\n1,nan\n", "in.csv:3: rudder: 'nan'" + kNumberForm},
      {"HexFloat", "t\n0x1p-3\n", "in.csv:2: t: '0x1p-3'" + kNumberForm},
      {"TwoNumbers", "t,aileron\n0,1 2\n", "in.csv:2: aileron: '1 2'" + kNumberForm},
      {"BareExponent", "t\n1e\n", "in.csv:2: t: '1e'" + kNumberForm},
      {"NulInsideACell", std::string("t\n1\0x\n", 6), "in.csv:2: t: '1\\x00x'" + kNumberForm},
      {"Overflow", "t,throttle\n0,1e400\n",
       "in.csv:2: throttle: '1e400' is not a finite number; legal: a magnitude <= 1.79769e+308"},
      {"Underflow", "t,elevator\n0,1e-400\n",
       "in.csv:2: elevator: '1e-400' is too small for a double; legal: 0 or a magnitude >= "
       "2.22507e-308"},
      // Bytes echoed in a message are escaped, and a long cell is cut.
      {"EscapeSequenceInAHeader", "t,elev\x1b[31m\n",
       "in.csv:1: unknown column 'elev\\x1b[31m' (columns: t, elevator, aileron, rudder, "
       "throttle, wind_x, wind_y, wind_z)"},
      {"BinaryCell", "t\n\xff\xfe\x01\\\n", "in.csv:2: t: '\\xff\\xfe\\x01\\x5c'" + kNumberForm},
      {"LongCell", "t\n" + std::string(100, 'a') + "\n",
       "in.csv:2: t: '" + std::string(40, 'a') + "' (100 bytes)" + kNumberForm},
      // A byte-order mark is accepted only where an editor writes it, before the header.
      {"BomAfterAComment", "# inputs\n\xEF\xBB\xBFt\n0\n",
       "in.csv:2: unknown column '\\xef\\xbb\\xbft' (columns: t, elevator, aileron, rudder, "
       "throttle, wind_x, wind_y, wind_z)"},
      // Times.
      {"RowsATinyStepApart", "t,elevator\n0,0\n1e-300,0.1\n",
       "in.csv:3: t must increase by at least 1e-06 s from row to row (a 1 MHz history), got "
       "1e-300 after 0"},
      {"SingleRowAtATinyTime", "t\n1e-300\n",
       "in.csv:2: the history ends at t = 1e-300 s; legal: t = 0 (a constant input) or >= "
       "0.001 s"},
      {"HistoryEndsBeforeAMillisecond", "t\n0\n0.0005\n# end\n",
       "in.csv:3: the history ends at t = 0.0005 s; legal: t = 0 (a constant input) or >= "
       "0.001 s"},
      {"TimePastTheBound", "t\n0\n1e300\n",
       "in.csv:3: t must be <= 1e+06 s (11.6 days; a response lasts minutes), got 1e+300"},
      // Values: bounds that keep the interpolation and the wind's rate finite.
      {"ElevatorPastAHalfTurn", "t,elevator\n0,4\n",
       "in.csv:2: elevator: an increment must be within +-3.14159 rad (a half turn; the "
       "aircraft's control limits are checked when the history is flown), got 4"},
      {"ThrottlePastItsRange", "t,throttle\n0,-1.5\n",
       "in.csv:2: throttle: an increment must be within +-1 (the whole throttle range), got -1.5"},
      {"WindOf1e308", "t,wind_x\n0,1e308\n1,-1e308\n",
       "in.csv:2: wind_x: must be within +-150 m/s (past the strongest winds of the "
       "atmosphere), got 1e+308"},
      // Lines: a line cap, so a source without newlines stops early.
      {"LineWithoutEnd", std::string(kMaxInputLineBytes + 1, '\0'),
       "in.csv:1: line longer than 65536 bytes, the cap of a line (a row of eight numbers is "
       "under 300)"},
      {"LongLineAfterTheHeader", "t\n0\n# " + std::string(kMaxInputLineBytes, '-') + "\n",
       "in.csv:3: line longer than 65536 bytes, the cap of a line (a row of eight numbers is "
       "under 300)"},
      {"Empty", "",
       "in.csv:1: no header line (columns: t, elevator, aileron, rudder, throttle, "
       "wind_x, wind_y, wind_z)"},
  };
}

class BadInputsCsv : public ::testing::TestWithParam<BadCsv> {};

TEST_P(BadInputsCsv, OneLineNamingFileLineColumnAndTheLegalForm) {
  const std::string message = MessageOf(GetParam().text);
  EXPECT_EQ(message, GetParam().message);
  EXPECT_TRUE(IsPrintableAscii(message)) << message;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputsCsv, ::testing::ValuesIn(BadCases()),
                         [](const auto& info) { return info.param.name; });

// Inputs at the edges of the legal range are accepted with their values.
TEST(InputsCsv, BomAndCrlfAreAccepted) {
  const InputHistory h = ParseInputHistory("\xEF\xBB\xBFt,elevator\r\n0,0\r\n2,0.02\r\n", "in.csv");
  ASSERT_EQ(h.rows().size(), 2u);
  EXPECT_DOUBLE_EQ(h.At(1.0).controls[kElevator], 0.01);  // halfway along the ramp
}

TEST(InputsCsv, ValuesAtTheBoundsAreAccepted) {
  const InputHistory h = ParseInputHistory(
      "t,elevator,throttle,wind_z\n"
      "0,-3.14159,-1,150\n"
      "0.001,3.14159,1,-150\n"           // ends at 1 ms
      "1000,0,0,0\n1000.000001,0,0,0\n"  // 1 us apart, written in decimal at t = 1000 s
      "1e6,+.5,1.,-1.5E+2\n",
      "in.csv");
  ASSERT_EQ(h.rows().size(), 5u);
  EXPECT_EQ(h.rows()[4].t, 1e6);
  EXPECT_EQ(h.rows()[4].controls[kElevator], 0.5);
  EXPECT_EQ(h.rows()[4].wind_E.z(), -150.0);
  EXPECT_EQ(ParseInputHistory("t\n0\n", "in.csv").rows().size(), 1u);  // a constant input
  EXPECT_EQ(ParseInputHistory("t\n0\n0.000001\n0.001\n", "in.csv").rows().size(), 3u);
}

std::string Rows(std::size_t n) {
  std::string text = "t,elevator\n";
  char row[64];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(row, sizeof row, "%.3f,%.6f\n", 1e-3 * static_cast<double>(i),
                  1e-3 * static_cast<double>(i % 7));
    text += row;
  }
  return text;
}

TEST(InputsCsv, RowsAreCappedAtTheirLimit) {
  // The message's line proves the first kMaxInputRows rows were taken.
  EXPECT_EQ(MessageOf(Rows(kMaxInputRows + 1)),
            "in.csv:1000002: more than 1000000 data rows, the cap of an inputs file (1000 s at "
            "1 kHz)");
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string LoadMessage(const std::string& path) {
  try {
    LoadInputHistory(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// The file is fed to the parser in 64 KiB chunks: lines across chunk boundaries read as in one
// piece.
TEST(InputsCsv, FileReadsAsItsText) {
  const std::string text = Rows(30000);  // ~500 kB: eight chunks
  const std::string path = WriteTemp("inputs_chunks.csv", text);
  const InputHistory from_file = LoadInputHistory(path);
  const InputHistory from_text = ParseInputHistory(text, path);
  ASSERT_EQ(from_file.rows().size(), 30000u);
  for (std::size_t i = 0; i < from_file.rows().size(); ++i) {
    ASSERT_EQ(from_file.rows()[i].t, from_text.rows()[i].t) << i;
    ASSERT_EQ(from_file.rows()[i].controls, from_text.rows()[i].controls) << i;
  }
  const std::string bad = text + "30,abc\n";
  EXPECT_EQ(LoadMessage(WriteTemp("inputs_chunks_bad.csv", bad)),
            MessageOf(bad).replace(0, 6, ::testing::TempDir() + "inputs_chunks_bad.csv"));
}

TEST(InputsCsv, FileSystemCasesAreNamed) {
  const std::string dir = ::testing::TempDir() + "inputs_dir";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(LoadMessage(dir), dir + ": is a directory, expected an inputs CSV file");
  EXPECT_EQ(LoadMessage("/nonexistent/in.csv"),
            "/nonexistent/in.csv: cannot read the inputs CSV file: No such file or directory");
  EXPECT_EQ(LoadMessage("/proc/self/mem"),
            "/proc/self/mem: cannot read the inputs CSV file: Input/output error");
  // An endless source is refused before a byte is read (an uncapped read would never end).
  EXPECT_EQ(LoadMessage("/dev/zero"),
            "/dev/zero: is not a regular file (a character device), expected an inputs CSV file");
}

}  // namespace
}  // namespace flightsim::testing
