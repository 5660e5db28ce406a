# widgets/: Qt parts shared by the desktop app and the headless commands (charts), and the
# desktop app's viewport, timeline and plots.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets Charts Svg)
set(CMAKE_AUTOMOC ON)
add_library(glissade_widgets walk_charts.cpp walk_plot.cpp timeline.cpp viewport.cpp)
target_link_libraries(glissade_widgets PUBLIC Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts Qt6::Svg
  glissade_render glissade_walk glissade_io glissade_model PRIVATE glissade_warnings)
