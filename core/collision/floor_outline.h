#pragma once
#include "core/collision/collision_model.h"
#include "core/model/polygon.h"
#include "core/model/step_over.h"

namespace glissade::collision {

/// An obstacle seen from above: the convex hull of its points on the floor, and how high it
/// reaches.
struct FloorOutline {
  model::Polygon hull;
  double bottom = 0, top = 0;
};

FloorOutline floorOutline(const Obstacle& o);

/// Whether the feet can step over an obstacle of this outline: its top no higher than the
/// step-over height and its narrowest width no more than one crossing step clears.
bool steppableBySize(const FloorOutline& o, const model::StepOver& step_over);

}  // namespace glissade::collision
