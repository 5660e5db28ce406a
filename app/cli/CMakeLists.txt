add_executable(glissade-cli main.cpp check_robot.cpp check_scene.cpp plan.cpp verify.cpp bench.cpp corpus_bench.cpp cancel_latency.cpp edit_bench.cpp drag.cpp
  preview_gains.cpp walk_in_place.cpp render.cpp snapshot.cpp video.cpp plot.cpp
  setup_robot.cpp simulate.cpp cli_util.cpp)
target_link_libraries(glissade-cli PRIVATE glissade_widgets glissade_offscreen glissade_walk glissade_sim glissade_planning glissade_setup glissade_io glissade_scene glissade_collision glissade_model
  CLI11::CLI11 nlohmann_json::nlohmann_json glissade_version glissade_warnings)
install(TARGETS glissade-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
