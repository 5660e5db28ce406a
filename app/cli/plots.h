#pragma once
#include <string>

namespace glissade::cli {

/// Writes the walk in dir (walk.csv, footsteps.csv) as the paper's figures into out:
/// com_zmp_x, com_zmp_y and top_view, each as PNG and SVG.
void writePlots(const std::string& dir, const std::string& out);

/// Creates the QApplication Qt Charts needs, on the offscreen platform (no display), once.
void ensureOffscreenQt();

}  // namespace glissade::cli
