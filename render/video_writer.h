#pragma once
#include <functional>
#include <optional>
#include <string>

#include "core/scene/scene.h"
#include "core/walk/walk_trajectory.h"
#include "render/camera.h"
#include "render/draw_list.h"

namespace glissade::render {

struct VideoOptions {
  int width = 1280, height = 720;  ///< even, 16 to 4096
  double fps = 30;
  std::optional<Camera> camera;  ///< else the default view of the scene
  Overlays overlays;
  const Replay* replay = nullptr;  ///< drawn over the walk, at the same times
};

/// ffmpeg on PATH, or empty.
std::string findFfmpeg();

/// Renders the walk frame by frame through OSMesa and encodes it with ffmpeg (H.264 MP4) under
/// a temporary name, renamed when done. `progress(frame, frames)` returning false stops it
/// (nothing is left behind). Returns the frames written; throws std::runtime_error naming the
/// file (no ffmpeg, bad size, ffmpeg failing, stopped).
int writeWalkVideo(const scene::Scene& s, const walk::WalkTrajectory& walk, const VideoOptions& o,
                   const std::string& out, const std::function<bool(int, int)>& progress = nullptr);

}  // namespace glissade::render
