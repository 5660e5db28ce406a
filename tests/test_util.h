#pragma once
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/collision/queries.h"
#include "core/model/kinematics.h"
#include "core/model/resource_locator.h"
#include "core/model/urdf_loader.h"

namespace glissade::test {

/// Smallest distance from the environment over configurations (robot pairs left out).
inline double obstacleClearance(const collision::CollisionModel& cm,
                                const std::vector<Eigen::VectorXd>& configurations) {
  model::RobotData d(cm.robot());
  collision::CollisionData cd(cm);
  double least = std::numeric_limits<double>::infinity();
  for (const auto& q : configurations) {
    model::forwardKinematics(cm.robot(), d, q);
    collision::updatePlacements(cm, d, cd);
    least = std::min(least, collision::minimumDistance(cm, cd, false).distance);
  }
  return least;
}

inline std::string sourcePath(const std::string& rel) {
  return (std::filesystem::path(GLISSADE_SOURCE_DIR) / rel).string();
}
inline std::string robotProfile() {
  return sourcePath("resources/robots/hrp2c/hrp2c.yaml");
}

/// A fresh folder under the system temp directory.
inline std::string tempDir(const std::string& name) {
  // Per process: ctest runs test cases in parallel processes.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("glissade_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string writeFile(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

/// A random kinematic tree as URDF: revolute, prismatic, continuous and fixed joints with
/// random origins, axes, masses and inertias; each link hangs on a random earlier one. With
/// `mimics`, about a third of the movable joints mimic an earlier independent one.
inline std::string randomTreeUrdf(std::mt19937_64& rng, int nlinks, bool mimics = false) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::ostringstream x;
  x << "<robot name=\"tree\">\n";
  const char* types[] = {"revolute", "revolute", "prismatic", "continuous", "fixed"};
  std::vector<int> masters;
  for (int i = 0; i < nlinks; ++i) {
    x << "<link name=\"l" << i << "\"><inertial><origin xyz=\"" << u(rng) * 0.2 << " "
      << u(rng) * 0.2 << " " << u(rng) * 0.2 << "\" rpy=\"" << u(rng) << " " << u(rng) << " "
      << u(rng) << "\"/><mass value=\"" << 1.5 + u(rng)
      << "\"/><inertia ixx=\"0.1\" iyy=\"0.2\" izz=\"0.15\" "
      << "ixy=\"0.01\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
    if (i == 0) continue;
    const int parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    const char* type = types[std::uniform_int_distribution<int>(0, 4)(rng)];
    x << "<joint name=\"j" << i << "\" type=\"" << type << "\"><parent link=\"l" << parent
      << "\"/><child link=\"l" << i << "\"/><origin xyz=\"" << u(rng) * 0.5 << " " << u(rng) * 0.5
      << " " << u(rng) * 0.5 << "\" rpy=\"" << u(rng) << " " << u(rng) << " " << u(rng)
      << "\"/><axis xyz=\"" << u(rng) << " " << u(rng) << " " << u(rng) + 1.5 << "\"/>"
      << "<limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>";
    if (mimics && type != std::string("fixed")) {
      if (!masters.empty() && u(rng) < -0.33) {
        const int m = masters[std::uniform_int_distribution<size_t>(0, masters.size() - 1)(rng)];
        x << "<mimic joint=\"j" << m << "\" multiplier=\"" << 1.5 * u(rng) << "\" offset=\""
          << 0.2 * u(rng) << "\"/>";
      } else {
        masters.push_back(i);
      }
    }
    x << "</joint>\n";
  }
  x << "</robot>\n";
  return x.str();
}

inline model::RobotModel randomTree(std::mt19937_64& rng, int nlinks, bool free_flyer,
                                    bool mimics = false) {
  return model::parseUrdf(randomTreeUrdf(rng, nlinks, mimics), "random.urdf",
                          model::ResourceLocator("."), free_flyer);
}

}  // namespace glissade::test
