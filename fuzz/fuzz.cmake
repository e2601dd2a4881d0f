# Fuzz targets (fuzz/targets/NAME.cpp, one loader each) and the libraries each needs. With
# SWARMMAP_FUZZ (clang), each becomes a libFuzzer executable fuzz_NAME (`make fuzz`); with the
# tests on, each also becomes fuzz_regress_NAME, which replays fuzz/corpus/NAME (seeds, inputs
# fuzzing found, and every input that once crashed) in `make test`, labelled "unit" so that the
# sanitizer build replays them too.
set(swarmmap_fuzz_targets
  world_yaml:swarmmap_world
  wbt:swarmmap_world
  stage_world:swarmmap_world
  ros_map:swarmmap_world
  movingai_map:swarmmap_world
  movingai_scen:swarmmap_world
  image:swarmmap_world
  scenario:swarmmap_runner
  profile:swarmmap_sim
  team_packet:swarmmap_team)
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
foreach(entry ${swarmmap_fuzz_targets})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  set(sources ${fuzz_dir}/targets/${name}.cpp ${fuzz_dir}/fuzz_support.cpp)
  if(SWARMMAP_FUZZ)
    add_executable(fuzz_${name} ${sources})
    target_link_libraries(fuzz_${name} PRIVATE ${lib})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_include_directories(fuzz_${name} PRIVATE ${fuzz_dir})
    target_compile_definitions(fuzz_${name} PRIVATE SWARMMAP_ROOT="${SWARMMAP_ROOT}")
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  elseif(SWARMMAP_TESTS)
    add_executable(fuzz_regress_${name} ${sources} ${fuzz_dir}/regress_main.cpp)
    target_link_libraries(fuzz_regress_${name} PRIVATE ${lib})
    target_include_directories(fuzz_regress_${name} PRIVATE ${fuzz_dir})
    target_compile_definitions(fuzz_regress_${name} PRIVATE SWARMMAP_ROOT="${SWARMMAP_ROOT}")
    set_target_properties(fuzz_regress_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                          ${CMAKE_BINARY_DIR}/fuzz)
    add_test(NAME fuzz_regress_${name} COMMAND fuzz_regress_${name} ${fuzz_dir}/corpus/${name})
    set_tests_properties(fuzz_regress_${name} PROPERTIES LABELS unit)
  endif()
endforeach()
