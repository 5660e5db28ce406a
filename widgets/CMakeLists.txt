#widgets / : Qt parts shared by the desktop app and the headless commands(charts for now).
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts Svg)
    add_library(glissade_widgets walk_charts.cpp)
        target_link_libraries(glissade_widgets PUBLIC Qt6::Widgets Qt6::Charts Qt6::Svg glissade_io
                                  glissade_model PRIVATE glissade_warnings)
