// glissade-cli video: renders a walk frame by frame through OSMesa and encodes it with ffmpeg.
#include <cstdio>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "app/cli/simulate.h"
#include "core/scene/scene.h"
#include "core/walk/walk_csv.h"
#include "render/video_writer.h"

namespace glissade::cli {

namespace {

struct VideoArgs {
  std::string scene, walk, simulation, out, size = "1280x720";
  double fps = 30;
};

int run(const VideoArgs& a) {
  const scene::Scene s = scene::loadScene(a.scene);
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 4096 ||
      h > 4096 || w % 2 || h % 2)
    throw std::runtime_error("--size " + a.size + ": expected WxH, even, 16 to 4096 pixels each");
  const walk::WalkTrajectory walk = walk::readWalkCsv(*s.robot, a.walk);
  render::VideoOptions o;
  o.width = w;
  o.height = h;
  o.fps = a.fps;
  std::optional<render::Replay> replay;
  if (!a.simulation.empty()) replay = readReplay(*s.robot, a.simulation);
  o.replay = replay ? &*replay : nullptr;
  const int frames = render::writeWalkVideo(s, walk, o, a.out);
  std::cout << "wrote " << a.out << " (" << frames << " frames, " << w << "x" << h << ", " << a.fps
            << " fps)\n";
  return 0;
}

}  // namespace

Command addVideo(CLI::App& app) {
  auto* sub = app.add_subcommand("video", "Render a walk to an MP4 video (OSMesa and ffmpeg)");
  auto a = std::make_shared<VideoArgs>();
  sub->add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("walk", a->walk, "walk.csv from plan")->required()->check(CLI::ExistingFile);
  sub->add_option("--simulation", a->simulation,
                  "simulation.csv from simulate: the simulated robot drawn over the planned one")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "MP4 file")->required()->check(outputFile());
  sub->add_option("--fps", a->fps, "Frames per second (default 30)")->check(CLI::Range(1.0, 120.0));
  sub->add_option("--size", a->size, "Frame size WxH (default 1280x720)");
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
