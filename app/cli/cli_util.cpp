#include "app/cli/cli_util.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>

namespace glissade::cli {

void printJson(const nlohmann::json& j) {
  std::cout << j.dump(2) << "\n";
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace fs = std::filesystem;

CLI::Validator outputFolder() {
  return CLI::Validator(
      [](std::string& p) -> std::string {
        std::error_code ec;
        if (fs::exists(p, ec) && !fs::is_directory(p, ec))
          return "'" + p + "' is an existing file; expected a folder (it is created if missing)";
        return "";
      },
      "FOLDER");
}

CLI::Validator outputFile() {
  return CLI::Validator(
      [](std::string& p) -> std::string {
        std::error_code ec;
        if (fs::is_directory(p, ec)) return "'" + p + "' is a folder; expected a file name";
        for (fs::path d = fs::path(p).parent_path(); !d.empty(); d = d.parent_path()) {
          if (fs::exists(d, ec)) {
            if (!fs::is_directory(d, ec))
              return "'" + d.string() + "' is a file; expected a folder to write '" + p + "' in";
            break;
          }
          if (d == d.parent_path()) break;
        }
        return "";
      },
      "FILE");
}

namespace {

std::atomic<bool> interrupted{false};
std::atomic<int> signal_number{0};

extern "C" void onInterrupt(int sig) {
  if (interrupted.exchange(true)) {  // the second one: the user means it
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  signal_number = sig;
}

}  // namespace

const std::atomic<bool>* catchInterrupts() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  return &interrupted;
}

int interruptedExitCode() {
  return 128 + signal_number.load();
}

void addPlannerOption(CLI::App* sub, planning::Search& search) {
  std::vector<std::string> names;
  for (planning::Search s : {planning::Search::kGlissade, planning::Search::kOmplProjected,
                             planning::Search::kOmplAtlas, planning::Search::kOmplTangentBundle})
    names.push_back(planning::searchName(s));
  sub->add_option_function<std::string>(
         "--planner",
         [&search](const std::string& name) { planning::searchFromName(name, search); },
         "Stage 1's search: glissade (default), ompl-projected, ompl-atlas, ompl-tangent")
      ->check(CLI::IsMember(names));
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double x = p / 100 * (v.size() - 1);
  const size_t i = static_cast<size_t>(x);
  return i + 1 < v.size() ? v[i] + (x - i) * (v[i + 1] - v[i]) : v.back();
}

}  // namespace glissade::cli
