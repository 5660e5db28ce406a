#pragma once
#include <string>
#include <vector>

#include "core/model/robot_model.h"

namespace glissade::model {

/// Parses "exact", "hull" or "decomposition"; throws std::invalid_argument otherwise.
CollisionGeometry parseCollisionGeometry(const std::string& name);
const char* collisionGeometryName(CollisionGeometry mode);

/// A hull larger than this times its mesh's volume is decomposed (a hand with fingers, a
/// U-shaped pelvis, a hollow shell), up to kMaxPieces pieces.
constexpr double kHullRatio = 1.5;
constexpr int kMaxPieces = 8;

/// The convex proxy of one collision geometry: itself for a primitive, a convex mesh or Exact;
/// else a mesh geometry (origin kept, scale applied) whose `pieces` are convex meshes, each the
/// hull of a part of the mesh, together containing every point of its surface, and whose mesh
/// is all of them. `summary`, when given, is filled for a mesh.
Geometry collisionProxy(const Geometry& g, CollisionGeometry mode,
                        CollisionProxySummary* summary = nullptr);

/// Sets every link's collision geometries to the proxies of those the URDF wrote (kept in
/// urdf_collisions), and records the summaries. Applied again, it starts from the URDF's.
void applyCollisionGeometry(RobotModel& m, CollisionGeometry mode);

}  // namespace glissade::model
