// glissade-cli render: a still of a scene, of a path or walk configuration, through OSMesa.
#include <cmath>
#include <iostream>
#include <sstream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "app/cli/simulate.h"
#include "app/cli/snapshot.h"
#include "core/io/csv.h"
#include "core/planning/sliding_path.h"
#include "core/walk/walk_csv.h"

namespace glissade::cli {

namespace {

struct RenderArgs {
  std::string scene, trajectory, simulation, size = "1280x720",
                                             overlays = "com,zmp,footprints,support,path,goal", out;
  std::optional<double> time;
  std::optional<long> frame;
  std::vector<double> eye, target;
  std::string camera = "default";
  float lod = 0;
};

render::Overlays parseOverlays(const std::string& list) {
  render::Overlays o{false, false, false, false, false, false, false};
  const std::pair<const char*, bool*> names[] = {
      {"com", &o.com},         {"zmp", &o.zmp},   {"footprints", &o.footprints},
      {"support", &o.support}, {"path", &o.path}, {"ghosts", &o.ghosts},
      {"goal", &o.goal}};
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item == "none" || item.empty()) continue;
    bool* flag = nullptr;
    for (const auto& [name, f] : names)
      if (item == name) flag = f;
    if (!flag)
      throw std::runtime_error("--overlays: '" + item +
                               "': expected com, zmp, footprints, support, path, ghosts, goal or "
                               "none");
    *flag = true;
  }
  return o;
}

int run(const RenderArgs& a) {
  const scene::Scene s = scene::loadScene(a.scene);
  SnapshotOptions o;
  if (std::sscanf(a.size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 16 ||
      o.height < 16 || o.width > 8192 || o.height > 8192)
    throw std::runtime_error("--size " + a.size + ": expected WxH, 16 to 8192 pixels each");
  if (a.eye.size() == 3 && a.target.size() == 3) {
    render::Camera c;
    c.eye = Eigen::Vector3d(a.eye[0], a.eye[1], a.eye[2]);
    c.target = Eigen::Vector3d(a.target[0], a.target[1], a.target[2]);
    o.camera = c;
  } else if (!a.eye.empty() || !a.target.empty()) {
    throw std::runtime_error("--eye and --target: expected both, as x,y,z");
  }
  o.overlays = parseOverlays(a.overlays);
  o.view = a.camera;
  o.lod_pixels = a.lod;
  render::namedView(o.view, Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()),
                    1);  // an unknown name fails before any work
  Eigen::VectorXd q = s.start_configuration;
  std::optional<walk::WalkTrajectory> walk;
  std::optional<planning::SlidingPath> path;
  double t = 0;
  if (!a.trajectory.empty()) {
    const io::CsvTable table = io::CsvTable::read(a.trajectory);
    if (table.column("t") >= 0 && table.column("support") >= 0) {
      walk = walk::readWalkCsv(*s.robot, a.trajectory);
      t = a.time ? *a.time : a.frame ? walk->samples.front().t + *a.frame * walk->dt : 0.0;
      q = walk->samples[render::sampleAt(*walk, t)].q;
    } else {
      path = planning::readSlidingPathCsv(*s.robot, a.trajectory);
      const long k = std::clamp<long>(a.frame.value_or(0), 0, path->size() - 1);
      q = path->configurations[k];
    }
  }
  std::optional<render::Replay> replay;
  if (!a.simulation.empty()) replay = readReplay(*s.robot, a.simulation);
  writeSnapshot(s, q,
                {path ? &*path : nullptr, walk ? &*walk : nullptr, t, replay ? &*replay : nullptr},
                o, a.out);
  std::cout << "wrote " << a.out << " (" << o.width << "x" << o.height << ")\n";
  return 0;
}

}  // namespace

Command addRender(CLI::App& app) {
  auto* sub = app.add_subcommand("render", "Render a still of a scene through OSMesa (PNG)");
  auto a = std::make_shared<RenderArgs>();
  sub->add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--trajectory", a->trajectory, "walk.csv or sliding_path.csv")
      ->check(CLI::ExistingFile);
  sub->add_option("--simulation", a->simulation,
                  "simulation.csv from simulate: the simulated robot drawn over the planned one")
      ->check(CLI::ExistingFile);
  auto* time = sub->add_option("--time", a->time, "Walk time (s)");
  sub->add_option("--frame", a->frame, "Row of the trajectory")->excludes(time);
  auto* eye =
      sub->add_option("--eye", a->eye, "Camera position x,y,z")->delimiter(',')->expected(3);
  sub->add_option("--camera", a->camera, "Named view: default, front, side, top")->excludes(eye);
  sub->add_option("--target", a->target, "Camera target x,y,z")->delimiter(',')->expected(3);
  sub->add_option("--size", a->size, "Image size WxH (default 1280x720)");
  sub->add_option("--overlays", a->overlays,
                  "Comma-separated: com, zmp, footprints, support, path, ghosts, goal, none");
  sub->add_option("--lod", a->lod,
                  "Draw far objects simplified, within this many pixels of full detail (default 0: "
                  "full detail)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--out", a->out, "PNG file")->required()->check(outputFile());
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
