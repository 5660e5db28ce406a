#include "core/walk/walk_trajectory.h"

#include <algorithm>

namespace glissade::walk {

const char* supportName(Support s) {
  switch (s) {
    case Support::kDouble:
      return "double";
    case Support::kLeft:
      return "left";
    case Support::kRight:
      return "right";
  }
  return "double";
}

void TaskResiduals::merge(const TaskResiduals& o) {
  feet = std::max(feet, o.feet);
  com_xy = std::max(com_xy, o.com_xy);
  com_z = std::max(com_z, o.com_z);
  waist = std::max(waist, o.waist);
}

void WalkTrajectory::append(const WalkTrajectory& next) {
  if (next.samples.empty()) return;
  const double offset = samples.empty() ? 0.0 : samples.back().t + dt - next.samples.front().t;
  for (const auto& s : next.samples) {
    samples.push_back(s);
    samples.back().t += offset;
  }
  for (auto st : next.steps) {
    st.t_lift += offset;
    st.t_land += offset;
    steps.push_back(st);
  }
  residuals.merge(next.residuals);
}

}  // namespace glissade::walk
