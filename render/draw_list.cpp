#include "render/draw_list.h"

#include <algorithm>
#include <cmath>

#include "core/model/kinematics.h"
#include "core/walk/multibody_zmp.h"

namespace glissade::render {

namespace {

using model::Mesh;

void addQuad(Mesh& m, const Eigen::Vector3f& n, const Eigen::Vector3f (&c)[4]) {
  const int b = static_cast<int>(m.positions.size());
  for (const auto& p : c) {
    m.positions.push_back(p);
    m.normals.push_back(n);
  }
  m.triangles.emplace_back(b, b + 1, b + 2);
  m.triangles.emplace_back(b, b + 2, b + 3);
}

// Revolution mesh: rings of (radius, z, normal) around z, `segments` around.
std::shared_ptr<Mesh> lathe(const std::vector<Eigen::Vector3f>& profile,
                            const std::vector<Eigen::Vector2f>& normals, int segments) {
  auto m = std::make_shared<Mesh>();
  for (size_t i = 0; i < profile.size(); ++i)
    for (int k = 0; k <= segments; ++k) {
      const float a = 2 * static_cast<float>(M_PI) * k / segments;
      const float c = std::cos(a), s = std::sin(a);
      m->positions.emplace_back(profile[i].x() * c, profile[i].x() * s, profile[i].y());
      m->normals.push_back(
          Eigen::Vector3f(normals[i].x() * c, normals[i].x() * s, normals[i].y()).normalized());
    }
  for (size_t i = 0; i + 1 < profile.size(); ++i)
    for (int k = 0; k < segments; ++k) {
      const int a = static_cast<int>(i) * (segments + 1) + k, b = a + segments + 1;
      m->triangles.emplace_back(a, b, a + 1);
      m->triangles.emplace_back(a + 1, b, b + 1);
    }
  return m;
}

Eigen::Matrix4f toMatrix(const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale) {
  Eigen::Matrix4d m = pose.matrix();
  m.block<3, 3>(0, 0) *= scale.asDiagonal();
  return m.cast<float>();
}

void extend(DrawList& list, const Mesh& mesh, const Eigen::Matrix4f& model) {
  const Eigen::Vector3f lo = mesh.lower(), hi = mesh.upper();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f c((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                            (k & 4) ? hi.z() : lo.z());
    list.bounds.extend((model * c.homogeneous()).head<3>().cast<double>());
  }
}

void addBall(DrawList& list, const Eigen::Vector3d& centre, double radius,
             const Eigen::Vector4f& color) {
  DrawMesh ball;
  ball.mesh = unitSphere();
  ball.color = color;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = centre;
  ball.model = toMatrix(pose, Eigen::Vector3d::Constant(radius));
  list.meshes.push_back(ball);
}

void addPolyline(DrawLines& l, const std::vector<Eigen::Vector3f>& pts, bool closed) {
  for (size_t i = 0; i + 1 < pts.size() + (closed ? 1 : 0); ++i) {
    l.points.push_back(pts[i]);
    l.points.push_back(pts[(i + 1) % pts.size()]);
  }
}

}  // namespace

std::shared_ptr<const Mesh> unitBox() {
  static const std::shared_ptr<const Mesh> box = [] {
    auto m = std::make_shared<Mesh>();
    for (int axis = 0; axis < 3; ++axis)
      for (float side : {-0.5f, 0.5f}) {
        Eigen::Vector3f n = Eigen::Vector3f::Zero();
        n[axis] = side > 0 ? 1.f : -1.f;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        Eigen::Vector3f c[4];
        const float us[4] = {-0.5f, 0.5f, 0.5f, -0.5f}, vs[4] = {-0.5f, -0.5f, 0.5f, 0.5f};
        for (int k = 0; k < 4; ++k) {
          c[k][axis] = side;
          c[k][u] = us[k];
          c[k][v] = side > 0 ? vs[k] : -vs[k];
        }
        addQuad(*m, n, c);
      }
    return m;
  }();
  return box;
}

std::shared_ptr<const Mesh> unitCylinder() {
  static const std::shared_ptr<const Mesh> cyl = [] {
    // Side, then the caps as rings shrinking to the axis (normals along z).
    auto m = lathe({{1, -0.5f, 0}, {1, 0.5f, 0}}, {{1, 0}, {1, 0}}, 32);
    for (float z : {-0.5f, 0.5f}) {
      auto cap =
          lathe({{1, z, 0}, {0, z, 0}}, {{0, z > 0 ? 1.f : -1.f}, {0, z > 0 ? 1.f : -1.f}}, 32);
      const int b = static_cast<int>(m->positions.size());
      m->positions.insert(m->positions.end(), cap->positions.begin(), cap->positions.end());
      m->normals.insert(m->normals.end(), cap->normals.begin(), cap->normals.end());
      for (const auto& t : cap->triangles) m->triangles.push_back(t + Eigen::Vector3i::Constant(b));
    }
    return std::shared_ptr<const Mesh>(m);
  }();
  return cyl;
}

std::shared_ptr<const Mesh> unitSphere() {
  static const std::shared_ptr<const Mesh> sphere = [] {
    std::vector<Eigen::Vector3f> profile;
    std::vector<Eigen::Vector2f> normals;
    for (int i = 0; i <= 16; ++i) {
      const float a = static_cast<float>(M_PI) * (-0.5f + i / 16.f);
      profile.emplace_back(std::cos(a), std::sin(a), 0);
      normals.emplace_back(std::cos(a), std::sin(a));
    }
    return std::shared_ptr<const Mesh>(lathe(profile, normals, 32));
  }();
  return sphere;
}

void addGeometry(DrawList& list, const model::Geometry& g, const Eigen::Isometry3d& pose,
                 const Eigen::Vector4f* color) {
  using Shape = model::Geometry::Shape;
  DrawMesh d;
  d.color = color ? *color : g.color;
  d.tinted = color != nullptr;
  switch (g.shape) {
    case Shape::Mesh:
      if (!g.mesh) return;
      d.mesh = g.mesh;
      d.model = toMatrix(pose, g.scale);
      if (!color) d.texture = meshTexture(*g.mesh);
      break;
    case Shape::Box:
      d.mesh = unitBox();
      d.model = toMatrix(pose, g.size);
      break;
    case Shape::Cylinder:
      d.mesh = unitCylinder();
      d.model = toMatrix(pose, Eigen::Vector3d(g.size.x(), g.size.x(), g.size.y()));
      break;
    case Shape::Sphere:
      d.mesh = unitSphere();
      d.model = toMatrix(pose, Eigen::Vector3d::Constant(g.size.x()));
      break;
  }
  extend(list, *d.mesh, d.model);
  list.meshes.push_back(std::move(d));
}

void addRobot(DrawList& list, const model::RobotModel& m, const model::RobotData& data,
              const Eigen::Vector4f* color) {
  const size_t before = list.meshes.size();
  for (size_t l = 0; l < m.links.size(); ++l)
    for (const auto& g : m.links[l].visuals) addGeometry(list, g, data.oMl[l] * g.origin, color);
  for (size_t i = before; i < list.meshes.size(); ++i) list.meshes[i].pick = kPickRobot;
}

std::vector<size_t> addEnvironment(DrawList& list, const scene::Scene& scene) {
  std::vector<size_t> starts;
  for (const auto& v : scene.visuals) {
    starts.push_back(list.meshes.size());
    addGeometry(list, v.geometry, v.pose);
    for (size_t i = starts.back(); i < list.meshes.size(); ++i) list.meshes[i].pick = v.object;
  }
  starts.push_back(list.meshes.size());
  return starts;
}

void addFloorGrid(DrawList& list, const Eigen::AlignedBox3d& area, double step) {
  DrawLines l;
  l.color = Eigen::Vector4f(0.72f, 0.74f, 0.78f, 1.f);
  const double x0 = std::floor(area.min().x() / step) * step - step;
  const double x1 = std::ceil(area.max().x() / step) * step + step;
  const double y0 = std::floor(area.min().y() / step) * step - step;
  const double y1 = std::ceil(area.max().y() / step) * step + step;
  for (double x = x0; x <= x1 + 1e-9; x += step) {
    l.points.emplace_back(x, y0, 0);
    l.points.emplace_back(x, y1, 0);
  }
  for (double y = y0; y <= y1 + 1e-9; y += step) {
    l.points.emplace_back(x0, y, 0);
    l.points.emplace_back(x1, y, 0);
  }
  list.lines.push_back(std::move(l));
}

void addSlidingPath(DrawList& list, const model::RobotModel& m, const planning::SlidingPath& path,
                    const Overlays& on, int ghosts) {
  if (path.size() == 0) return;
  if (on.path) {
    DrawLines base;
    base.color = colors::kPath;
    std::vector<Eigen::Vector3f> pts;
    for (const auto& q : path.configurations) pts.push_back(q.head<3>().cast<float>());
    addPolyline(base, pts, false);
    list.lines.push_back(std::move(base));
  }
  if (on.ghosts && ghosts > 0) {
    model::RobotData d(m);
    for (int i = 1; i <= ghosts; ++i) {
      model::forwardKinematics(m, d, path.at(m, path.length() * i / (ghosts + 1)));
      addRobot(list, m, d, &colors::kGhost);
    }
  }
}

void addGoal(DrawList& list, const scene::Scene& scene) {
  const scene::Goal& g = scene.goal;
  if (g.kind == scene::Goal::Kind::kHand) {
    addBall(list, g.position, 0.025, colors::kGoal);
    list.meshes.back().pick = kPickHandTarget;
    DrawLines drop;  // down to the floor: the target's height shows
    drop.color = colors::kGoal;
    drop.points = {g.position.cast<float>(), Eigen::Vector3f(g.position.x(), g.position.y(), 0.f)};
    list.lines.push_back(std::move(drop));
    return;
  }
  double x = g.base.x, y = g.base.y, yaw = g.base.yaw;
  if (g.kind == scene::Goal::Kind::kConfiguration && g.configuration.size() >= 7) {
    x = g.configuration[0];
    y = g.configuration[1];
    const Eigen::Quaterniond r(g.configuration[6], g.configuration[3], g.configuration[4],
                               g.configuration[5]);
    const Eigen::Vector3d ax = r * Eigen::Vector3d::UnitX();
    yaw = std::atan2(ax.y(), ax.x());
  }
  DrawLines marker;
  marker.color = colors::kGoal;
  std::vector<Eigen::Vector3f> ring;
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * M_PI * k / 48;
    ring.emplace_back(x + 0.25 * std::cos(a), y + 0.25 * std::sin(a), 0.004);
  }
  addPolyline(marker, ring, true);
  const Eigen::Vector3f c(x, y, 0.004),
      tip(x + 0.35 * std::cos(yaw), y + 0.35 * std::sin(yaw), 0.004);
  marker.points.insert(marker.points.end(), {c, tip});
  list.lines.push_back(std::move(marker));
}

void addPlannerBounds(DrawList& list, const scene::Scene& scene) {
  const Eigen::Vector2d lo = scene.planner.bounds_lo, hi = scene.planner.bounds_hi;
  if (!((hi - lo).array() > 0).all() || (hi - lo).maxCoeff() > 1e3) return;
  DrawLines dashes;
  dashes.color = colors::kBounds;
  const Eigen::Vector2d corner[] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = corner[k], b = corner[(k + 1) % 4];
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.2));  // 10 cm dash, 10 cm gap
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * i / n, q = a + (b - a) * (i + 0.5) / n;
      dashes.points.emplace_back(p.x(), p.y(), 0.003);
      dashes.points.emplace_back(q.x(), q.y(), 0.003);
    }
  }
  list.lines.push_back(std::move(dashes));
}

size_t sampleAt(const walk::WalkTrajectory& walk, double t) {
  if (walk.samples.empty()) return 0;
  const double t0 = walk.samples.front().t;
  const long k = std::lround((t - t0) / walk.dt);
  return static_cast<size_t>(std::clamp<long>(k, 0, walk.samples.size() - 1));
}

void addWalkOverlays(DrawList& list, const model::RobotModel& m, const walk::WalkTrajectory& walk,
                     double t, const Overlays& on) {
  if (walk.samples.empty()) return;
  const size_t now = sampleAt(walk, t);
  const walk::WalkSample& cur = walk.samples[now];
  constexpr float kLift = 0.003f;  // floor overlays just above the floor
  auto trace = [&](auto point, const Eigen::Vector4f& color) {
    DrawLines l;
    l.color = color;
    std::vector<Eigen::Vector3f> pts;
    for (size_t k = 0; k < walk.samples.size(); k += 4) pts.push_back(point(walk.samples[k]));
    addPolyline(l, pts, false);
    list.lines.push_back(std::move(l));
  };
  auto floor = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()), kLift);
  };
  if (on.com) {
    trace([](const walk::WalkSample& s) { return Eigen::Vector3f(s.com.cast<float>()); },
          colors::kCom);
    addBall(list, cur.com, 0.03, colors::kCom);
    DrawLines drop;
    drop.color = colors::kCom;
    drop.points = {cur.com.cast<float>(), floor(cur.com.head<2>())};
    list.lines.push_back(drop);
  }
  if (on.zmp) {
    trace([&](const walk::WalkSample& s) { return floor(s.zmp_ref); }, colors::kZmpRef);
    trace([&](const walk::WalkSample& s) { return floor(s.zmp_cart); }, colors::kZmpCart);
    trace([&](const walk::WalkSample& s) { return floor(s.zmp); }, colors::kZmp);
    DrawLines cross;  // the current multibody ZMP
    cross.color = colors::kZmp;
    const Eigen::Vector3f c = floor(cur.zmp);
    for (const Eigen::Vector3f& d : {Eigen::Vector3f(0.04f, 0, 0), Eigen::Vector3f(0, 0.04f, 0)}) {
      cross.points.push_back(c - d);
      cross.points.push_back(c + d);
    }
    list.lines.push_back(cross);
  }
  const Eigen::Vector2d sole = m.feet[model::kLeft].sole_size;
  auto rectangle = [&](const walk::Footprint& f) {
    std::vector<Eigen::Vector3f> pts;
    for (const Eigen::Vector2d& c : f.corners(sole)) pts.push_back(floor(c));
    return pts;
  };
  if (on.footprints) {
    DrawLines left, right;
    left.color = colors::kLeft;
    right.color = colors::kRight;
    for (const auto& st : walk.steps)
      addPolyline(st.to.side == model::kLeft ? left : right, rectangle(st.to), true);
    list.lines.push_back(left);
    list.lines.push_back(right);
  }
  if (on.support) {
    DrawLines poly;
    poly.color = colors::kSupport;
    std::vector<Eigen::Vector3f> pts;
    for (const auto& p : walk::supportPolygon(cur, sole)) pts.push_back(floor(p));
    addPolyline(poly, pts, true);
    list.lines.push_back(poly);
  }
}

size_t Replay::at(double time) const {
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  return it == t.begin() ? 0 : static_cast<size_t>(it - t.begin()) - 1;
}

void addReplay(DrawList& list, const model::RobotModel& m, const Replay& r, double t,
               const Overlays& on) {
  const size_t k = r.at(t);
  model::RobotData d(m);
  model::forwardKinematics(m, d, r.q[k]);
  addRobot(list, m, d, &colors::kReplay);
  if (!on.zmp || r.cop.size() != r.q.size()) return;
  constexpr float kLift = 0.004f;  // over the planned ZMP traces
  auto floor = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()), kLift);
  };
  DrawLines trace, cross;
  trace.color = cross.color = colors::kCop;
  std::vector<Eigen::Vector3f> pts;
  for (size_t i = 0; i < r.cop.size(); i += 4) pts.push_back(floor(r.cop[i]));
  addPolyline(trace, pts, false);
  const Eigen::Vector3f c = floor(r.cop[k]);
  for (const Eigen::Vector3f& e :
       {Eigen::Vector3f(0.03f, 0.03f, 0), Eigen::Vector3f(0.03f, -0.03f, 0)}) {
    cross.points.push_back(c - e);
    cross.points.push_back(c + e);
  }
  list.lines.push_back(std::move(trace));
  list.lines.push_back(std::move(cross));
}

}  // namespace glissade::render
