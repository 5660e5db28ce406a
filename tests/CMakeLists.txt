find_package(GTest REQUIRED)
include(GoogleTest)

add_library(glissade_test_util INTERFACE)
target_compile_definitions(glissade_test_util INTERFACE
  GLISSADE_SOURCE_DIR="${GLISSADE_SOURCE_DIR}"
  GLISSADE_CLI="$<TARGET_FILE:glissade-cli>")
target_include_directories(glissade_test_util INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# glissade_test(name [COST c] sources...): COST ranks the executable's tests for ctest, which
# starts the costliest first; on a fresh clone it has no timings of its own, and a long test
# started last would leave the other core idle to the end (the sanitized half most of all).
function(glissade_test name)
  cmake_parse_arguments(T "" "COST" "" ${ARGN})
  if(NOT T_COST)
    set(T_COST 1)
  endif()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE glissade_scene glissade_collision glissade_model
    glissade_test_util glissade_warnings GTest::gmock GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${T_COST})
endfunction()

if(GLISSADE_BUILD_TESTS)
  glissade_test(model_tests
    core/kinematics_test.cpp core/configuration_test.cpp core/robot_loader_test.cpp
    core/mesh_test.cpp core/mimic_test.cpp core/gait_test.cpp core/static_load_test.cpp)
  glissade_test(collision_tests core/collision_test.cpp core/collision_proxy_test.cpp core/convex_test.cpp
    core/segment_check_test.cpp)
  glissade_test(constraint_tests core/constraint_test.cpp core/projector_test.cpp
    core/stance_test.cpp)
  target_link_libraries(constraint_tests PRIVATE glissade_constraints)
  glissade_test(setup_tests core/setup_test.cpp)
  target_link_libraries(setup_tests PRIVATE glissade_setup glissade_constraints)
  glissade_test(planning_tests core/planning_test.cpp core/path_shaping_test.cpp
    core/passages_test.cpp core/walk_time_test.cpp core/path_repair_test.cpp)
  target_link_libraries(planning_tests PRIVATE glissade_planning)
  glissade_test(walk_tests COST 20 core/walk_test.cpp core/walk_planner_test.cpp core/walk_quality_test.cpp
    core/baselines_test.cpp core/step_over_test.cpp core/scene_replan_test.cpp)
  target_link_libraries(walk_tests PRIVATE glissade_walk)
  glissade_test(sim_tests core/sim_test.cpp)
  target_link_libraries(sim_tests PRIVATE glissade_sim glissade_constraints glissade_walk)
  glissade_test(render_tests render/render_test.cpp render/picking_test.cpp
    render/texture_test.cpp render/mesh_batch_test.cpp render/planar_simplify_test.cpp)
  target_link_libraries(render_tests PRIVATE glissade_offscreen PkgConfig::STB)
  glissade_test(scene_tests COST 10 core/scene_test.cpp app/cli_test.cpp app/cli_docs_test.cpp
    app/corpus_test.cpp app/cli_torque_test.cpp app/cli_drag_test.cpp)
  add_dependencies(scene_tests glissade-cli)
  add_subdirectory(fuzz)
endif()

# The charts and the plot widget, on Qt's offscreen platform (no display needed).
if(GLISSADE_BUILD_TESTS AND GLISSADE_BUILD_GUI)
  glissade_test(widgets_tests widgets/walk_charts_test.cpp)
  target_link_libraries(widgets_tests PRIVATE glissade_widgets)
endif()

if(GLISSADE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(glissade_bench bench/kinematics_bench.cpp bench/collision_bench.cpp
    bench/projector_bench.cpp bench/walk_bench.cpp bench/render_bench.cpp)
  target_link_libraries(glissade_bench PRIVATE glissade_offscreen glissade_walk glissade_constraints glissade_scene glissade_collision glissade_model
    glissade_test_util glissade_warnings benchmark::benchmark_main)
  # Each benchmark file keeps its own fixture under one name, so they are compiled apart.
  set_target_properties(glissade_bench PROPERTIES UNITY_BUILD OFF)
endif()

# The desktop app with Qt Test, under a virtual X server where there is no display.
if(GLISSADE_BUILD_TESTS AND GLISSADE_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  find_program(XVFB_RUN xvfb-run)
  # gui_test(name source): a Qt Test executable run under xvfb-run where there is one.
  function(gui_test name source)
    add_executable(${name} ${source})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE glissade_gui Qt6::Test glissade_test_util
      glissade_warnings)
    target_compile_definitions(${name} PRIVATE GLISSADE_APP="$<TARGET_FILE:glissade>")
    add_dependencies(${name} glissade)
    if(XVFB_RUN)
      add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24"
        $<TARGET_FILE:${name}>)
    else()
      add_test(NAME ${name} COMMAND ${name})
    endif()
    # Qt Test's own watchdog (5 min a function) would judge a sanitized build by its speed.
    # LSan is off in this one process tree: Qt's D-Bus connection leaks 1 KB inside libdbus at
    # exit, through frames LSan cannot unwind (no frame pointers), so no suppression can name
    # it; every other test keeps leak detection (tests/sanitizers/lsan.supp).
    set_tests_properties(${name} PROPERTIES TIMEOUT 2400 COST 100
      ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=1800000"
      ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endfunction()
  gui_test(gui_tests gui/main_window_test.cpp)
  gui_test(gui_usability_tests gui/usability_test.cpp)
  gui_test(gui_live_tests gui/live_test.cpp)
  gui_test(gui_layout_tests gui/layout_test.cpp)
endif()
