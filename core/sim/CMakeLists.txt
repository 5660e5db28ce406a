# Replaying walks in MuJoCo (Debian's libmujoco-dev).
find_package(mujoco REQUIRED)
add_library(glissade_sim mjcf.cpp mj_world.cpp feedforward.cpp simulation.cpp sim_report.cpp)
target_link_libraries(glissade_sim PUBLIC glissade_walk glissade_collision glissade_model mujoco::mujoco
  nlohmann_json::nlohmann_json PRIVATE glissade_io glissade_warnings)
