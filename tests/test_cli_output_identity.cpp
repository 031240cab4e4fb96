// No output of any command replaces a file the command read (issue 27 item 3): every file
// written (--csv, --plot, linearize's --csv-dir) pointed at the aircraft, at a model it names, at
// a loop spec or at an input history — by its own name, spelled differently, through a hard or a
// symbolic link — is exit 1 with one line naming the output, and the input is unchanged. The
// models are copies in a scratch directory, so a regression clobbers no file of the repository.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kF16Files = {"f16.yaml", "F16_aero.dml", "F16_prop.dml",
                                            "F16_inertia.dml"};

// A scratch copy of the F-16 (its aircraft file and the models it names), of the Navion, the
// Cessna 172, the B747 and its pitch-attitude loop spec, and of an input history; links to the
// aero model, the spec and the Cessna.
struct Scratch {
  fs::path dir;
  std::vector<std::pair<fs::path, std::string>> originals;  // every input and its bytes

  Scratch() {
    dir =
        fs::path(::testing::TempDir()) / ("flightsim_output_identity_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "matrices");
    for (const std::string& f : kF16Files) Copy(Data(f), f);
    Copy(Data("navion.yaml"), "navion.yaml");
    Copy(Data("cessna172.yaml"), "cessna.yaml");
    Copy(Data("b747-cruise.yaml"), "b747.yaml");
    Copy(Data("loops/b747-pitch-attitude.yaml"), "pitch.yaml");
    std::ofstream(dir / "inputs.csv") << "t,elevator\n0,0\n0.5,-0.01\n1,0\n";
    originals.push_back({dir / "inputs.csv", ReadAll((dir / "inputs.csv").string())});
    fs::create_hard_link(dir / "F16_aero.dml", dir / "aero-hard.csv");
    fs::create_symlink(dir / "F16_aero.dml", dir / "aero-link.svg");
    fs::create_symlink("pitch.yaml", dir / "pitch-link.svg");
    fs::create_symlink("cessna.yaml", dir / "cessna-link.svg");
    fs::create_symlink("../F16_aero.dml", dir / "matrices" / "A_lon.csv");
  }
  ~Scratch() { fs::remove_all(dir); }

  void Copy(const std::string& from, const std::string& to) {
    fs::copy_file(from, dir / to);
    originals.push_back({dir / to, ReadAll(from)});
  }
  std::string operator()(const std::string& name) const { return (dir / name).string(); }
};

struct Case {
  std::string args;    // after `flightsim`, from the scratch directory
  std::string output;  // the output path as given, named by the message
};

std::vector<Case> Cases(const Scratch& s) {
  const std::string f16 = s("f16.yaml");  // a step, impulse or doublet needs a size (0.01 rad)
  const std::string aero = s("F16_aero.dml");
  const std::string pitch = " --spec " + s("pitch.yaml") + " --nonlinear --duration 1 --rate 10";
  return {
      // The issue's cases: a model the aircraft names, by its name and spelled differently.
      {"step " + f16 + " --input elevator --amplitude 0.01 --duration 1 --csv " + aero, aero},
      {"freq " + f16 + " --csv " + s("F16_prop.dml"), s("F16_prop.dml")},
      {"sweep " + f16 + " --csv " + s("F16_inertia.dml"), s("F16_inertia.dml")},
      {"modes " + f16 + " --perturb alpha=1 --duration 1 --csv ./F16_aero.dml", "./F16_aero.dml"},
      {"loop b747.yaml" + pitch + " --csv pitch.yaml", "pitch.yaml"},
      // The aircraft file itself, an input history, the spec by a different spelling.
      {"impulse " + f16 + " --input elevator --amplitude 0.01 --duration 1 --csv " + f16, f16},
      {"sim navion.yaml --inputs inputs.csv --csv " + s("inputs.csv"), s("inputs.csv")},
      {"loop " + s("b747.yaml") + pitch + " --csv " + s("./pitch.yaml"), s("./pitch.yaml")},
      // A hard link and a symbolic link to the model: the same file under another name.
      {"doublet " + f16 + " --input elevator --amplitude 0.01 --duration 1 --csv aero-hard.csv",
       "aero-hard.csv"},
      {"sim " + f16 + " --inputs inputs.csv --csv " + s("aero-hard.csv"), s("aero-hard.csv")},
      {"loop " + f16 + " --input elevator --output theta --pid -2,-0.5,-1 --csv aero-hard.csv",
       "aero-hard.csv"},
      // Pictures (--plot FILE.svg) through the symbolic link.
      {"step " + f16 + " --input elevator --amplitude 0.01 --duration 1 --plot aero-link.svg",
       "aero-link.svg"},
      {"freq " + f16 + " --plot aero-link.svg", "aero-link.svg"},
      {"modes " + f16 + " --perturb alpha=1 --duration 1 --plot aero-link.svg", "aero-link.svg"},
      {"sweep " + f16 + " --speed 150:200:50 --plot aero-link.svg", "aero-link.svg"},
      {"cg-sweep cessna.yaml --plot cessna-link.svg",
       "cessna-link.svg"},  // (needs a configuration)
      {"tf " + f16 + " --plot aero-link.svg", "aero-link.svg"},
      {"loop " + f16 + " --input elevator --output theta --pid -2,-0.5,-1 --plot aero-link.svg",
       "aero-link.svg"},
      {"loop b747.yaml" + pitch + " --plot pitch-link.svg", "pitch-link.svg"},
      // linearize's matrices: one of them a link to the model.
      {"linearize " + f16 + " --csv-dir matrices", "matrices/A_lon.csv"},
  };
}

TEST(CliOutputIdentity, NoOutputReplacesAFileTheCommandRead) {
  const Scratch scratch;
  for (const Case& c : Cases(scratch)) {
    SCOPED_TRACE(c.args);
    // 120 s: the slowest case (a nonlinear F-16 run and a gnuplot picture) takes a few seconds;
    // the limit only keeps a regression from hanging the suite.
    const CliResult r = RunCli(c.args, 120, scratch.dir.string());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err.rfind("flightsim: cannot write '" + c.output + "': it is ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("of this command (choose another output name)"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
    EXPECT_TRUE(r.out.empty()) << r.out;
    for (const auto& [path, bytes] : scratch.originals)
      EXPECT_EQ(ReadAll(path.string()), bytes) << path << " was changed";
    EXPECT_TRUE(fs::is_symlink(scratch.dir / "aero-link.svg"));
    EXPECT_TRUE(fs::is_symlink(scratch.dir / "matrices" / "A_lon.csv"));
    EXPECT_EQ(fs::hard_link_count(scratch.dir / "F16_aero.dml"), 2u);
  }
  // No temporary is left beside the inputs.
  for (const auto& entry : fs::recursive_directory_iterator(scratch.dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

// The same commands with an output that is not an input still write it: the refusal above is
// the identity, not the directory or the name's form.
TEST(CliOutputIdentity, AnOutputBesideTheInputsIsWritten) {
  const Scratch scratch;
  const CliResult r =
      RunCli("step " + scratch("f16.yaml") +
                 " --input elevator --amplitude 0.01 --duration 1 --csv ./F16_aero.csv",
             120, scratch.dir.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ReadAll(scratch("F16_aero.csv")).rfind("t,", 0), 0u);  // the CSV's header
}

// The one place: every library loader the command line calls (LoadAircraft, daveml::LoadModel,
// LoadLoopSpec, LoadInputHistory, LoadLoadsStates) is called from apps/flightsim/cli_common.cpp,
// whose doors register what was read; a command that called one directly would forget its inputs.
TEST(CliOutputIdentity, OnlyTheLoadersOfCliCommonRead) {
  const fs::path apps = fs::path(FLIGHTSIM_DATA_DIR) / ".." / "apps" / "flightsim";
  const std::regex loader(
      R"(\b(LoadAircraft|LoadModel|LoadLoopSpec|LoadInputHistory|LoadLoadsStates)\s*\()");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(apps)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".cpp" && entry.path().extension() != ".hpp") continue;
    ++files;
    const std::string text = ReadAll(entry.path().string());
    const bool calls = std::regex_search(text, loader);
    EXPECT_EQ(calls, name == "cli_common.cpp") << name;
  }
  EXPECT_GT(files, 20);  // the directory was found
}

}  // namespace
}  // namespace flightsim::testing
