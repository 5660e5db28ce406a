// glissade-cli video: renders a walk frame by frame through OSMesa and encodes it with ffmpeg.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/snapshot.h"
#include "core/walk/walk_csv.h"

namespace glissade::cli {

namespace {

struct VideoArgs {
  std::string scene, walk, out, size = "1280x720";
  double fps = 30;
};

// ffmpeg on PATH, or empty.
std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  for (std::string dir; std::getline(ss, dir, ':');) {
    const std::filesystem::path p = std::filesystem::path(dir) / "ffmpeg";
    if (!dir.empty() && std::filesystem::exists(p)) return p.string();
  }
  return {};
}

int run(const VideoArgs& a) {
  const scene::Scene s = scene::loadScene(a.scene);
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 4096 ||
      h > 4096 || w % 2 || h % 2)
    throw std::runtime_error("--size " + a.size + ": expected WxH, even, 16 to 4096 pixels each");
  const std::string ffmpeg = findFfmpeg();
  if (ffmpeg.empty())
    throw std::runtime_error("ffmpeg is not on PATH: install it (scripts/setup.sh does) to write " +
                             a.out);
  const walk::WalkTrajectory walk = walk::readWalkCsv(*s.robot, a.walk);
  // Written under a temporary name, renamed once ffmpeg has finished.
  const std::string tmp = a.out + ".part.mp4";
  const std::string cmd = "'" + ffmpeg + "' -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                          std::to_string(w) + "x" + std::to_string(h) + " -r " +
                          std::to_string(a.fps) +
                          " -i - -c:v libx264 -pix_fmt yuv420p -movflags +faststart '" + tmp + "'";
  FILE* pipe = popen(cmd.c_str(), "w");
  if (!pipe) throw std::runtime_error("cannot start ffmpeg for " + a.out);
  OffscreenView view;
  Eigen::AlignedBox3d box;
  render::sceneDrawList(s, walk.samples.front().q, {}, {}, &box);
  const render::Camera camera = render::frameBox(box, static_cast<double>(w) / h);
  const double t0 = walk.samples.front().t;
  const int frames = static_cast<int>(walk.duration() * a.fps) + 1;
  bool ok = true;
  for (int f = 0; f < frames && ok; ++f) {
    const double t = t0 + f / a.fps;
    const render::DrawList list = render::sceneDrawList(
        s, walk.samples[render::sampleAt(walk, t)].q, {nullptr, &walk, t}, {}, nullptr);
    const std::vector<std::uint8_t> rgba = view.image(list, camera, w, h);
    ok = std::fwrite(rgba.data(), 1, rgba.size(), pipe) == rgba.size();
  }
  if (pclose(pipe) != 0 || !ok) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("ffmpeg failed writing " + a.out);
  }
  std::filesystem::rename(tmp, a.out);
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
  sub->add_option("--out", a->out, "MP4 file")->required();
  sub->add_option("--fps", a->fps, "Frames per second (default 30)")->check(CLI::Range(1.0, 120.0));
  sub->add_option("--size", a->size, "Frame size WxH (default 1280x720)");
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
