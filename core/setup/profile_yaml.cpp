// The commented YAML that setup-robot writes (the format loadRobot reads; docs/robots.md).
#include <filesystem>
#include <sstream>

#include "core/setup/robot_setup.h"

namespace fs = std::filesystem;

namespace glissade::setup {

namespace {

// Six significant digits: micrometres and microradians, and no float noise from mesh files.
std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

template <typename Vec>
std::string list(const Vec& v) {
  std::string out = "[";
  for (int i = 0; i < v.size(); ++i) out += (i ? ", " : "") + num(v[i]);
  return out + "]";
}

std::string relative(const std::string& path, const fs::path& dir) {
  return fs::relative(fs::absolute(path), fs::absolute(dir)).generic_string();
}

void pairs(std::ostringstream& y, const std::vector<LinkPair>& ps) {
  for (const auto& [a, b] : ps) y << "  - [" << a << ", " << b << "]\n";
}

}  // namespace

std::string profileYaml(const RobotProposal& p, const std::string& profile_path) {
  const fs::path dir = fs::absolute(profile_path).parent_path();
  std::ostringstream y;
  y << "# Glissade robot profile proposed by `glissade-cli setup-robot` from " << p.urdf_path
    << ".\n# Check every line against the robot, then run `glissade-cli check-robot` on this "
       "file.\n";
  y << "name: " << p.name << "\n";
  y << "urdf: " << relative(p.urdf_path, dir) << "\n";
  if (!p.srdf_path.empty()) y << "srdf: " << relative(p.srdf_path, dir) << "\n";
  y << "# Collision meshes as the checks use them: decomposition (each non-convex mesh becomes its\n"
       "# convex hull, or a few hulls where one is too loose), hull, or exact (the meshes as\n"
       "# written, much slower). check-robot lists what each mesh became.\n"
       "collision_geometry: decomposition\n";
  y << "# What the URDF's <limit effort> values are worth: placeholder (reported by verify and\n"
       "# simulate, not held) or published (the motors' real limits: verify fails a walk that\n"
       "# needs more, simulate clamps at them). Say published once you have checked them.\n"
       "effort_limits: placeholder\n";
  y << "# Feet: the two lowest leg ends; each sole is the bottom face of its collision geometry\n"
       "# (centre and [length, width] in the foot link's frame).\nfeet:\n";
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s)
    y << "  " << sides[s] << ": { link: " << p.feet[s].link
      << ", sole_center: " << list(p.feet[s].sole_center)
      << ", sole_size: " << list(p.feet[s].sole_size) << " }\n";
  if (!p.hands.empty()) {
    y << "# Hands: the wrists of the arm chains; the point is the centre of hand and fingers.\n"
         "hands:\n";
    for (const auto& h : p.hands)
      y << "  " << h.name << ": { link: " << h.link << ", point: " << list(h.point) << " }\n";
  }
  if (!p.locked_joints.empty()) {
    y << "# Joints beyond the wrists (fingers), held at their half-sitting values.\n"
         "locked_joints: [";
    for (size_t i = 0; i < p.locked_joints.size(); ++i) y << (i ? ", " : "") << p.locked_joints[i];
    y << "]\n";
  }
  y << "# Half-sitting, " << p.half_sitting_source << ". Joints not named are 0.\nhalf_sitting:";
  if (p.half_sitting.empty()) y << " {}";
  y << "\n";
  for (const auto& [joint, value] : p.half_sitting)
    y << "  " << joint << ": " << num(value) << "\n";
  y << "# Self-collision pairs never checked (" << p.pairs_left
    << " link pairs are still checked).\n"
    << "disable_collisions:";
  if (p.adjacent.empty() && p.in_contact.empty() && p.never.empty()) y << " []";
  y << "\n  # adjacent, directly or through links without geometry (" << p.adjacent.size() << ")\n";
  pairs(y, p.adjacent);
  y << "  # in contact in half-sitting (" << p.in_contact.size() << ")\n";
  pairs(y, p.in_contact);
  y << "  # never in collision over " << p.samples << " random configurations (" << p.never.size()
    << ")\n";
  pairs(y, p.never);
  return y.str();
}

}  // namespace glissade::setup
