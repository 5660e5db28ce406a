#pragma once
#include <memory>
#include <string>

#include "core/collision/collision_model.h"
#include "core/model/urdf_loader.h"
#include "test_util.h"

namespace glissade::test {

/// An axis-aligned box mesh (OBJ) of the given half sizes centred at c.
inline std::string boxObj(const Eigen::Vector3d& h,
                          const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
  std::ostringstream o;
  for (int i = 0; i < 8; ++i)
    o << "v " << c.x() + ((i & 1) ? h.x() : -h.x()) << " " << c.y() + ((i & 2) ? h.y() : -h.y())
      << " " << c.z() + ((i & 4) ? h.z() : -h.z()) << "\n";
  const int f[12][3] = {{1, 3, 2}, {2, 3, 4}, {5, 6, 7}, {6, 8, 7}, {1, 2, 5}, {2, 6, 5},
                        {3, 7, 4}, {4, 7, 8}, {1, 5, 3}, {3, 5, 7}, {2, 4, 6}, {4, 8, 6}};
  for (const auto& t : f) o << "f " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return o.str();
}

/// A fixed-base arm: joint j1 about z at the origin, a 1 m link along x (mesh box), then an
/// optional second joint about z at its tip with a 0.6 m link.
inline model::RobotModelPtr planarArm(bool two_links) {
  const std::string dir = tempDir("arm");
  const std::string mesh = writeFile(dir + "/link.obj", boxObj({0.5, 0.025, 0.025}, {0.5, 0, 0}));
  const std::string mesh2 = writeFile(dir + "/link2.obj", boxObj({0.3, 0.025, 0.025}, {0.3, 0, 0}));
  std::string urdf = R"(<robot name="arm"><link name="base"/>
    <link name="l1"><collision><geometry><mesh filename=")" +
                     mesh + R"("/></geometry></collision></link>
    <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
      <limit lower="-4" upper="4" effort="1" velocity="1"/></joint>)";
  if (two_links)
    urdf += R"(<link name="l2"><collision><origin xyz="0 0 0.1"/><geometry><mesh filename=")" +
            mesh2 +
            R"("/></geometry></collision></link>
    <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/>
      <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>)";
  urdf += "</robot>";
  return std::make_shared<model::RobotModel>(
      model::parseUrdf(urdf, "arm.urdf", model::ResourceLocator(dir), false));
}

inline collision::Obstacle boxObstacle(const std::string& name, const Eigen::Vector3d& size,
                                       const Eigen::Vector3d& at) {
  collision::Obstacle o;
  o.name = name;
  o.geometry.shape = model::Geometry::Shape::Box;
  o.geometry.size = size;
  o.pose.translation() = at;
  return o;
}

}  // namespace glissade::test
