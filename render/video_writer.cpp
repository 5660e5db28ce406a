#include "render/video_writer.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "render/offscreen_view.h"
#include "render/scene_draw.h"

namespace glissade::render {

std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  for (std::string dir; std::getline(ss, dir, ':');) {
    const std::filesystem::path p = std::filesystem::path(dir) / "ffmpeg";
    if (!dir.empty() && std::filesystem::exists(p)) return p.string();
  }
  return {};
}

int writeWalkVideo(const scene::Scene& s, const walk::WalkTrajectory& walk, const VideoOptions& o,
                   const std::string& out, const std::function<bool(int, int)>& progress) {
  const int w = o.width, h = o.height;
  if (w < 16 || h < 16 || w > 4096 || h > 4096 || w % 2 || h % 2)
    throw std::runtime_error(out + ": frame size " + std::to_string(w) + "x" + std::to_string(h) +
                             ": expected even sizes, 16 to 4096 pixels each");
  if (walk.samples.empty()) throw std::runtime_error(out + ": the walk has no samples");
  const std::string ffmpeg = findFfmpeg();
  if (ffmpeg.empty())
    throw std::runtime_error("ffmpeg is not on PATH: install it (scripts/setup.sh does) to write " +
                             out);
  const std::string tmp = out + ".part.mp4";
  const std::string cmd = "'" + ffmpeg + "' -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                          std::to_string(w) + "x" + std::to_string(h) + " -r " +
                          std::to_string(o.fps) +
                          " -i - -c:v libx264 -pix_fmt yuv420p -movflags +faststart '" + tmp + "'";
  FILE* pipe = popen(cmd.c_str(), "w");
  if (!pipe) throw std::runtime_error("cannot start ffmpeg for " + out);
  OffscreenView view;
  Eigen::AlignedBox3d box;
  sceneDrawList(s, walk.samples.front().q, {}, o.overlays, &box);
  const Camera camera = o.camera ? *o.camera : frameBox(box, static_cast<double>(w) / h);
  const double t0 = walk.samples.front().t;
  const int frames = static_cast<int>(walk.duration() * o.fps) + 1;
  bool ok = true, stopped = false;
  for (int f = 0; f < frames && ok && !stopped; ++f) {
    const double t = t0 + f / o.fps;
    SceneContent content;
    content.walk = &walk;
    content.t = t;
    content.replay = o.replay;
    const DrawList list = sceneDrawList(s, walk.samples[sampleAt(walk, t)].q, content, o.overlays);
    const std::vector<std::uint8_t> rgba = view.image(list, camera, w, h);
    ok = std::fwrite(rgba.data(), 1, rgba.size(), pipe) == rgba.size();
    stopped = progress && !progress(f + 1, frames);
  }
  if (pclose(pipe) != 0 || !ok || stopped) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(stopped ? "stopped writing " + out : "ffmpeg failed writing " + out);
  }
  std::filesystem::rename(tmp, out);
  return frames;
}

}  // namespace glissade::render
