add_library(glissade_io atomic_file.cpp csv.cpp)
target_link_libraries(glissade_io PUBLIC glissade_model PRIVATE glissade_warnings)
