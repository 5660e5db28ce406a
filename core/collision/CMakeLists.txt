add_library(glissade_collision collision_model.cpp convex.cpp floor_outline.cpp queries.cpp
  segment_check.cpp)
target_link_libraries(glissade_collision
  PUBLIC glissade_model
  PRIVATE glissade_warnings fcl)
