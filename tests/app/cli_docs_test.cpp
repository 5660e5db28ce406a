// The CLI as a user meets it: its reference page names every command and option, and a
// mistake on the command line prints the usage once.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>

#include "cli_run.h"
#include "test_util.h"

namespace {

// Words of `text` that start with "--" (options as --help lists them).
std::set<std::string> longOptions(const std::string& text) {
  std::set<std::string> out;
  const std::regex option("(^|[ ,])(--[a-z][a-z0-9-]*)");
  for (std::sregex_iterator it(text.begin(), text.end(), option), end; it != end; ++it)
    out.insert((*it)[2]);
  return out;
}

TEST(Cli, DocsNameEveryCommandAndOption) {
  std::ifstream in(glissade::test::sourcePath("docs/cli.md"));
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(doc.empty());
  const CliRun top = run("--help");
  ASSERT_EQ(top.code, 0);
  const std::string list = top.out.substr(top.out.find("Subcommands:"));
  std::istringstream lines(list);
  std::string line;
  std::getline(lines, line);
  int commands = 0;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string cmd;
    if (!(words >> cmd)) continue;
    ++commands;
    // The command's section: from its heading to the next one.
    const std::string heading = "### `" + cmd + "`";
    const size_t at = doc.find(heading);
    ASSERT_NE(at, std::string::npos)
        << "docs/cli.md has no section " << heading << " (run scripts/cli_reference.sh)";
    const std::string section = doc.substr(at, doc.find("\n### ", at + 1) - at);
    const CliRun help = run(cmd + " --help");
    ASSERT_EQ(help.code, 0) << cmd;
    for (const std::string& option : longOptions(help.out))
      EXPECT_NE(section.find(option), std::string::npos)
          << "docs/cli.md does not document " << cmd << " " << option
          << " (run scripts/cli_reference.sh)";
  }
  EXPECT_GE(commands, 12);
}

TEST(Cli, AMistakeOnTheCommandLinePrintsTheErrorAndTheUsageOnce) {
  const CliRun r = run("plan");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("glissade-cli: scene is required"), std::string::npos) << r.err;
  const size_t usage = r.err.find("Usage: glissade-cli plan [OPTIONS] scene");
  EXPECT_NE(usage, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Usage:", usage + 1), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Run with --help"), std::string::npos) << r.err;
  const CliRun v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("glissade-cli 0.1.0 (", 0), 0u) << v.out;
}

}  // namespace
