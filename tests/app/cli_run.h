#pragma once
// Runs the real glissade-cli binary (GLISSADE_CLI) for the CLI tests.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

struct CliRun {
  int code;
  std::string out;
  std::string err;
};

// Plans in tests stop after a number of samples, not seconds, so that their verdict is the same
// on a sanitized build ten times slower.
const std::string kByWork = " --timeout 1000000 --max-samples 50000";

inline CliRun run(const std::string& args, const std::string& env = "") {
  // ctest runs tests in parallel processes: one stderr file per process and call.
  static int calls = 0;
  const std::string err_file =
      (std::filesystem::temp_directory_path() /
       ("glissade_cli_" + std::to_string(getpid()) + "_" + std::to_string(calls++) + ".err"))
          .string();
  const std::string cmd = env + std::string(GLISSADE_CLI) + " " + args + " 2>" + err_file;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  std::ifstream e(err_file);
  std::string err((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_file);
  return {WEXITSTATUS(status), out, err};
}
