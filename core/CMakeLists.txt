# One target per module; dependencies point one way (see DESIGN.md).
add_subdirectory(model)
add_subdirectory(collision)
add_subdirectory(constraints)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(planning)
add_subdirectory(walk)
add_subdirectory(setup)
