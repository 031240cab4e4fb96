// The one reader of input files (src/input_file.hpp; issue 27 item 5): through each library
// loader (aircraft file, DAVE-ML model, loop spec, input history) and through the command line,
// a directory, a FIFO nobody writes, /dev/zero and a sparse file far past the cap are one-line
// refusals naming the path and what was expected, without hanging or reading past the cap; and
// the loaders list the files they read (the inputs no output may replace).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/daveml.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/loop_spec.hpp"

namespace flightsim::testing {
namespace {

namespace fs = std::filesystem;

struct Loader {
  std::string name;
  std::function<void(const std::string&)> load;
  std::string expected;   // what the messages say was expected
  std::size_t cap_bytes;  // the kind's cap, as each loader documents it
};

std::vector<Loader> Loaders() {
  return {
      {"aircraft", [](const std::string& p) { LoadAircraft(p); }, "an aircraft file", 16u << 20},
      {"daveml", [](const std::string& p) { daveml::LoadModel(p); }, "a DAVE-ML file", 64u << 20},
      {"spec", [](const std::string& p) { LoadLoopSpec(p); }, "a loop spec file", 16u << 20},
      {"inputs", [](const std::string& p) { LoadInputHistory(p); }, "an inputs CSV file",
       kMaxInputsFileBytes},
  };
}

std::string MessageOf(const Loader& loader, const std::string& path) {
  try {
    loader.load(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

fs::path ScratchDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("flightsim_input_file_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A file of `bytes` zeros that takes no disk space (ftruncate).
void MakeSparse(const fs::path& path, std::size_t bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(bytes)), 0);
  ::close(fd);
}

TEST(InputFile, WhatIsNotARegularFileIsRefusedBeforeItIsRead) {
  const fs::path dir = ScratchDir("kinds");
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);  // nobody writes it: a blocking open would hang
  for (const Loader& l : Loaders()) {
    SCOPED_TRACE(l.name);
    EXPECT_EQ(MessageOf(l, dir.string()),
              dir.string() + ": is a directory, expected " + l.expected);
    EXPECT_EQ(MessageOf(l, fifo),
              fifo + ": is not a regular file (a FIFO), expected " + l.expected);
    EXPECT_EQ(MessageOf(l, "/dev/zero"),
              "/dev/zero: is not a regular file (a character device), expected " + l.expected);
    const std::string name = l.expected.substr(l.expected.find(' ') + 1);
    EXPECT_EQ(MessageOf(l, "/nonexistent/x"),
              "/nonexistent/x: cannot read the " + name + ": No such file or directory");
    // A read that fails (procfs reports a regular file whose read is EIO).
    EXPECT_EQ(MessageOf(l, "/proc/self/mem"),
              "/proc/self/mem: cannot read the " + name + ": Input/output error");
  }
  fs::remove_all(dir);
}

// A 2 GiB sparse file is refused from its size, as is one byte past each cap; a file of exactly
// the cap is read (and its zeros then refused by the parser, with another message).
TEST(InputFile, AFileLargerThanTheCapIsRefused) {
  const fs::path dir = ScratchDir("sparse");
  for (const Loader& l : Loaders()) {
    SCOPED_TRACE(l.name);
    const std::string cap_message =
        ": larger than " + std::to_string(l.cap_bytes >> 20) + " MiB, the cap of " + l.expected;
    for (const std::size_t bytes : {std::size_t{2} << 30, l.cap_bytes + 1}) {
      const fs::path big = dir / ("big_" + std::to_string(bytes));
      MakeSparse(big, bytes);
      EXPECT_EQ(MessageOf(l, big.string()).rfind(big.string() + cap_message, 0), 0u)
          << MessageOf(l, big.string());
      fs::remove(big);
    }
    const fs::path at_cap = dir / "at_cap";
    MakeSparse(at_cap, l.cap_bytes);
    const std::string message = MessageOf(l, at_cap.string());
    EXPECT_EQ(message.find("larger than"), std::string::npos) << message;
    EXPECT_EQ(message.rfind(at_cap.string(), 0), 0u) << message;  // the parser names the file
    fs::remove(at_cap);
  }
  fs::remove_all(dir);
}

TEST(InputFile, TheLoadersListTheFilesTheyRead) {
  // The F-16 names three models (mass properties, propulsion, aerodynamics), beside it.
  const Aircraft f16 = LoadAircraft(Data("f16.yaml")).aircraft;
  std::vector<std::string> read = f16.files_read;
  ASSERT_FALSE(read.empty());
  EXPECT_EQ(read.front(), Data("f16.yaml"));  // the aircraft file first
  std::sort(read.begin(), read.end());
  EXPECT_EQ(read, (std::vector<std::string>{Data("F16_aero.dml"), Data("F16_inertia.dml"),
                                            Data("F16_prop.dml"), Data("f16.yaml")}));
  EXPECT_EQ(LoadAircraft(Data("navion.yaml")).aircraft.files_read,
            std::vector<std::string>{Data("navion.yaml")});
  const std::string spec = Data("loops/b747-pitch-attitude.yaml");
  EXPECT_EQ(LoadLoopSpec(spec).files_read, std::vector<std::string>{spec});
  EXPECT_TRUE(ParseLoopSpec(ReadAll(spec), "spec.yaml").files_read.empty());  // no file read
}

// Through the command line: the same refusals as the one line of exit 1, for a model the
// aircraft names, for `check`'s file, a loop spec and an input history. Each run has a time limit
// (30 s; each takes milliseconds) so a FIFO that blocks the open fails the test instead of
// hanging it.
TEST(CliInputFile, WhatIsNotARegularFileIsOneLine) {
  const fs::path dir = ScratchDir("cli");
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  MakeSparse(dir / "sparse.dml", std::size_t{2} << 30);
  const std::string f16_text = ReadAll(Data("f16.yaml"));
  int aircraft = 0;
  auto aircraft_naming = [&](const std::string& model) {  // the F-16 with another aero model
    const std::string path = (dir / ("f16_" + std::to_string(++aircraft) + ".yaml")).string();
    std::ofstream(path) << Replace(f16_text, "daveml: F16_aero.dml", "daveml: " + model);
    for (const char* m : {"F16_prop.dml", "F16_inertia.dml"})
      fs::copy_file(Data(m), dir / m, fs::copy_options::skip_existing);
    return path;
  };
  const std::string b747 = Data("b747-cruise.yaml");
  const std::string fifo_refused = fifo + ": is not a regular file (a FIFO), expected ";
  const std::vector<CliErrorCase> cases = {
      {"trim " + fifo, 1, fifo_refused + "an aircraft file"},
      {"check " + fifo, 1, fifo_refused + "a DAVE-ML file"},
      {"trim " + aircraft_naming(fifo), 1, "aerodynamics.daveml: " + fifo_refused + "a DAVE-ML"},
      {"loop " + b747 + " --spec " + fifo, 1, fifo_refused + "a loop spec file"},
      {"sim " + Data("navion.yaml") + " --inputs " + fifo, 1, fifo_refused + "an inputs CSV file"},
      {"trim /dev/zero", 1, "/dev/zero: is not a regular file (a character device)"},
      {"check /dev/zero", 1, "/dev/zero: is not a regular file (a character device)"},
      {"trim " + aircraft_naming("/dev/zero"), 1,
       "aerodynamics.daveml: /dev/zero: is not a regular file (a character device), expected a "
       "DAVE-ML file"},
      {"check " + (dir / "sparse.dml").string(), 1,
       (dir / "sparse.dml").string() + ": larger than 64 MiB, the cap of a DAVE-ML file"},
      {"trim " + aircraft_naming("sparse.dml"), 1,
       "aerodynamics.daveml: " + (dir / "sparse.dml").string() + ": larger than 64 MiB"},
      {"check " + dir.string(), 1, dir.string() + ": is a directory, expected a DAVE-ML file"},
      {"loop " + b747 + " --spec " + dir.string(), 1,
       dir.string() + ": is a directory, expected a loop spec file"},
  };
  for (const CliErrorCase& c : cases) {
    SCOPED_TRACE(c.args);
    const CliResult r = RunCli(c.args, 30);
    EXPECT_EQ(r.status, c.status) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flightsim::testing
