#pragma once
#include <optional>
#include <string>

#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"
#include "core/walk/walk_trajectory.h"
#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gl_renderer.h"
#include "render/osmesa_context.h"

namespace glissade::cli {

struct SnapshotOptions {
  int width = 1280, height = 720;
  std::optional<render::Camera> camera;  ///< else the named view of the whole scene
  std::string view = "default";
  render::Overlays overlays;
};

/// What a still shows besides the scene and the robot.
struct SnapshotContent {
  const planning::SlidingPath* path = nullptr;
  const walk::WalkTrajectory* walk = nullptr;
  double t = 0;  ///< walk time of the overlays
};

/// The scene, the robot at q and the content's overlays; scene_box gets the bounds of the scene
/// and the robot (what the default camera frames).
render::DrawList sceneDrawList(const scene::Scene& scene, const Eigen::VectorXd& q,
                               const SnapshotContent& content, const render::Overlays& on,
                               Eigen::AlignedBox3d* scene_box = nullptr);

/// An OSMesa context and a renderer, kept for many frames.
class OffscreenView {
 public:
  OffscreenView();
  std::vector<std::uint8_t> image(const render::DrawList& list, const render::Camera& camera,
                                  int width, int height);

 private:
  render::OsmesaContext context_;
  render::GlRenderer renderer_;
};

/// Renders the scene with the robot at q, the goal, the path and the walk's overlays at time t
/// (where given and switched on) through an OSMesa context, and writes a PNG.
void writeSnapshot(const scene::Scene& scene, const Eigen::VectorXd& q,
                   const SnapshotContent& content, const SnapshotOptions& options,
                   const std::string& png);

}  // namespace glissade::cli
