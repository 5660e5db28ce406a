#include "core/sim/mjcf.h"

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/collision/convex.h"
#include "core/model/convex_hull.h"

namespace glissade::sim {

namespace {

using model::Geometry;
using model::JointType;

// Contact bits (MuJoCo: two geoms touch when either's contype meets the other's conaffinity).
constexpr int kFloorBit = 1, kObstacleBit = 2;

struct Writer {
  std::ostringstream assets, world, equality;
  int meshes = 0;
  std::vector<std::vector<int>> children;  // of each link, in the model's order

  explicit Writer(const model::RobotModel& m) : children(m.links.size()) {
    for (auto* s : {&assets, &world, &equality}) s->precision(10);
    for (size_t c = 0; c < m.links.size(); ++c)
      if (m.links[c].parent >= 0) children[m.links[c].parent].push_back(static_cast<int>(c));
  }
};

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(10);
  s << v.x() << ' ' << v.y() << ' ' << v.z();
  return s.str();
}

std::string pose(const Eigen::Isometry3d& m) {
  const Eigen::Quaterniond q(m.rotation());
  std::ostringstream s;
  s.precision(10);
  s << "pos=\"" << vec(m.translation()) << "\" quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y()
    << ' ' << q.z() << '"';
  return s.str();
}

// MuJoCo builds a mesh's hull with qhull, which rejects flat point sets: a flat piece (a
// triangle of a non-convex mesh, a wall's face) gets half a millimetre of thickness each side.
std::vector<Eigen::Vector3d> solidPoints(std::vector<Eigen::Vector3d> pts) {
  Eigen::Vector3d mean;
  const Eigen::Vector3d n = model::principalAxes(pts, mean).col(0);
  double thickness = 0;
  for (const auto& p : pts) thickness = std::max(thickness, std::abs(n.dot(p - mean)));
  if (pts.size() >= 4 && thickness > 1e-4) return pts;
  const size_t k = pts.size();
  for (size_t i = 0; i < k; ++i) {
    pts.push_back(pts[i] - 5e-4 * n);
    pts[i] += 5e-4 * n;
  }
  return pts;
}

// One geom element per shape: primitives as MuJoCo's own, a mesh as its convex pieces.
void writeGeometry(Writer& w, std::ostringstream& out, const Geometry& g,
                   const Eigen::Isometry3d& placement, const std::string& name_prefix,
                   const std::string& contact) {
  const std::string at = pose(placement);
  switch (g.shape) {
    case Geometry::Shape::Box:
      out << "<geom name=\"" << name_prefix << "0\" type=\"box\" size=\"" << vec(g.size / 2)
          << "\" " << at << contact << "/>\n";
      return;
    case Geometry::Shape::Cylinder:
      out << "<geom name=\"" << name_prefix << "0\" type=\"cylinder\" size=\"" << g.size[0] << ' '
          << g.size[1] / 2 << "\" " << at << contact << "/>\n";
      return;
    case Geometry::Shape::Sphere:
      out << "<geom name=\"" << name_prefix << "0\" type=\"sphere\" size=\"" << g.size[0] << "\" "
          << at << contact << "/>\n";
      return;
    case Geometry::Shape::Mesh:
      break;
  }
  size_t k = 0;
  for (const auto& piece : collision::convexPieces(g)) {
    if (piece.vertices.empty()) continue;
    const std::string mesh = "mesh" + std::to_string(w.meshes++);
    w.assets << "<mesh name=\"" << mesh << "\" vertex=\"";
    for (const auto& v : solidPoints(piece.vertices)) w.assets << vec(v) << ' ';
    w.assets << "\"/>\n";
    out << "<geom name=\"" << name_prefix << k++ << "\" type=\"mesh\" mesh=\"" << mesh << "\" "
        << at << contact << "/>\n";
  }
}

void writeBody(Writer& w, const model::RobotModel& m, int l, std::ostringstream& out,
               const WorldOptions& o) {
  const model::Link& link = m.links[l];
  out << "<body name=\"" << link.name << "\" " << pose(link.placement) << ">\n";
  if (link.joint_type == JointType::FreeFlyer) {
    out << "<freejoint name=\"" << link.joint_name << "\"/>\n";
  } else if (link.joint_type != JointType::Fixed) {
    const auto [lo, hi] = m.jointRange(l);
    out << "<joint name=\"" << link.joint_name << "\" type=\""
        << (link.joint_type == JointType::Prismatic ? "slide" : "hinge") << "\" axis=\""
        << vec(link.axis) << '"';
    if (std::isfinite(lo) && std::isfinite(hi))
      out << " limited=\"true\" range=\"" << lo << ' ' << hi << '"';
    out << " armature=\"" << jointArmature(m, l, o) << "\"/>\n";
    if (link.mimic >= 0)
      w.equality << "<joint joint1=\"" << link.joint_name << "\" joint2=\""
                 << m.links[link.mimic].joint_name << "\" polycoef=\"" << link.offset << ' '
                 << link.multiplier << " 0 0 0\"/>\n";
  }
  // A massless link (an IMU frame) gets none: the compiler's boundmass covers a moving one. A
  // point mass's inertia is raised to boundinertia's, which MuJoCo requires to be positive.
  const Eigen::Matrix3d& I = link.inertia;
  if (link.mass > 0) {
    out << "<inertial pos=\"" << vec(link.com) << "\" mass=\"" << link.mass << '"';
    if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues().minCoeff() > 1e-12)
      out << " fullinertia=\"" << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1)
          << ' ' << I(0, 2) << ' ' << I(1, 2) << "\"/>\n";
    else
      out << " diaginertia=\"" << vec(I.diagonal().cwiseMax(1e-8)) << "\"/>\n";
  }
  int side = -1;
  for (int s : {0, 1})
    if (m.feet[s].link == l) side = s;
  // A foot's own shapes meet obstacles only; its sole box carries it on the floor.
  const std::string contact = " contype=\"" +
                              std::to_string(side >= 0 ? kObstacleBit : kObstacleBit | kFloorBit) +
                              "\" conaffinity=\"0\"";
  for (size_t g = 0; g < link.collisions.size(); ++g)
    writeGeometry(w, out, link.collisions[g], link.collisions[g].origin,
                  link.name + "_" + std::to_string(g) + "_", contact);
  if (side >= 0) {
    const model::Foot& f = m.feet[side];
    constexpr double kHalfThickness = 0.005;
    out << "<geom name=\"" << soleGeomName(side) << "\" type=\"box\" size=\"" << f.sole_size.x() / 2
        << ' ' << f.sole_size.y() / 2 << ' ' << kHalfThickness << "\" pos=\""
        << vec(f.sole_center + kHalfThickness * Eigen::Vector3d::UnitZ()) << "\" contype=\""
        << kFloorBit << "\" conaffinity=\"0\"/>\n";
  }
  for (int c : w.children[l]) writeBody(w, m, c, out, o);
  out << "</body>\n";
}

}  // namespace

double jointArmature(const model::RobotModel& m, int l, const WorldOptions& o) {
  const int v = m.jointDriver(l).first;
  if (v < 0 || m.effort_limit.size() != m.nv || !std::isfinite(m.effort_limit[v]))
    return o.armature;
  double strongest = 0;
  for (int i = m.free_flyer ? 6 : 0; i < m.nv; ++i)
    if (std::isfinite(m.effort_limit[i])) strongest = std::max(strongest, m.effort_limit[i]);
  return strongest > 0 ? o.armature * m.effort_limit[v] / strongest : o.armature;
}

std::string soleGeomName(int side) {
  return side == 0 ? "sole_left" : "sole_right";
}

int obstacleOfGeom(const char* name) {
  int i = -1, k = -1;
  if (!name || std::strncmp(name, "obstacle_", 9) != 0) return -1;
  return std::sscanf(name + 9, "%d_%d", &i, &k) == 2 ? i : -1;
}

std::string buildMjcf(const model::RobotModel& m, const std::vector<collision::Obstacle>& obstacles,
                      const WorldOptions& o) {
  Writer w(m);
  const std::string obstacle_contact =
      " contype=\"0\" conaffinity=\"" + std::to_string(kObstacleBit) + "\"";
  for (size_t i = 0; i < obstacles.size(); ++i)
    writeGeometry(w, w.world, obstacles[i].geometry, obstacles[i].pose,
                  "obstacle_" + std::to_string(i) + "_", obstacle_contact);
  writeBody(w, m, 0, w.world, o);

  std::ostringstream x;
  x.precision(10);
  x << "<mujoco model=\"" << m.name << "\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"1e-4\" "
       "boundinertia=\"1e-8\" balanceinertia=\"true\"/>\n"
    << "<option timestep=\"" << o.timestep << "\" cone=\"elliptic\" integrator=\"Euler\"/>\n"
    << "<size njmax=\"1000\" nconmax=\"250\"/>\n"
    << "<default><joint armature=\"" << o.armature << "\"/><geom friction=\"" << o.friction
    << " 0.005 0.0001\" solref=\"0.004 1\"/></default>\n"
    << "<asset>\n"
    << w.assets.str() << "</asset>\n"
    << "<worldbody>\n"
    << "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\""
    << kFloorBit << "\"/>\n"
    << w.world.str() << "</worldbody>\n"
    << "<equality>\n"
    << w.equality.str() << "</equality>\n"
    << "</mujoco>\n";
  return x.str();
}

}  // namespace glissade::sim
