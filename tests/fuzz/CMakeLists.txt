# Fuzz targets, one per loader (see scripts/fuzz.sh). seeds/TARGET.txt lists each target's seed
# corpus (files or folders, relative to the source tree); regressions/TARGET/ keeps every input a
# fuzzer found a problem with. The normal build replays both through ctest, without libFuzzer.
set(GLISSADE_FUZZ_TARGETS scene profile urdf srdf mesh sliding_path_csv walk_csv image)
# Its weak LLVMFuzzerInitialize must stay a declaration apart from the target's definition.
set_source_files_properties(replay_main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

foreach(t IN LISTS GLISSADE_FUZZ_TARGETS)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t}.txt seeds)
  list(TRANSFORM seeds PREPEND ${GLISSADE_SOURCE_DIR}/)
  if(GLISSADE_FUZZ)
    add_executable(fuzz_${t} ${t}_fuzz.cpp)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set(exe fuzz_${t})
  else()
    add_executable(fuzz_${t}_replay ${t}_fuzz.cpp replay_main.cpp)
    set(exe fuzz_${t}_replay)
    add_test(NAME fuzz_replay.${t} COMMAND fuzz_${t}_replay ${seeds}
      ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  endif()
  target_link_libraries(${exe} PRIVATE glissade_walk glissade_warnings)
  if(t STREQUAL "image")
    target_link_libraries(${exe} PRIVATE glissade_render)
  endif()
  target_compile_definitions(${exe} PRIVATE GLISSADE_SOURCE_DIR="${GLISSADE_SOURCE_DIR}")
endforeach()
