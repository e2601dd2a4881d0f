cmake_minimum_required(VERSION 3.20)
project(swarmmap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SWARMMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMMAP_BENCH "Build the benchmarks in bench/" ON)
option(SWARMMAP_TESTS "Build the tests" ON)
option(SWARMMAP_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; `make fuzz`)" OFF)
option(SWARMMAP_TSAN "Build with ThreadSanitizer (`make tsan`: the parallel studies)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-add contraction: a * b + c rounds twice on every compiler and target, so
# results do not change with the compiler's choice to fuse (GCC fuses by default wherever the
# target has FMA, e.g. -march=native on x86-64 since Haswell); the golden hashes depend on it.
add_compile_options(-ffp-contract=off)
if(SWARMMAP_TSAN)
  if(SWARMMAP_SANITIZE)
    message(FATAL_ERROR "SWARMMAP_TSAN and SWARMMAP_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 warns (-Wtsan) at every std::atomic_thread_fence, which TSan does not model; the
    # only ones are inside Boost.Asio's headers (the viewer's server), which `make tsan` does
    # not exercise.
    add_compile_options(-Wno-tsan)
  endif()
endif()
if(SWARMMAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SWARMMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWARMMAP_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything instrumented for coverage and checked by ASan + UBSan; libFuzzer's main is linked
  # only into the fuzz targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(BZip2 REQUIRED)
find_package(ZLIB REQUIRED)  # team/: map deltas are deflated, packets carry a CRC-32
find_package(Ceres REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Beast (HTTP + WebSocket) and Asio for the viewer
if(SWARMMAP_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

# The repository root; tests and benchmarks find ../shared relative to it.
set(SWARMMAP_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# swarmmap_module(NAME [DEPS ...]): a static library from src/NAME/*.cpp (tests excluded), and,
# when tests are on, an executable NAME_tests from src/NAME/*_test.cpp, labelled "unit".
function(swarmmap_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB all_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  set(lib_sources "")
  set(test_sources "")
  foreach(f ${all_sources})
    if(f MATCHES "_test\\.cpp$")
      list(APPEND test_sources ${f})
    else()
      list(APPEND lib_sources ${f})
    endif()
  endforeach()
  if(lib_sources)
    add_library(swarmmap_${name} STATIC ${lib_sources})
  else()
    add_library(swarmmap_${name} INTERFACE)
  endif()
  if(lib_sources)
    target_include_directories(swarmmap_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(swarmmap_${name} PUBLIC ${M_DEPS})
  else()
    target_include_directories(swarmmap_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(swarmmap_${name} INTERFACE ${M_DEPS})
  endif()
  if(SWARMMAP_TESTS AND test_sources)
    add_executable(${name}_tests ${test_sources})
    target_link_libraries(${name}_tests PRIVATE swarmmap_${name} GTest::gtest GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name}_tests PRIVATE SWARMMAP_ROOT="${SWARMMAP_ROOT}")
    gtest_discover_tests(${name}_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit
                         WORKING_DIRECTORY ${SWARMMAP_ROOT})
  endif()
endfunction()

swarmmap_module(core DEPS yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
swarmmap_module(world DEPS swarmmap_core PNG::PNG)
swarmmap_module(sim DEPS swarmmap_core swarmmap_world box2d::box2d)
swarmmap_module(estimation DEPS swarmmap_core swarmmap_slam Eigen3::Eigen)
swarmmap_module(mapping DEPS swarmmap_core)
swarmmap_module(planning DEPS swarmmap_core)
swarmmap_module(control DEPS swarmmap_core Eigen3::Eigen)
swarmmap_module(explore DEPS swarmmap_core swarmmap_mapping swarmmap_planning)
# The frontier explorer's closed-loop test rasterises a truth world (the test knows the truth;
# the explorer library does not link world/).
if(TARGET explore_tests)
  target_link_libraries(explore_tests PRIVATE swarmmap_world)
endif()
# The map alignment test on thesis map 1 builds robot grids with the simulator's ray caster (the
# test knows the truth; the mapping library does not link sim/ or world/).
if(TARGET mapping_tests)
  target_link_libraries(mapping_tests PRIVATE swarmmap_sim swarmmap_world)
endif()
# team/frontier_allocation orders a robot's targets with the ACS tour planner (planning/).
swarmmap_module(team DEPS swarmmap_core swarmmap_mapping swarmmap_planning ZLIB::ZLIB)
# The unknown-start-pose team test builds robot grids of map 1 with the simulator's ray caster.
if(TARGET team_tests)
  target_link_libraries(team_tests PRIVATE swarmmap_sim swarmmap_world)
endif()
swarmmap_module(agent DEPS swarmmap_core swarmmap_estimation swarmmap_mapping swarmmap_planning
                swarmmap_control swarmmap_explore swarmmap_team swarmmap_slam)
swarmmap_module(eval DEPS swarmmap_core swarmmap_world)
swarmmap_module(report DEPS swarmmap_eval swarmmap_mapping swarmmap_world swarmmap_planning PkgConfig::CAIRO
                PNG::PNG)
swarmmap_module(slam DEPS swarmmap_core Eigen3::Eigen Ceres::ceres BZip2::BZip2 fmt::fmt)
swarmmap_module(viewer DEPS swarmmap_core swarmmap_world swarmmap_sim Boost::headers
                Threads::Threads nlohmann_json::nlohmann_json)
swarmmap_module(runner DEPS swarmmap_core swarmmap_world swarmmap_sim swarmmap_agent swarmmap_eval
                swarmmap_mapping swarmmap_report)

# The CLI: every apps/swarmmap/*.cpp; each command file registers itself (command_registry.hpp).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/swarmmap/*.cpp)
add_executable(swarmmap ${cli_sources})
target_link_libraries(swarmmap PRIVATE swarmmap_core swarmmap_world swarmmap_sim swarmmap_estimation
  swarmmap_mapping swarmmap_planning swarmmap_control swarmmap_explore swarmmap_team swarmmap_agent
  swarmmap_eval swarmmap_report swarmmap_runner swarmmap_slam swarmmap_viewer CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(swarmmap PRIVATE SWARMMAP_VERSION="${PROJECT_VERSION}")
set_target_properties(swarmmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The browser viewer (web/): `npm ci` (again only when package-lock.json changes) and the esbuild
# bundle into web/dist, which `swarmmap serve` finds beside the binary's repository at run time.
# Node.js and npm come from scripts/deps.sh; the npm registry is reached only by `npm ci`.
find_program(NPM npm)
find_program(NODE node)
if(NPM AND NODE)
  set(web_dir ${CMAKE_CURRENT_SOURCE_DIR}/web)
  file(GLOB web_sources CONFIGURE_DEPENDS ${web_dir}/src/*.js)
  set(web_installed ${web_dir}/node_modules/.package-lock.json)
  add_custom_command(OUTPUT ${web_installed}
    COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${web_dir}
    DEPENDS ${web_dir}/package-lock.json ${web_dir}/package.json
    COMMENT "web: npm ci")
  add_custom_command(OUTPUT ${web_dir}/dist/main.js ${web_dir}/dist/index.html ${web_dir}/dist/style.css
    COMMAND ${NODE} build.mjs
    WORKING_DIRECTORY ${web_dir}
    DEPENDS ${web_installed} ${web_sources} ${web_dir}/index.html ${web_dir}/style.css
            ${web_dir}/build.mjs
    COMMENT "web: bundle the viewer page")
  add_custom_target(web ALL DEPENDS ${web_dir}/dist/main.js)
  add_dependencies(swarmmap web)
  if(SWARMMAP_TESTS)
    # Node's test runner: the protocol and security tests, and the browser tests in Debian's
    # Chromium driven by playwright-core; live mode (`swarmmap run --serve`). Each starts its
    # server on a free loopback port.
    foreach(t protocol live browser browser_live)
      add_test(NAME viewer_${t} COMMAND ${NODE} --test --test-reporter=spec test/${t}.test.mjs
               WORKING_DIRECTORY ${web_dir})
      set_tests_properties(viewer_${t} PROPERTIES LABELS "viewer" TIMEOUT 300
        ENVIRONMENT "SWARMMAP_CLI=$<TARGET_FILE:swarmmap>;VIEWER_TEST_OUT=${CMAKE_BINARY_DIR}/viewer-test-output/${t}")
    endforeach()
  endif()
else()
  message(WARNING "node/npm not found: the viewer page (web/) is not built; run scripts/deps.sh")
endif()

# Whole-program tests: tests/*_test.cpp drive the built CLI as a user would (label "cli").
if(SWARMMAP_TESTS)
  file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  if(cli_tests)
    add_executable(cli_tests ${cli_tests} ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_harness.cpp)
    target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    # cairo: plot tests read the written PNGs back (plot_frames_cli_test.cpp).
    target_link_libraries(cli_tests PRIVATE swarmmap_core GTest::gtest GTest::gtest_main
                          nlohmann_json::nlohmann_json PkgConfig::CAIRO)
    target_compile_definitions(cli_tests PRIVATE SWARMMAP_ROOT="${SWARMMAP_ROOT}"
                               SWARMMAP_CLI="$<TARGET_FILE:swarmmap>")
    add_dependencies(cli_tests swarmmap)
    gtest_discover_tests(cli_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli
                         WORKING_DIRECTORY ${SWARMMAP_ROOT})
  endif()
endif()

include(fuzz/fuzz.cmake)

if(SWARMMAP_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  foreach(b ${bench_sources})
    get_filename_component(bname ${b} NAME_WE)
    add_executable(${bname} ${b})
    target_link_libraries(${bname} PRIVATE swarmmap_core swarmmap_world swarmmap_sim
      swarmmap_estimation swarmmap_mapping swarmmap_planning swarmmap_control swarmmap_explore
      swarmmap_team swarmmap_agent swarmmap_eval swarmmap_report swarmmap_runner swarmmap_slam
      benchmark::benchmark)
    target_compile_definitions(${bname} PRIVATE SWARMMAP_ROOT="${SWARMMAP_ROOT}")
    set_target_properties(${bname} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  endforeach()
endif()
