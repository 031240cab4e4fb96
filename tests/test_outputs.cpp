// Outputs and plots, end to end through the real executable (docs/bad-inputs.md, "Outputs and
// plots (round two)"): no string of an input file reaches gnuplot as code, an output never
// destroys an input or a device, outputs (standard output too) are installed only when the
// command succeeds, a write error on standard output is exit 1, every message is one line, and
// a signal leaves no temporary behind.
//
// The runner here takes an argument vector (no shell: names with backquotes, quotes and line
// breaks pass as they are), a working directory, extra environment, where standard output
// goes, and a file-size limit.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

namespace fs = std::filesystem;

struct Run {
  Run(std::vector<std::string> args_, std::string cwd_ = {}, std::vector<std::string> env_ = {},
      std::string stdout_to_ = {}, std::optional<rlim_t> file_size_limit_ = {},
      bool as_nobody_ = false)
      : args(std::move(args_)),
        cwd(std::move(cwd_)),
        env(std::move(env_)),
        stdout_to(std::move(stdout_to_)),
        file_size_limit(file_size_limit_),
        as_nobody(as_nobody_) {}
  std::vector<std::string> args;  // after `flightsim`
  std::string cwd;                // empty: the test's
  std::vector<std::string> env;   // NAME=value added to the environment
  std::string stdout_to;          // empty: captured; "closed": fd 1 closed; else a path
  std::optional<rlim_t> file_size_limit;
  bool as_nobody;  // run as uid/gid 65534 when root
};

struct Result {
  int status = -1;  // exit status, or 128 + signal
  std::string out, err;
};

// Starts flightsim as `run` says; returns its pid. `out` and `err` are files it writes.
pid_t Start(const Run& run, const std::string& out, const std::string& err) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  if (!run.cwd.empty() && ::chdir(run.cwd.c_str()) != 0) ::_exit(120);
  for (const std::string& e : run.env) ::putenv(const_cast<char*>(e.c_str()));
  const int in = ::open("/dev/null", O_RDONLY);
  ::dup2(in, 0);
  const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(e, 2);  // before stdout is closed, so the file cannot take descriptor 1
  if (run.stdout_to == "closed") {
    ::close(1);
  } else {
    const int o = ::open(run.stdout_to.empty() ? out.c_str() : run.stdout_to.c_str(),
                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
  }
  if (run.file_size_limit) {
    const rlimit limit{*run.file_size_limit, *run.file_size_limit};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  if (run.as_nobody && ::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0))
    ::_exit(121);
  std::vector<char*> argv{const_cast<char*>(FLIGHTSIM_EXE)};
  for (const std::string& a : run.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(FLIGHTSIM_EXE, argv.data());
  ::_exit(127);
}

Result Finish(pid_t pid, const std::string& out, const std::string& err) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = ReadAll(out);
  r.err = ReadAll(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

std::string Capture(const std::string& stream) {
  static int counter = 0;
  return ::testing::TempDir() + "flightsim_outputs_" + std::to_string(::getpid()) + "_" +
         std::to_string(++counter) + "." + stream;
}

Result Execute(const Run& run) {
  const std::string out = Capture("out"), err = Capture("err");
  return Finish(Start(run, out, err), out, err);
}

// A fresh, empty directory per test, writable by everyone (the as_nobody runs use it).
fs::path ScratchDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("flightsim_outputs_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0777);
  return dir;
}

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// navion.yaml with its `name` replaced (a YAML double-quoted scalar: \n is a line break).
std::string NavionNamed(const fs::path& dir, const std::string& yaml_name) {
  std::ifstream in(Data("navion.yaml"));
  std::ofstream out(dir / "named.yaml");
  std::string line;
  while (std::getline(in, line))
    out << (line.rfind("name:", 0) == 0 ? "name: " + yaml_name : line) << "\n";
  return (dir / "named.yaml").string();
}

const std::vector<std::string> kElevatorStep = {"--input", "elevator",   "--amplitude",
                                                "1",       "--duration", "5"};

std::vector<std::string> Args(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

// One line on stderr, starting "flightsim: ", holding `message`; nothing on stdout.
void ExpectOneLineError(const Result& r, int status, const std::string& message) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_EQ(r.err.rfind("flightsim: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// --- 1. gnuplot never runs code ---------------------------------------------------------------

// Names that gnuplot would run as commands if pasted into a script unquoted or double-quoted:
// a backquote substitution, a line break then a `!` shell line, a system() call, a macro, and
// quotes that would close a single-quoted string. Each tries to create a file in the working
// directory; none may appear, and the picture is drawn.
TEST(OutputsPlot, NoNameRunsCodeInGnuplot) {
  const fs::path dir = ScratchDir("gnuplot");
  struct Case {
    std::string yaml_name;
    std::vector<std::string> planted;  // files the name tries to create
  };
  const std::vector<Case> cases = {{"\"X `touch p1`\"", {"p1"}},
                                   {"\"X\\n!touch p2\\nprint 1\"", {"p2"}},
                                   {"\"X' . system('touch p3') . '\"", {"p3"}},
                                   {"\"'''`touch p4`'\"", {"p4"}},
                                   {"\"@X `touch p5` \\\" `touch p6` \\\\\"", {"p5", "p6"}},
                                   {"\"X\\r\\e[31m\\x7f `touch p7`\"", {"p7"}}};
  for (const Case& c : cases) {
    const std::string aircraft = NavionNamed(dir, c.yaml_name);
    const Result r = Execute(
        {Args({"step", aircraft, "--plot", "out.svg"}, kElevatorStep), dir.string(), {}, {}});
    // A loader that refuses control characters in `name` (exit 1) is as safe as a plot that
    // shows them escaped (exit 0); either way nothing runs. The first name has none: it plots.
    if (&c == &cases.front()) {
      EXPECT_EQ(r.status, 0) << r.err;
    } else {
      EXPECT_TRUE(r.status == 0 || r.status == 1) << c.yaml_name << "\n" << r.err;
    }
    if (r.status == 0) {
      EXPECT_GT(fs::file_size(dir / "out.svg"), 1000u) << c.yaml_name;  // a picture, not empty
    }
    for (const std::string& p : c.planted) EXPECT_FALSE(fs::exists(dir / p)) << c.yaml_name;
    fs::remove(dir / "out.svg");
  }
}

// An --inputs file whose name has backquotes and quotes reaches the plot's title.
TEST(OutputsPlot, AnInputsFileNameRunsNoCode) {
  const fs::path dir = ScratchDir("inputs_name");
  const std::string inputs = "in `touch q1` ' \" $(touch q2).csv";
  fs::copy_file(std::string(FLIGHTSIM_TEST_DATA_DIR) + "/bad/good-inputs.csv", dir / inputs);
  const Result r = Execute(
      {{"sim", Data("navion.yaml"), "--inputs", inputs, "--plot", "s.svg"}, dir.string(), {}, {}});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "s.svg"));
  EXPECT_FALSE(fs::exists(dir / "q1"));
  EXPECT_FALSE(fs::exists(dir / "q2"));
}

// gnuplot runs from an argument vector: a TMPDIR with spaces and quotes works, and without
// gnuplot on the PATH the command says how to install it (the CSV is not left behind).
TEST(OutputsPlot, TmpdirWithQuotesWorksAndAMissingGnuplotIsNamed) {
  const fs::path dir = ScratchDir("tmpdir");
  const fs::path tmp = dir / "t m p ' \" `touch r1`";
  fs::create_directories(tmp);
  const Result r = Execute({Args({"step", Data("navion.yaml"), "--plot", "a.svg"}, kElevatorStep),
                            dir.string(),
                            {"TMPDIR=" + tmp.string()},
                            {}});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "a.svg"));
  EXPECT_FALSE(fs::exists(dir / "r1"));
  EXPECT_TRUE(fs::is_empty(tmp));  // gnuplot's scratch files removed
  const Result none = Execute(
      {Args({"step", Data("navion.yaml"), "--csv", "a.csv", "--plot", "b.svg"}, kElevatorStep),
       dir.string(),
       {"PATH=" + (dir / "no-such-dir").string()},
       {}});
  ExpectOneLineError(none, 1,
                     "--plot: gnuplot is not installed (on Debian/Ubuntu: apt-get install "
                     "gnuplot-nox)");
  EXPECT_FALSE(fs::exists(dir / "a.csv"));
}

// --- 2. outputs never destroy inputs ----------------------------------------------------------

struct Clobber {
  std::string name;
  std::vector<std::string> args;  // in the scratch directory holding nav.yaml and in.csv
  std::string output;             // the path the refusal names
};

void PrintTo(const Clobber& c, std::ostream* os) { *os << c.name; }

class OutputsInput : public ::testing::TestWithParam<Clobber> {};

TEST_P(OutputsInput, AnOutputOntoAnInputIsRefusedAndTheInputKept) {
  const Clobber& c = GetParam();
  const fs::path dir = ScratchDir("clobber");
  fs::copy_file(Data("navion.yaml"), dir / "nav.yaml");
  fs::copy_file(std::string(FLIGHTSIM_TEST_DATA_DIR) + "/bad/good-inputs.csv", dir / "in.csv");
  fs::create_symlink("nav.yaml", dir / "link.csv");
  const std::string yaml = ReadAll((dir / "nav.yaml").string());
  const std::string csv = ReadAll((dir / "in.csv").string());
  const Result r = Execute({c.args, dir.string(), {}, {}});
  ExpectOneLineError(r, 1, "cannot write '" + c.output + "': it is ");
  EXPECT_NE(r.err.find("of this command (choose another output name)"), std::string::npos);
  EXPECT_EQ(ReadAll((dir / "nav.yaml").string()), yaml);
  EXPECT_EQ(ReadAll((dir / "in.csv").string()), csv);
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"in.csv", "link.csv", "nav.yaml"}));
}

INSTANTIATE_TEST_SUITE_P(
    Table, OutputsInput,
    ::testing::Values(
        Clobber{"step_csv", Args({"step", "nav.yaml", "--csv", "nav.yaml"}, kElevatorStep),
                "nav.yaml"},
        Clobber{"step_csv_through_a_link",
                Args({"step", "nav.yaml", "--csv", "link.csv"}, kElevatorStep), "link.csv"},
        Clobber{"step_csv_by_another_path",
                Args({"step", "nav.yaml", "--csv", "./nav.yaml"}, kElevatorStep), "./nav.yaml"},
        Clobber{"freq_csv",
                {"freq", "nav.yaml", "--input", "elevator", "--output", "q", "--csv", "nav.yaml"},
                "nav.yaml"},
        Clobber{"sim_csv_onto_its_inputs",
                {"sim", "nav.yaml", "--inputs", "in.csv", "--csv", "in.csv"},
                "in.csv"}),
    [](const ::testing::TestParamInfo<Clobber>& info) { return info.param.name; });

// A device is written, never replaced by a regular file; its write error is exit 1.
TEST(OutputsDevice, DevNullIsWrittenAndDevFullIsAnError) {
  const Result ok =
      Execute({Args({"step", Data("navion.yaml"), "--csv", "/dev/null"}, kElevatorStep)});
  EXPECT_EQ(ok.status, 0) << ok.err;
  struct stat st;
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const Result full =
      Execute({Args({"step", Data("navion.yaml"), "--csv", "/dev/full"}, kElevatorStep)});
  ExpectOneLineError(full, 1, "cannot write '/dev/full': No space left on device");
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

// A symbolic link is followed: the target is replaced and the link kept.
TEST(OutputsLink, ASymbolicLinkKeepsPointingAtTheNewContent) {
  const fs::path dir = ScratchDir("link");
  std::ofstream(dir / "target.csv") << "old\n";
  fs::create_symlink("target.csv", dir / "link.csv");
  const Result r = Execute(
      {Args({"step", Data("navion.yaml"), "--csv", "link.csv"}, kElevatorStep), dir.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(ReadAll((dir / "target.csv").string()).rfind("t,x,y,z,", 0), 0u);
}

// Another user's write-protected file in a shared directory is not replaced (a rename would
// need only the directory's permission). As root the command runs as nobody.
TEST(OutputsProtected, AFileTheUserCannotWriteIsNotReplaced) {
  const fs::path dir = ScratchDir("protected");
  std::ofstream(dir / "theirs.csv") << "keep\n";
  ::chmod((dir / "theirs.csv").c_str(), 0444);
  const Result r =
      Execute({Args({"step", Data("navion.yaml"), "--csv", "theirs.csv"}, kElevatorStep),
               dir.string(),
               {},
               {},
               std::nullopt,
               true});
  ExpectOneLineError(r, 1, "cannot write 'theirs.csv': Permission denied");
  EXPECT_EQ(ReadAll((dir / "theirs.csv").string()), "keep\n");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"theirs.csv"});
}

// Output names that are not file names.
TEST(OutputsNames, EmptyAndDirectoryNamesAreRefused) {
  const fs::path dir = ScratchDir("names");
  fs::create_directories(dir / "d");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::string nav = Data("navion.yaml");
  for (const Case& c : std::vector<Case>{
           {Args({"step", nav, "--csv", ""}, kElevatorStep),
            "--csv: an output name must not be empty (see --help)"},
           {Args({"step", nav, "--plot", ""}, kElevatorStep),
            "--plot: an output name must not be empty (see --help)"},
           {{"linearize", nav, "--csv-dir", ""}, "--csv-dir: an output name must not be empty"},
           {Args({"step", nav, "--csv", "d/"}, kElevatorStep),
            "cannot write 'd/': the name ends in '/', which makes it a directory"},
           {Args({"step", nav, "--csv", "d"}, kElevatorStep), "cannot write 'd': Is a directory"},
       }) {
    ExpectOneLineError(Execute({c.args, dir.string()}), 1, c.message);
    EXPECT_EQ(Entries(dir), std::vector<std::string>{"d"});
    EXPECT_TRUE(fs::is_empty(dir / "d"));
  }
}

// --- 3. outputs are installed together, only on success --------------------------------------

TEST(OutputsTransaction, AFailedCommandLeavesNoOutput) {
  const fs::path dir = ScratchDir("transaction");
  const std::string nav = Data("navion.yaml");
  // A bad --plot path after a good --csv: no ok.csv.
  ExpectOneLineError(Execute({Args({"step", nav, "--csv", "ok.csv", "--plot", "/nonexistent/x.svg"},
                                   kElevatorStep),
                              dir.string()}),
                     1, "cannot write '/nonexistent/x.svg': No such file or directory");
  EXPECT_TRUE(Entries(dir).empty());
  // linearize --csv-dir DIR with DIR/A_lon.csv a directory: no A_full.csv, B_full.csv.
  fs::create_directories(dir / "m" / "A_lon.csv");
  ExpectOneLineError(Execute({{"linearize", nav, "--csv-dir", "m"}, dir.string()}), 1,
                     "cannot write 'm/A_lon.csv': Is a directory");
  EXPECT_EQ(Entries(dir / "m"), std::vector<std::string>{"A_lon.csv"});
  // The same command without the obstacle writes all six.
  fs::remove(dir / "m" / "A_lon.csv");
  EXPECT_EQ(Execute({{"linearize", nav, "--csv-dir", "m"}, dir.string()}).status, 0);
  EXPECT_EQ(Entries(dir / "m"), (std::vector<std::string>{"A_full.csv", "A_lat.csv", "A_lon.csv",
                                                          "B_full.csv", "B_lat.csv", "B_lon.csv"}));
}

// A run that leaves the model's validity (the Navion into the ground) is exit 2: no summary on
// stdout, no CSV.
TEST(OutputsTransaction, NoSolutionLeavesStdoutEmptyAndNoCsv) {
  const fs::path dir = ScratchDir("nosolution");
  const std::vector<std::string> crash = {"step",    Data("navion.yaml"), "--altitude",  "100",
                                          "--input", "elevator",          "--amplitude", "3"};
  ExpectOneLineError(Execute({crash, dir.string()}), 2, "left the model's validity at t = ");
  ExpectOneLineError(Execute({Args(crash, {"--csv", "c.csv"}), dir.string()}), 2,
                     "altitude below 0 m (ground)");
  ExpectOneLineError(Execute({Args(crash, {"--csv", "-"}), dir.string()}), 2,
                     "altitude below 0 m (ground)");
  EXPECT_TRUE(Entries(dir).empty());
}

// --- 4. write errors on standard output -------------------------------------------------------

TEST(OutputsStdout, AWriteErrorOnStandardOutputIsExit1) {
  const std::vector<std::string> trim = {"trim", Data("navion.yaml"), "--json"};
  const Result full = Execute({trim, "", {}, "/dev/full"});
  ExpectOneLineError(full, 1, "cannot write standard output: No space left on device");
  const Result closed = Execute({trim, "", {}, "closed"});
  ExpectOneLineError(closed, 1, "cannot write standard output: Bad file descriptor");
  const Result csv = Execute(
      {Args({"step", Data("navion.yaml"), "--csv", "-"}, kElevatorStep), "", {}, "/dev/full"});
  ExpectOneLineError(csv, 1, "cannot write standard output: No space left on device");
  // With nothing to print, a closed stdout is no error.
  const fs::path dir = ScratchDir("closed");
  const Result quiet =
      Execute({Args({"step", Data("navion.yaml"), "--csv", "x.csv"}, kElevatorStep),
               dir.string(),
               {},
               "closed"});
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_TRUE(fs::exists(dir / "x.csv"));
}

// --- 5. one clean line ------------------------------------------------------------------------

// Control characters and invalid UTF-8 in what a message echoes (here the aircraft path and an
// unknown command) are escaped visibly: one line, no raw escape byte.
TEST(OutputsMessages, EchoedControlCharactersAreEscaped) {
  struct Case {
    std::vector<std::string> args;
    std::string shown;  // how the echoed part must read
  };
  for (const Case& c : std::vector<Case>{
           {{"trim", "/nonexistent/a\nflightsim: forged.yaml"}, "a\\nflightsim: forged.yaml"},
           {{"trim", "/nonexistent/\x1b[31mred\x7f\r\t.yaml"}, "\\x1b[31mred\\x7f\\r\\t.yaml"},
           {{"trim", "/nonexistent/\xff\xc0\xaf-\xc2\x9b-\xe2\x80\xae-\xce\xb8.yaml"},
            "\\xff\\xc0\\xaf-\\u009b-\\u202e-\xce\xb8.yaml"},
           {{"tr\nim"}, "unknown command 'tr\\nim'"}}) {
    const Result r = Execute({c.args});
    ExpectOneLineError(r, 1, c.shown);
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  }
}

// --- 6. signals -------------------------------------------------------------------------------

// linearize --csv-dir DIR stages six files; B_lat.csv, the last, is a FIFO, whose open blocks until
// a reader comes. While it blocks the other five are temporaries; the signal removes them all.
TEST(OutputsSignals, ASignalDuringTheWritesRemovesTheTemporaries) {
  struct Case {
    int signal;
    std::string line;
  };
  for (const Case& c :
       std::vector<Case>{{SIGINT, "flightsim: interrupted by SIGINT; temporary files removed\n"},
                         {SIGTERM, "flightsim: terminated by SIGTERM; temporary files removed\n"},
                         {SIGHUP, "flightsim: hung up (SIGHUP); temporary files removed\n"}}) {
    const fs::path dir = ScratchDir("signal");
    ASSERT_EQ(::mkfifo((dir / "B_lat.csv").c_str(), 0644), 0);
    const std::string out = Capture("out"), err = Capture("err");
    const pid_t pid =
        Start({{"linearize", Data("navion.yaml"), "--csv-dir", dir.string()}}, out, err);
    // Wait (up to 60 s on a loaded machine) for the five temporaries.
    for (int i = 0; i < 6000 && Entries(dir).size() < 6; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(Entries(dir).size(), 6u);
    ::kill(pid, c.signal);
    const Result r = Finish(pid, out, err);
    EXPECT_EQ(r.status, 128 + c.signal) << r.err;
    EXPECT_EQ(r.err, c.line);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(Entries(dir), std::vector<std::string>{"B_lat.csv"});
  }
}

// The reader of a FIFO output (or of standard output, `| head`) goes away during the commit:
// SIGPIPE removes the staged plot's temporary too.
TEST(OutputsSignals, ABrokenPipeRemovesTheTemporaries) {
  const fs::path dir = ScratchDir("pipe");
  ASSERT_EQ(::mkfifo((dir / "f.csv").c_str(), 0644), 0);
  const std::string out = Capture("out"), err = Capture("err");
  // 60 s at 100 Hz: about 2 MB of CSV, more than a pipe holds.
  const pid_t pid =
      Start({Args({"step", Data("navion.yaml"), "--csv", "f.csv", "--plot", "p.svg", "--input",
                   "elevator", "--amplitude", "1", "--duration", "60", "--rate", "100"},
                  {}),
             dir.string()},
            out, err);
  const int reader = ::open((dir / "f.csv").c_str(), O_RDONLY);  // waits for flightsim's open
  ASSERT_GE(reader, 0);
  for (int i = 0; i < 6000 && Entries(dir).size() < 2; ++i)  // the plot's temporary
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(Entries(dir).size(), 2u);
  ::close(reader);
  const Result r = Finish(pid, out, err);
  EXPECT_EQ(r.status, 128 + SIGPIPE) << r.err;
  EXPECT_EQ(r.err, "flightsim: an output's reader went away (SIGPIPE); temporary files removed\n");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"f.csv"});
}

// A write past `ulimit -f` is a write error (SIGXFSZ ignored, EFBIG reported), and the
// temporary is removed.
TEST(OutputsSignals, TheFileSizeLimitIsReportedAndLeavesNoTemporary) {
  const fs::path dir = ScratchDir("fsize");
  const Result r = Execute({Args({"step", Data("navion.yaml"), "--csv", "big.csv"}, kElevatorStep),
                            dir.string(),
                            {},
                            {},
                            rlim_t{4096}});
  ExpectOneLineError(r, 1, "cannot write 'big.csv': file size limit exceeded (File too large)");
  EXPECT_TRUE(Entries(dir).empty());
}

}  // namespace
}  // namespace flightsim::testing
