// Runs the real flightsim executable and captures its exit status, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace flightsim::testing {

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string ReadAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// `text` with its first `from` replaced by `to`, for the tests that mutate a good file into a bad
// one; a test failure (and `text` unchanged) where `text` has no `from`.
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no '" << from << "' in the text to mutate";
    return text;
  }
  return text.replace(at, from.size(), to);
}

// `args` is passed to the shell after the executable; stdout and stderr go to temporary files.
// `timeout_seconds` > 0: the run is killed after that long (timeout(1); status 124), so a test
// of what might hang cannot; `directory`: the working directory of the run (default: the
// test's).
inline CliResult RunCli(const std::string& args, int timeout_seconds = 0,
                        const std::string& directory = "") {
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "flightsim_cli_" + std::to_string(getpid()) +
                           "_" + std::to_string(++counter);
  const std::string cd = directory.empty() ? "" : "cd '" + directory + "' && ";
  const std::string limit =
      timeout_seconds > 0 ? "timeout " + std::to_string(timeout_seconds) + " " : "";
  const std::string cmd = cd + limit + std::string(FLIGHTSIM_EXE) + " " + args + " >" + base +
                          ".out 2>" + base + ".err </dev/null";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = ReadAll(base + ".out");
  r.err = ReadAll(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

// A failing run: exit `status`, one line on stderr holding `message`, nothing on stdout. Returns
// the run, for a caller's further checks.
inline CliResult ExpectCliError(const std::string& args, int status, const std::string& message) {
  const CliResult r = RunCli(args);
  EXPECT_EQ(r.status, status) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << "\n" << r.err;  // one line
  EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;                     // no partial answer
  return r;
}

// One row of a table of failing runs, checked by ExpectCliError.
struct CliErrorCase {
  std::string args;     // after `flightsim`
  int status;           // 1 bad input, 2 no solution
  std::string message;  // substring of the one stderr line
};

inline void PrintTo(const CliErrorCase& c, std::ostream* os) { *os << c.args; }

// The numbers of a CSV text, one vector per row after the header line.
inline std::vector<std::vector<double>> ParseCsv(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

inline std::string Data(const std::string& name) {
  return std::string(FLIGHTSIM_DATA_DIR) + "/" + name;
}

}  // namespace flightsim::testing
