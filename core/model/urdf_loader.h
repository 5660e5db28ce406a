#pragma once
#include <string>

#include "core/model/resource_locator.h"
#include "core/model/robot_model.h"

namespace glissade::model {

/// Builds a model from a URDF file: links in topological order, one frame per link, meshes
/// loaded (and shared) through assimp. With free_flyer the root gets a free joint
/// (nq += 7, nv += 6); otherwise the root is fixed to the world. Throws LoadError naming the
/// file, the element and what was expected.
RobotModel loadUrdf(const std::string& path, const ResourceLocator& locator, bool free_flyer);

/// Same, from a URDF string; `source` names it in errors.
RobotModel parseUrdf(const std::string& xml, const std::string& source,
                     const ResourceLocator& locator, bool free_flyer);

/// Fills nq, nv, limits, names and support lists from the links (used by the loaders).
void finalizeModel(RobotModel& model);

}  // namespace glissade::model
