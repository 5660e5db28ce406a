find_package(ompl REQUIRED)
add_library(glissade_planning manifold.cpp rooted_search.cpp path_shaping.cpp ompl_space.cpp ompl_constrained.cpp goals.cpp reach.cpp shortcut.cpp face_travel.cpp yaw_profile.cpp walk_time.cpp
  raise_clearance.cpp passages.cpp
  sliding_path.cpp sliding_planner.cpp report.cpp path_check.cpp floor_way.cpp square_crossings.cpp path_repair.cpp)
target_include_directories(glissade_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(glissade_planning PUBLIC glissade_scene glissade_constraints glissade_io
  glissade_collision nlohmann_json::nlohmann_json ${OMPL_LIBRARIES} PRIVATE glissade_warnings)
