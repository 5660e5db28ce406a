add_library(glissade_walk preview_control.cpp joint_torques.cpp footsteps.cpp swing_foot.cpp walk_trajectory.cpp
  walk_generator.cpp algorithm1.cpp multibody_zmp.cpp walk_in_place.cpp
  walk_planner.cpp walk_end.cpp walk_csv.cpp walk_report.cpp walk_check.cpp walk_quality.cpp scene_planner.cpp
  baselines.cpp step_overs.cpp scene_replan.cpp com_heights.cpp)
target_link_libraries(glissade_walk PUBLIC glissade_planning glissade_collision glissade_constraints glissade_model
  PRIVATE glissade_warnings Threads::Threads)
