#pragma once
#include <Eigen/Core>
#include <QString>
#include <optional>
#include <vector>

#include "app/gui/plan_runner.h"

namespace glissade::gui {

/// Where a failed plan shows its failure in the view (issue 38): the robot at the configuration
/// that failed (a start or base goal in collision), the obstacles its message names in
/// collision pairs ("BODY - chairs/chair_left"), and the line the banner over the view gives.
struct FailureView {
  std::optional<Eigen::VectorXd> q;
  std::vector<std::string> obstacles;
  QString banner;
};

FailureView failureView(const PlanOutcome& out);

/// The scene's obstacles named second in a message's "link - obstacle" pairs.
std::vector<std::string> obstaclesNamedIn(const std::string& message, const scene::Scene& scene);

}  // namespace glissade::gui
