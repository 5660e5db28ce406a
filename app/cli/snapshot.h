#pragma once
#include <optional>
#include <string>

#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"
#include "core/walk/walk_trajectory.h"
#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gl_renderer.h"
#include "render/offscreen_view.h"
#include "render/scene_draw.h"

namespace glissade::cli {

struct SnapshotOptions {
  int width = 1280, height = 720;
  std::optional<render::Camera> camera;  ///< else the named view of the whole scene
  std::string view = "default";
  render::Overlays overlays;
  float lod_pixels = 0;  ///< levels of detail within this many pixels (0: full detail)
};

/// Renders the scene with the robot at q, the goal, the path and the walk's overlays at time t
/// (where given and switched on) through an OSMesa context, and writes a PNG.
void writeSnapshot(const scene::Scene& scene, const Eigen::VectorXd& q,
                   const render::SceneContent& content, const SnapshotOptions& options,
                   const std::string& png);

}  // namespace glissade::cli
