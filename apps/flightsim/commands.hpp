// Each command registers itself on the top-level app; main.cpp only dispatches.
#pragma once

namespace CLI {
class App;
}

namespace flightsim::cli {

void AddTrimCommand(CLI::App& app);
void AddLinearizeCommand(CLI::App& app);
void AddDerivsCommand(CLI::App& app);
void AddModesCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);
void AddStepCommand(CLI::App& app);
void AddImpulseCommand(CLI::App& app);
void AddDoubletCommand(CLI::App& app);
void AddSimCommand(CLI::App& app);
void AddCgSweepCommand(CLI::App& app);
void AddTfCommand(CLI::App& app);
void AddFreqCommand(CLI::App& app);
void AddLoopCommand(CLI::App& app);
void AddCheckCommand(CLI::App& app);
void AddLoadsCommand(CLI::App& app);

}  // namespace flightsim::cli
