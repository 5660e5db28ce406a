#include "core/collision/queries.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <fcl/geometry/shape/sphere.h>

#include <limits>

namespace glissade::collision {

CollisionData::CollisionData(const CollisionModel& model) {
  for (const auto& g : model.geometries()) objects.push_back(copyObject(*g.fcl));
  centers.resize(model.geometries().size(), Eigen::Vector3d::Zero());
  poses.resize(model.geometries().size(), Eigen::Isometry3d::Identity());
}

CollisionData::~CollisionData() = default;

void updatePlacements(const CollisionModel& model, const model::RobotData& rdata,
                      CollisionData& cdata) {
  const auto& gs = model.geometries();
  for (size_t i = 0; i < gs.size(); ++i) {
    const Eigen::Isometry3d& link = rdata.oMl[gs[i].link];
    cdata.poses[i] = link * gs[i].placement;
    cdata.objects[i]->setTransform(cdata.poses[i]);
    cdata.objects[i]->computeAABB();
    cdata.centers[i] = link * gs[i].center;
  }
}

namespace {

struct BroadphaseQuery {
  const CollisionModel* model;
  CollisionData* cdata;
  int geometry;
  std::vector<Contact>* contacts;
  bool hit = false;
};

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* user) {
  auto* q = static_cast<BroadphaseQuery*>(user);
  // The robot's own object carries no user data; the obstacle carries its index.
  const fcl::CollisionObjectd* obstacle = o1 == q->cdata->objects[q->geometry].get() ? o2 : o1;
  const auto k = reinterpret_cast<size_t>(obstacle->getUserData());
  if (q->model->skips(q->geometry, static_cast<int>(k))) return false;
  ++q->cdata->queries;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(o1, o2, request, result) == 0) return false;
  q->hit = true;
  if (!q->contacts) return true;  // stop at the first contact
  q->contacts->push_back({q->model->robot().links[q->model->geometries()[q->geometry].link].name,
                          q->model->obstacles()[k].name, false, 0.0});
  return false;
}

}  // namespace

bool inCollision(const CollisionModel& model, CollisionData& cdata, std::vector<Contact>* contacts,
                 bool check_self) {
  bool any = false;
  for (size_t g = 0; g < model.geometries().size(); ++g) {
    BroadphaseQuery q{&model, &cdata, static_cast<int>(g), contacts};
    model.broadphase().collide(cdata.objects[g].get(), &q, collideCallback);
    any = any || q.hit;
    if (any && !contacts) return true;
  }
  if (!check_self) return any;
  const auto& gs = model.geometries();
  for (const auto& [a, b] : model.selfPairs()) {
    if ((cdata.centers[a] - cdata.centers[b]).norm() > gs[a].radius + gs[b].radius) continue;
    ++cdata.queries;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(cdata.objects[a].get(), cdata.objects[b].get(), request, result) == 0)
      continue;
    any = true;
    if (!contacts) return true;
    const auto& links = model.robot().links;
    contacts->push_back({links[gs[a].link].name, links[gs[b].link].name, true, 0.0});
  }
  return any;
}

double obstacleDistanceLowerBound(const CollisionModel& model, const CollisionData& cdata, int g,
                                  int k) {
  return model.obstacleBoxes()[k].exteriorDistance(cdata.centers[g]) - model.geometries()[g].radius;
}

namespace {

// Smallest GJK lower bound over piece pairs, skipping pairs whose bounding spheres are farther.
double piecesDistance(const std::vector<ConvexPiece>& pa, const Eigen::Isometry3d& pose_a,
                      const std::vector<ConvexPiece>& pb, const Eigen::Isometry3d& pose_b,
                      long& queries) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& a : pa) {
    const Eigen::Vector3d ca = pose_a * a.center;
    for (const auto& b : pb) {
      if ((ca - pose_b * b.center).norm() - a.radius - b.radius >= best) continue;
      ++queries;
      best = std::min(best, convexDistance(a, pose_a, b, pose_b));
      if (best <= 0) return 0;
    }
  }
  return best;
}

}  // namespace

double obstacleDistance(const CollisionModel& model, CollisionData& cdata, int g, int k) {
  if (model.geometries()[g].convex && model.obstacleConvex(k))
    return piecesDistance(model.geometries()[g].pieces, cdata.poses[g], model.obstaclePieces()[k],
                          Eigen::Isometry3d::Identity(), cdata.queries);
  return fclObstacleDistance(model, cdata, g, k);
}

double fclObstacleDistance(const CollisionModel& model, CollisionData& cdata, int g, int k) {
  ++cdata.queries;
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(cdata.objects[g].get(), model.obstacleObjects()[k].get(), request, result);
}

double selfDistance(const CollisionModel& model, CollisionData& cdata, int a, int b) {
  const auto& gs = model.geometries();
  if (gs[a].convex && gs[b].convex)
    return piecesDistance(gs[a].pieces, cdata.poses[a], gs[b].pieces, cdata.poses[b],
                          cdata.queries);
  return fclSelfDistance(cdata, a, b);
}

double fclSelfDistance(CollisionData& cdata, int a, int b) {
  ++cdata.queries;
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(cdata.objects[a].get(), cdata.objects[b].get(), request, result);
}

Contact minimumDistance(const CollisionModel& model, CollisionData& cdata, bool check_self,
                        double up_to) {
  Contact best;
  best.distance = up_to;
  const auto& gs = model.geometries();
  const auto& links = model.robot().links;
  for (size_t g = 0; g < gs.size(); ++g) {
    for (size_t k = 0; k < model.obstacles().size(); ++k) {
      const int gi = static_cast<int>(g), ki = static_cast<int>(k);
      if (model.skips(gi, ki) || obstacleDistanceLowerBound(model, cdata, gi, ki) >= best.distance)
        continue;
      const double d = obstacleDistance(model, cdata, gi, ki);
      if (d < best.distance) best = {links[gs[g].link].name, model.obstacles()[k].name, false, d};
    }
  }
  if (!check_self) return best;
  for (const auto& [a, b] : model.selfPairs()) {
    const double lb = (cdata.centers[a] - cdata.centers[b]).norm() - gs[a].radius - gs[b].radius;
    if (lb >= best.distance) continue;
    const double d = selfDistance(model, cdata, a, b);
    if (d < best.distance) best = {links[gs[a].link].name, links[gs[b].link].name, true, d};
  }
  return best;
}

double pointClearance(const CollisionModel& model, const Eigen::Vector3d& point) {
  auto sphere = std::make_shared<fcl::Sphered>(1e-6);
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = point;
  fcl::CollisionObjectd probe(sphere, pose);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : model.obstacleObjects()) {
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    best = std::min(best, fcl::distance(&probe, o.get(), request, result));
  }
  return best;
}

}  // namespace glissade::collision
