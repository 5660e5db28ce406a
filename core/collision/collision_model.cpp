#include "core/collision/collision_model.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <array>
#include <map>
#include <mutex>

#include "core/model/robot_loader.h"
#include "core/model/step_over.h"

namespace glissade::collision {

using model::Geometry;

FclObjectPtr fclPrototype(const Geometry& g) {
  auto shape = [](FclGeometryPtr geometry) -> FclObjectPtr {
    return std::make_shared<fcl::CollisionObjectd>(std::move(geometry));
  };
  switch (g.shape) {
    case Geometry::Shape::Box:
      return shape(std::make_shared<fcl::Boxd>(g.size[0], g.size[1], g.size[2]));
    case Geometry::Shape::Cylinder:
      return shape(std::make_shared<fcl::Cylinderd>(g.size[0], g.size[1]));
    case Geometry::Shape::Sphere:
      return shape(std::make_shared<fcl::Sphered>(g.size[0]));
    case Geometry::Shape::Mesh:
      break;
  }
  // Meshes are shared per (mesh, scale): the BVH is built once however many users it has.
  // An entry also remembers its mesh, so a new mesh at a freed one's address never hits it.
  struct Entry {
    std::weak_ptr<const model::Mesh> mesh;
    std::weak_ptr<const fcl::CollisionObjectd> object;
  };
  static std::mutex mutex;
  static std::map<std::pair<const model::Mesh*, std::array<double, 3>>, Entry> cache;
  const auto key =
      std::make_pair(g.mesh.get(), std::array<double, 3>{g.scale[0], g.scale[1], g.scale[2]});
  std::lock_guard<std::mutex> lock(mutex);
  Entry& entry = cache[key];
  if (entry.mesh.lock() == g.mesh)
    if (auto hit = entry.object.lock()) return hit;
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices;
  vertices.reserve(g.mesh->positions.size());
  for (const auto& p : g.mesh->positions)
    vertices.push_back(p.cast<double>().cwiseProduct(g.scale));
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(g.mesh->triangles.size());
  for (const auto& t : g.mesh->triangles) triangles.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  FclObjectPtr object = shape(std::move(bvh));  // computes the BVH's local box, once
  entry = {g.mesh, object};
  return object;
}

std::unique_ptr<fcl::CollisionObjectd> copyObject(const fcl::CollisionObjectd& prototype) {
  return std::make_unique<fcl::CollisionObjectd>(prototype);
}

namespace {

// Bounding sphere of a geometry in its link frame: centre of its local box, half diagonal.
void boundingSphere(const Geometry& g, Eigen::Vector3d& center, double& radius) {
  const Eigen::AlignedBox3d box = g.localBox();
  if (g.shape == Geometry::Shape::Mesh) {
    const Eigen::Vector3d c = box.center();
    double r = 0;
    for (const auto& p : g.mesh->positions)
      r = std::max(r, (p.cast<double>().cwiseProduct(g.scale) - c).norm());
    center = g.origin * c;
    radius = r;
    return;
  }
  center = g.origin.translation();
  radius = g.shape == Geometry::Shape::Sphere ? g.size[0] : 0.5 * box.diagonal().norm();
}

// Levers of a and b about the joints that move one relative to the other: those strictly
// below the deepest link on both chains (a mimic driven by a shared master still counts: the
// joint it turns is not shared).
std::vector<std::pair<int, double>> pairLevers(const model::RobotModel& m, const RobotGeometry& a,
                                               const RobotGeometry& b) {
  int common = a.link;
  auto isAncestorOf = [&](int anc, int l) {
    for (int k = l; k >= 0; k = m.links[k].parent)
      if (k == anc) return true;
    return false;
  };
  while (!isAncestorOf(common, b.link)) common = m.links[common].parent;
  std::vector<std::pair<int, double>> out;
  for (const RobotGeometry* g : {&a, &b})
    for (size_t i = 0; i < g->levers.size(); ++i)
      if (!isAncestorOf(g->lever_links[i], common)) out.push_back(g->levers[i]);
  return out;
}

}  // namespace

CollisionModel::CollisionModel(model::RobotModelPtr robot, std::vector<Obstacle> obstacles)
    : robot_(std::move(robot)), obstacles_(std::move(obstacles)) {
  const model::RobotModel& m = *robot_;
  for (size_t l = 0; l < m.links.size(); ++l) {
    for (const auto& g : m.links[l].collisions) {
      RobotGeometry rg;
      rg.link = static_cast<int>(l);
      rg.placement = g.origin;
      rg.fcl = fclPrototype(g);
      boundingSphere(g, rg.center, rg.radius);
      rg.pieces = convexPieces(g);
      for (const auto& p : rg.pieces) rg.convex = rg.convex && p.exact;
      // Lever arm about joint j: link offsets along the chain from j to this link, then the
      // sphere. Joint rotations do not change these lengths, so the bound holds everywhere.
      const double reach = rg.center.norm() + rg.radius;
      double chain = 0;
      for (int k = rg.link; k >= 0; k = m.links[k].parent) {
        const model::Link& lk = m.links[k];
        if (lk.joint_type == model::JointType::FreeFlyer) {
          rg.base_lever = chain + reach;
        } else if (const auto [iv, ds] = m.jointDriver(k); iv >= 0) {
          // A mimic joint turns ds times as fast as the master velocity that drives it.
          rg.levers.emplace_back(
              iv,
              std::abs(ds) * (lk.joint_type == model::JointType::Prismatic ? 1.0 : chain + reach));
          rg.lever_links.push_back(k);
        }
        chain += lk.placement.translation().norm();
        if (lk.joint_type == model::JointType::Prismatic) {
          const auto [lo, hi] = m.jointRange(k);
          chain += std::max(std::abs(lo), std::abs(hi));
        }
      }
      geometries_.push_back(std::move(rg));
    }
  }
  for (size_t a = 0; a < geometries_.size(); ++a)
    for (size_t b = a + 1; b < geometries_.size(); ++b)
      if (!model::collisionPairDisabled(m, geometries_[a].link, geometries_[b].link)) {
        self_pairs_.emplace_back(static_cast<int>(a), static_cast<int>(b));
        self_levers_.push_back(pairLevers(m, geometries_[a], geometries_[b]));
      }

  broadphase_ = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    std::shared_ptr<fcl::CollisionObjectd> obj = copyObject(*fclPrototype(obstacles_[i].geometry));
    obj->setTransform(obstacles_[i].pose);
    obj->computeAABB();
    obj->setUserData(reinterpret_cast<void*>(i));
    const fcl::AABBd& bb = obj->getAABB();
    obstacle_boxes_.emplace_back(bb.min_, bb.max_);
    std::vector<ConvexPiece> pieces = convexPieces(obstacles_[i].geometry);
    bool convex = true;
    for (auto& p : pieces) {
      p.transform(obstacles_[i].pose);
      convex = convex && p.exact;
    }
    obstacle_pieces_.push_back(std::move(pieces));
    obstacle_convex_.push_back(convex);
    broadphase_->registerObject(obj.get());
    obstacle_objects_.push_back(std::move(obj));
  }
  broadphase_->setup();
}

CollisionModel::~CollisionModel() = default;

std::unique_ptr<CollisionModel> CollisionModel::steppingOver() const {
  const auto steppable = [](const Obstacle& o) { return o.steppable; };
  if (std::none_of(obstacles_.begin(), obstacles_.end(), steppable)) return nullptr;
  std::unique_ptr<CollisionModel> c(new CollisionModel);
  c->robot_ = robot_;
  c->geometries_ = geometries_;
  c->obstacles_ = obstacles_;
  c->obstacle_objects_ = obstacle_objects_;
  c->obstacle_boxes_ = obstacle_boxes_;
  c->obstacle_pieces_ = obstacle_pieces_;
  c->obstacle_convex_ = obstacle_convex_;
  c->self_pairs_ = self_pairs_;
  c->self_levers_ = self_levers_;
  // The obstacles' objects are shared, read only, by both broadphases.
  c->broadphase_ = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  for (const auto& o : obstacle_objects_) c->broadphase_->registerObject(o.get());
  c->broadphase_->setup();
  const std::array<std::vector<bool>, 2> legs = {model::lowerLeg(*robot_, model::kLeft),
                                                 model::lowerLeg(*robot_, model::kRight)};
  c->skip_.assign(geometries_.size() * obstacles_.size(), false);
  for (size_t g = 0; g < geometries_.size(); ++g) {
    const int l = geometries_[g].link;
    if (!legs[0][l] && !legs[1][l]) continue;
    for (size_t k = 0; k < obstacles_.size(); ++k)
      c->skip_[g * obstacles_.size() + k] = obstacles_[k].steppable;
  }
  return c;
}

size_t CollisionModel::obstacleTriangles() const {
  size_t n = 0;
  for (const auto& o : obstacles_)
    if (o.geometry.mesh) n += o.geometry.mesh->triangles.size();
  return n;
}

}  // namespace glissade::collision
