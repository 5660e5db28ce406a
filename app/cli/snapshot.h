#pragma once
#include <optional>
#include <string>

#include "core/scene/scene.h"
#include "core/walk/walk_trajectory.h"
#include "render/camera.h"
#include "render/draw_list.h"

namespace glissade::cli {

struct SnapshotOptions {
  int width = 1280, height = 720;
  std::optional<render::Camera> camera;  ///< default: frame the whole scene
  render::Overlays overlays;
};

/// Renders the scene with the robot at q (and the walk's overlays at time t when given) through
/// an OSMesa context, and writes a PNG.
void writeSnapshot(const scene::Scene& scene, const Eigen::VectorXd& q,
                   const walk::WalkTrajectory* walk, double t, const SnapshotOptions& options,
                   const std::string& png);

}  // namespace glissade::cli
