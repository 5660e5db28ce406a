// glissade-cli drag: an object dragged in steps, the plan following it as the app's live mode
// replans (issue 38), each step rendered headless: the frames and a contact sheet of them.
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/walk/scene_replan.h"
#include "core/walk/walk_check.h"
#include "render/offscreen_view.h"
#include "render/png_file.h"
#include "render/scene_draw.h"

namespace glissade::cli {

namespace {

struct DragArgs {
  std::string scene, object, out, size = "640x400", camera = "default";
  std::vector<double> by;
  int steps = 4, columns = 0;
  double at = 0.5;
  std::optional<double> timeout;
  std::optional<long> max_samples;
};

int objectIndex(const scene::Scene& s, const std::string& name) {
  std::string names;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    if (s.objects[i].name == name) return static_cast<int>(i);
    names += (names.empty() ? "" : ", ") + s.objects[i].name;
  }
  throw std::runtime_error(s.path + ": no object named '" + name + "' (it has: " + names + ")");
}

// Frames side by side, `columns` to a row, on the background's colour.
std::vector<std::uint8_t> contactSheet(const std::vector<std::vector<std::uint8_t>>& frames, int w,
                                       int h, int columns, int& sheet_w, int& sheet_h) {
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns, gap = 4;
  sheet_w = columns * w + (columns - 1) * gap;
  sheet_h = rows * h + (rows - 1) * gap;
  std::vector<std::uint8_t> sheet(static_cast<size_t>(sheet_w) * sheet_h * 4, 255);
  for (size_t f = 0; f < frames.size(); ++f) {
    const int x0 = static_cast<int>(f) % columns * (w + gap),
              y0 = static_cast<int>(f) / columns * (h + gap);
    for (int y = 0; y < h; ++y)
      std::copy_n(&frames[f][static_cast<size_t>(y) * w * 4], w * 4,
                  &sheet[(static_cast<size_t>(y0 + y) * sheet_w + x0) * 4]);
  }
  return sheet;
}

int run(const DragArgs& a) {
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 4096 || h > 4096)
    throw std::runtime_error("--size " + a.size + ": expected WxH, 16 to 4096 pixels each");
  if (a.by.size() != 2 && a.by.size() != 3)
    throw std::runtime_error("--by: expected dx,dy or dx,dy,dz in metres");
  render::namedView(a.camera, Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()),
                    1);  // an unknown name fails before any work
  scene::Scene s = scene::loadScene(a.scene);
  if (a.timeout) s.planner.timeout = *a.timeout;
  if (a.max_samples) s.planner.max_samples = *a.max_samples;
  const int k = objectIndex(s, a.object);
  const Eigen::Vector3d by(a.by[0], a.by[1], a.by.size() == 3 ? a.by[2] : 0.0);
  const std::atomic<bool>* interrupted = catchInterrupts();
  walk::ScenePlan last = walk::planScene(s, collision::CollisionModel(s.robot, s.obstacles), true,
                                         planning::Termination(s.planner.timeout, interrupted));
  if (!last.ok(true))
    throw std::runtime_error(a.scene + ": the scene does not plan before the drag: " +
                             (last.walk ? last.walk->message : last.sliding.message));
  std::filesystem::create_directories(a.out);
  render::OffscreenView view;
  std::optional<render::Camera> camera;  // the first frame's, kept: only the object moves
  std::vector<std::vector<std::uint8_t>> frames;
  auto draw = [&](const scene::Scene& sc, const walk::ScenePlan& plan, bool stale) {
    const walk::WalkTrajectory& walk = plan.walk->trajectory;
    render::SceneContent content;
    content.walk = &walk;
    content.t = walk.samples.front().t + a.at * walk.duration();
    content.stale = stale;
    Eigen::AlignedBox3d box;
    const render::DrawList list = render::sceneDrawList(
        sc, walk.samples[render::sampleAt(walk, content.t)].q, content, {}, &box);
    if (!camera) camera = render::namedView(a.camera, box, static_cast<double>(w) / h);
    frames.push_back(view.image(list, *camera, w, h));
    std::ostringstream name;
    name << a.out << "/drag_" << std::setw(2) << std::setfill('0') << frames.size() - 1 << ".png";
    render::writePng(name.str(), w, h, frames.back());
  };
  draw(s, last, false);
  int failed = 0;
  for (int step = 1; step <= a.steps; ++step) {
    scene::Scene edited = s;
    edited.objects[k].pose.pretranslate(by / a.steps);
    scene::rebuildEnvironment(edited);
    const collision::CollisionModel cm(edited.robot, edited.obstacles);
    const walk::Replan r = walk::replanScene(
        edited, cm, last, planning::Termination(edited.planner.timeout, interrupted));
    if (interrupted->load()) return interruptedExitCode();
    const Eigen::Vector3d p = edited.objects[k].pose.translation();
    std::cout << "step " << step << ": " << a.object << " at (" << std::fixed
              << std::setprecision(2) << p.x() << ", " << p.y() << "): ";
    if (!r.plan.ok(true)) {  // the old plan drawn faded over the edited scene, as the app does
      ++failed;
      std::cout << "no plan (" << (r.plan.walk ? r.plan.walk->message : r.plan.sliding.message)
                << ")\n";
      draw(edited, last, true);
    } else {
      const bool sound = walk::checkWalk(edited, cm, r.plan.walk->trajectory).ok;
      std::cout << std::setprecision(3) << "path " << r.path_seconds << " s, walk "
                << r.walk_seconds << " s, " << (r.repaired ? "repaired" : "planned whole")
                << ", walk of " << std::setprecision(1) << r.plan.walk->trajectory.duration()
                << " s, verify " << (sound ? "ok" : "FAILED") << "\n";
      failed += !sound;
      last = r.plan;
      draw(edited, last, false);
    }
    s = std::move(edited);  // the drag goes on, as the user's hand does
  }
  int sw = 0, sh = 0;
  const int columns = a.columns > 0 ? a.columns : std::min<int>(3, frames.size());
  const std::vector<std::uint8_t> sheet = contactSheet(frames, w, h, columns, sw, sh);
  render::writePng(a.out + "/drag.png", sw, sh, sheet);
  std::cout << "wrote " << frames.size() << " frames and " << a.out << "/drag.png\n";
  return failed > 0 ? 1 : 0;
}

}  // namespace

Command addDrag(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "drag", "Drag an object in steps, replanning live after each, and render every step");
  auto a = std::make_shared<DragArgs>();
  sub->add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--object", a->object, "Name of the object to drag")->required();
  sub->add_option("--by", a->by, "The whole drag, dx,dy[,dz] (m)")->delimiter(',')->required();
  sub->add_option("--steps", a->steps, "Edits the drag is made of (default 4)")
      ->check(CLI::Range(1, 100));
  sub->add_option("--at", a->at, "Where in each walk its robot is drawn, 0 to 1 (default 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--camera", a->camera, "Named view: default, front, side, top");
  sub->add_option("--timeout", a->timeout, "Seconds each plan may take (default: the scene's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-samples", a->max_samples,
                  "Stop stage 1 after this many samples (default: the scene's; 0: no limit)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--size", a->size, "Each frame's size WxH (default 640x400)");
  sub->add_option("--columns", a->columns, "Frames to a row of drag.png (default up to 3)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", a->out, "Folder for drag_NN.png and drag.png")
      ->required()
      ->check(outputFolder());
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
