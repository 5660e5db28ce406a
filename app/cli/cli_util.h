#pragma once
#include <CLI/CLI.hpp>
#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/planning/sliding_planner.h"

namespace glissade::cli {

using io::writeFileAtomic;

/// Prints JSON (indented) to stdout.
void printJson(const nlohmann::json& j);

/// Seconds since an arbitrary origin (steady clock).
double now();

/// The p-th percentile of v by linear interpolation between order statistics (numpy's
/// default); NaN when v is empty.
double percentile(std::vector<double> v, double p);

/// --out FOLDER: refused at once when the path is an existing file (it is created if missing).
CLI::Validator outputFolder();
/// --out FILE: refused at once when the path is an existing folder or its parent is a file.
CLI::Validator outputFile();

/// --planner NAME: stage 1's search, one of planning::searchName's names (default glissade).
void addPlannerOption(CLI::App* sub, planning::Search& search);

/// Set by SIGINT or SIGTERM once catchInterrupts() has run: planning stops as on Cancel and the
/// command writes nothing. A second signal ends the process at once.
const std::atomic<bool>* catchInterrupts();
/// The exit code for a run the signal stopped: 128 + the signal, as shells report it.
int interruptedExitCode();

}  // namespace glissade::cli
