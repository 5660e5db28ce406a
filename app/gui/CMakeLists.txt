# The desktop app: glissade_gui holds the window (tested with Qt Test), glissade its main().
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets)
set(CMAKE_AUTOMOC ON)
add_library(glissade_gui main_window.cpp main_window_actions.cpp main_window_live.cpp main_window_layout.cpp main_window_view.cpp failure_view.cpp plan_runner.cpp soak.cpp scene_document.cpp
  sim_runner.cpp scene_panel.cpp viewport_tools.cpp)
target_link_libraries(glissade_gui PUBLIC glissade_widgets glissade_offscreen glissade_sim glissade_walk
  glissade_planning glissade_scene glissade_io nlohmann_json::nlohmann_json
  PRIVATE glissade_warnings)
add_executable(glissade main.cpp)
target_link_libraries(glissade PRIVATE glissade_gui glissade_version glissade_warnings)
install(TARGETS glissade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
