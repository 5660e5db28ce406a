// glissade-cli: the headless front end. Wiring only: each command lives in its own file.
#include <iostream>

#include "app/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"Glissade: whole-body walking motions for humanoid robots (headless)"};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version", std::string("glissade-cli ") + GLISSADE_VERSION + " (" + GLISSADE_COMMIT + ")");
  // A mistake on the command line: the error, then the usage of the command it was for, once.
  app.failure_message([](const CLI::App* top, const CLI::Error& e) {
    const CLI::App* cmd = top;
    std::string name = "glissade-cli";
    while (!cmd->get_subcommands().empty()) {
      cmd = cmd->get_subcommands().front();
      name += " " + cmd->get_name();
    }
    std::string usage = cmd->help();
    usage = usage.substr(usage.find("Usage:") + 7);  // "NAME [OPTIONS] ..."
    usage = usage.substr(usage.find(' '), usage.find('\n') - usage.find(' '));
    return "glissade-cli: " + std::string(e.what()) + "\nUsage: " + name + usage + "\nSee '" +
           name + " --help'.\n";
  });
  const std::vector<glissade::cli::Command> commands = {
      glissade::cli::addCheckRobot(app),  glissade::cli::addCheckScene(app),
      glissade::cli::addPlan(app),        glissade::cli::addVerify(app),
      glissade::cli::addBench(app),       glissade::cli::addPreviewGains(app),
      glissade::cli::addWalkInPlace(app), glissade::cli::addRender(app),
      glissade::cli::addVideo(app),       glissade::cli::addPlot(app),
      glissade::cli::addSetupRobot(app),  glissade::cli::addSimulate(app),
      glissade::cli::addDrag(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    for (const auto& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const std::exception& e) {
    std::cerr << "glissade-cli: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
