add_subdirectory(cli)
if(GLISSADE_BUILD_GUI)
  add_subdirectory(gui)
endif()
