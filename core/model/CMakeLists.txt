add_library(glissade_model
  collision_proxy.cpp configuration.cpp convex_hull.cpp gait.cpp kinematics.cpp mesh.cpp mesh_parts.cpp ply_header.cpp resource_locator.cpp polygon.cpp robot_loader.cpp static_load.cpp step_over.cpp
  robot_model.cpp srdf.cpp urdf_loader.cpp yaml_util.cpp)
target_include_directories(glissade_model PUBLIC ${GLISSADE_SOURCE_DIR})
target_include_directories(glissade_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(glissade_model
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE glissade_warnings ${urdfdom_LIBRARIES} assimp::assimp PkgConfig::TINYXML2 Qhull::qhull_r)
