#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace glissade::cli {

/// A subcommand and what it runs once parsed. run returns the exit code; it may throw, and
/// main turns the exception into one line on stderr and exit code 1.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command addCheckRobot(CLI::App& app);
Command addCheckScene(CLI::App& app);
Command addPlan(CLI::App& app);
Command addVerify(CLI::App& app);
Command addBench(CLI::App& app);
Command addPreviewGains(CLI::App& app);
Command addWalkInPlace(CLI::App& app);
Command addRender(CLI::App& app);
Command addVideo(CLI::App& app);
Command addPlot(CLI::App& app);
Command addSetupRobot(CLI::App& app);
Command addSimulate(CLI::App& app);
Command addDrag(CLI::App& app);

}  // namespace glissade::cli
