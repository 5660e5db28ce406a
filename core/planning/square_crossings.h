#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/termination.h"

namespace glissade::planning {

/// Where the sliding path's base crosses an obstacle the feet step over (collision::Obstacle::
/// steppable), it crosses square: from `approach` before the obstacle's outline to as far past
/// it, straight along the outline's narrow direction and facing it, at the mean of the path's
/// own offsets along the obstacle there. A walk crosses such an obstacle in one long step of each
/// foot, which the legs reach only facing it: askew, the feet stand staggered and the step
/// grows; sideways or turning, it does not reach at all. The new stretch joins the path on the
/// manifold and is certified; where it is not, the path stays as it was. Returns the crossings
/// squared.
int squareCrossings(Manifold& manifold, std::vector<Eigen::VectorXd>& path, double approach,
                    const Termination& stop);

}  // namespace glissade::planning
