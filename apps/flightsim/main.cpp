// flightsim: dispatches to one command; turns errors into one line and the exit status of the
// interface (1 bad usage or input, 2 no solution). The command's outputs are a transaction
// (output_file.hpp): standard output is buffered, and the files and the buffer are installed
// only when the command has succeeded.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <iterator>
#include <string>

#include "commands.hpp"
#include "flag_vocabulary.hpp"
#include "flightsim/errors.hpp"
#include "number_flags.hpp"
#include "output_file.hpp"
#include "printable.hpp"
#include "temporary_files.hpp"

namespace {

// The message on stderr, one line whatever it echoes; what was staged is discarded.
int Fail(const std::string& message, int status) {
  flightsim::cli::DiscardOutputs();
  std::cerr << "flightsim: " << flightsim::cli::Printable(message) << "\n";
  return status;
}

// Every option that names an output (--csv FILE, --csv-dir DIR, --plot FILE) refuses an empty name,
// which would otherwise read as the option not given.
void RefuseEmptyOutputNames(CLI::App& app) {
  const CLI::Validator not_empty(
      [](std::string& value) {
        return value.empty() ? std::string("an output name must not be empty") : std::string();
      },
      "");
  for (CLI::App* sub : app.get_subcommands({}))
    for (CLI::Option* option : sub->get_options())
      if (option->check_lname("csv") || option->check_lname("csv-dir") ||
          option->check_lname("plot"))
        option->check(not_empty);
}

// std::cout goes to `buffer` for the life of the object.
class CaptureStandardOutput {
 public:
  explicit CaptureStandardOutput(flightsim::cli::StandardOutputBuffer& buffer)
      : saved_(std::cout.rdbuf(&buffer)) {}
  ~CaptureStandardOutput() { Restore(); }
  CaptureStandardOutput(const CaptureStandardOutput&) = delete;
  CaptureStandardOutput& operator=(const CaptureStandardOutput&) = delete;
  void Restore() {
    if (saved_) std::cout.rdbuf(saved_);
    saved_ = nullptr;
  }

 private:
  std::streambuf* saved_;
};

// Every command by the name it registers, in the order of the help.
struct Command {
  const char* name;
  void (*add)(CLI::App&);
};
constexpr Command kCommands[] = {{"trim", flightsim::cli::AddTrimCommand},
                                 {"linearize", flightsim::cli::AddLinearizeCommand},
                                 {"derivs", flightsim::cli::AddDerivsCommand},
                                 {"modes", flightsim::cli::AddModesCommand},
                                 {"sweep", flightsim::cli::AddSweepCommand},
                                 {"step", flightsim::cli::AddStepCommand},
                                 {"impulse", flightsim::cli::AddImpulseCommand},
                                 {"doublet", flightsim::cli::AddDoubletCommand},
                                 {"sim", flightsim::cli::AddSimCommand},
                                 {"cg-sweep", flightsim::cli::AddCgSweepCommand},
                                 {"tf", flightsim::cli::AddTfCommand},
                                 {"freq", flightsim::cli::AddFreqCommand},
                                 {"loop", flightsim::cli::AddLoopCommand},
                                 {"check", flightsim::cli::AddCheckCommand},
                                 {"loads", flightsim::cli::AddLoadsCommand}};

}  // namespace

int main(int argc, char** argv) {
  flightsim::cli::ReserveStandardDescriptors();
  flightsim::cli::InstallSignalCleanup();
  CLI::App app{"flightsim: trim, linearize, analyse and simulate aircraft flight dynamics"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every command");
  app.set_version_flag("--version", std::string("flightsim ") + FLIGHTSIM_VERSION);
  // The invoked command alone when argv[1] names one (building every command's options was a
  // large part of a short process: docs/performance.md); all of them for --help, --version and
  // an unknown command, whose message lists them.
  const auto named =
      std::find_if(std::begin(kCommands), std::end(kCommands),
                   [&](const Command& c) { return argc > 1 && std::string(argv[1]) == c.name; });
  for (const Command& c : kCommands)
    if (named == std::end(kCommands) || &c == named) c.add(app);
  RefuseEmptyOutputNames(app);
  flightsim::cli::RequireDecimalNumbers(app);
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known)
      return Fail(std::string("unknown command '") + argv[1] + "'; commands: " + names, 1);
  }
  flightsim::cli::StandardOutputBuffer standard_output;
  try {
    CaptureStandardOutput capture(standard_output);
    try {
      app.parse(argc, argv);  // runs the command
    } catch (const CLI::CallForHelp& e) {
      capture.Restore();
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      capture.Restore();
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      capture.Restore();
      return app.exit(e);
    } catch (const flightsim::cli::FailedVerdict& e) {
      capture.Restore();
      flightsim::cli::CommitOutputs(standard_output.text());
      std::cerr << "flightsim: " << flightsim::cli::Printable(e.what()) << "\n";
      return 1;
    }
    capture.Restore();
    flightsim::cli::CommitOutputs(standard_output.text());
  } catch (const CLI::ParseError& e) {
    return Fail(std::string(e.what()) + " (see --help)", 1);
  } catch (const flightsim::InputError& e) {
    return Fail(flightsim::cli::InCliWords(e.what(), app), 1);
  } catch (const flightsim::NoSolutionError& e) {
    return Fail(flightsim::cli::InCliWords(e.what(), app), 2);
  } catch (const std::exception& e) {
    return Fail(std::string("internal error: ") + e.what(), 3);
  }
  return 0;
}
