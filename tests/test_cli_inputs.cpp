// `sim --inputs FILE` through the real executable: each class of docs/bad-inputs.md "Input
// histories (round two)" reaches the user as one line with exit 1 and nothing on stdout; the
// caps stop /dev/zero and an endless FIFO. Library-level cases: test_inputs.cpp.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

std::string Bad(const std::string& name) {
  return std::string(FLIGHTSIM_TEST_DATA_DIR) + "/bad/" + name;
}

struct BadInputs {
  std::string name;
  std::string file;     // after --inputs
  std::string message;  // substring of the one stderr line
};

void PrintTo(const BadInputs& c, std::ostream* os) { *os << c.name; }

std::vector<BadInputs> Cases() {
  return {
      {"Hex", Bad("inputs-hex.csv"),
       "inputs-hex.csv:3: elevator: '0x10' is not a finite number; legal: a decimal number such "
       "as -0.02, 15 or 1.5e-3 (no hex, inf or nan)"},
      {"ControlBytesEscaped", Bad("inputs-binary.csv"),
       "inputs-binary.csv:3: elevator: '\\x1b[2J\\x07' is not a finite number"},
      {"HistoryATinyStepLong", Bad("inputs-tiny-history.csv"),
       "inputs-tiny-history.csv:3: t must increase by at least 1e-06 s from row to row (a 1 MHz "
       "history), got 1e-300 after 0"},
      {"Directory", Bad(""), Bad("") + ": is a directory, expected an inputs CSV file"},
      {"ReadError", "/proc/self/mem",
       "/proc/self/mem: cannot read the inputs CSV file: Input/output error"},
      {"DevZero", "/dev/zero",
       "/dev/zero: is not a regular file (a character device), expected an inputs CSV file"},
  };
}

class CliBadInputsCsv : public ::testing::TestWithParam<BadInputs> {};

TEST_P(CliBadInputsCsv, OneLineExitOne) {
  ExpectCliError("sim " + Data("navion.yaml") + " --inputs " + GetParam().file, 1,
                 GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(Table, CliBadInputsCsv, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

// An editor's byte-order mark before the header (and CRLF line ends) is a good file: the run
// is byte for byte the run of the same rows without them.
TEST(CliInputsCsv, BomIsAccepted) {
  const std::string plain = ::testing::TempDir() + "flightsim_inputs_plain.csv";
  std::ofstream(plain) << "t,elevator\n0,0\n0.25,0.01\n1.05,0\n";
  const std::string sim = "sim " + Data("navion.yaml") + " --csv - --inputs ";
  const CliResult with_bom = RunCli(sim + Bad("inputs-bom.csv"));
  const CliResult without = RunCli(sim + plain);
  std::remove(plain.c_str());
  EXPECT_EQ(with_bom.status, 0) << with_bom.err;
  EXPECT_EQ(without.status, 0) << without.err;
  EXPECT_GT(with_bom.out.size(), 100u);  // a CSV of the response, not an empty answer
  EXPECT_EQ(with_bom.out, without.out);
}

// An endless FIFO of comment lines (no row cap could stop it) is refused before a byte is read:
// an input history is a regular file (input_file.hpp). The writer stops when flightsim closes
// the FIFO (EPIPE).
TEST(CliInputsCsv, EndlessFifoIsRefusedUnread) {
  const std::string fifo =
      ::testing::TempDir() + "flightsim_inputs_fifo_" + std::to_string(getpid());
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto previous_sigpipe = std::signal(SIGPIPE, SIG_IGN);  // EPIPE ends the writer
  std::size_t written = 0;
  std::thread writer([&] {
    const int fd = open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    const std::string line = "#" + std::string(60000, '-') + "\n";
    while (true) {
      const ssize_t n = write(fd, line.data(), line.size());
      if (n <= 0) break;
      written += static_cast<std::size_t>(n);
    }
    close(fd);
  });
  const CliResult r = RunCli("sim " + Data("navion.yaml") + " --inputs " + fifo);
  // Should flightsim not have opened the FIFO, open it here so the writer's open returns.
  const int unblock = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  if (unblock >= 0) close(unblock);
  writer.join();
  std::signal(SIGPIPE, previous_sigpipe);
  std::remove(fifo.c_str());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "flightsim: " + fifo +
                       ": is not a regular file (a FIFO), expected an inputs CSV file\n");
  EXPECT_TRUE(r.out.empty());
  // Nothing was read: the writer filled at most the pipe's buffer (64 KiB by default, up to
  // 1 MiB) before its reader was gone.
  EXPECT_LE(written, std::size_t{1} << 20);
}

}  // namespace
}  // namespace flightsim::testing
