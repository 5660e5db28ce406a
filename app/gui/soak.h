#pragma once
#include <functional>

namespace glissade::gui {

class MainWindow;

/// `glissade --soak N SCENE`: plans the open scene and plays its walk for a second, N times in a
/// row, printing the resident memory after each run and, at the end, its growth after the first
/// run. `done(ok)` runs once the last run ends; ok is false when a plan failed.
void startSoak(MainWindow& w, int runs, std::function<void(bool ok)> done);

/// Resident set size of this process, in bytes (Linux /proc/self/statm).
long residentBytes();

}  // namespace glissade::gui
