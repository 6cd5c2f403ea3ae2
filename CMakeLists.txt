cmake_minimum_required(VERSION 3.20)
project(stegnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(STEGNAV_BUILD_TESTS "Build the Catch2 test suite" ON)
# Unity build: each target's sources compiled in batches of eight (CMake's
# UNITY_BUILD), so a fresh build parses each header once a batch instead of
# once a file (docs/hardening.md, "In CI"); turn it off for quick
# incremental builds of one file.
option(STEGNAV_UNITY_BUILD "Compile each target's sources in batches (CMake UNITY_BUILD)" ON)
set(CMAKE_UNITY_BUILD ${STEGNAV_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenCVParts REQUIRED COMPONENTS core imgproc imgcodecs dnn)
find_package(embree 3.12 REQUIRED)
find_package(assimp REQUIRED)
find_package(TBB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CURL REQUIRED)
find_package(octomap 1.9 REQUIRED)
# Recast/Detour (librecast-dev, recastnavigation 1.5.1): no CMake package, so
# found by hand; the library habitat-sim builds its navmesh with
find_path(RECAST_INCLUDE_DIR Recast.h PATH_SUFFIXES recastnavigation REQUIRED)
find_library(RECAST_LIBRARY Recast REQUIRED)
find_library(DETOUR_LIBRARY Detour REQUIRED)
add_library(RecastNavigation::RecastDetour INTERFACE IMPORTED)
target_include_directories(RecastNavigation::RecastDetour SYSTEM INTERFACE ${RECAST_INCLUDE_DIR})
target_link_libraries(RecastNavigation::RecastDetour INTERFACE ${DETOUR_LIBRARY} ${RECAST_LIBRARY})

add_compile_options(-Wall -Wextra)

# libFuzzer targets (clang): every target of such a build gets the coverage
# instrumentation and the sanitizers (cmake/Fuzz.cmake defines the targets)
option(STEGNAV_FUZZ "Build the libFuzzer targets (clang only; instruments every target)" OFF)
if(STEGNAV_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link -fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# One library per pipeline stage; its links say which stages it may use, and
# cmake/Layering.cmake checks them (and every #include) once all are defined.
# A stage's private headers sit beside its sources in src/<stage>/: no other
# stage can include them.
function(stegnav_stage_library stage)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/*.cpp)
  add_library(stegnav_${stage} STATIC ${sources})
  target_include_directories(stegnav_${stage} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage})
endfunction()

# The version string recorded in results: project version plus git revision.
execute_process(COMMAND git rev-parse --short HEAD
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE STEGNAV_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT STEGNAV_GIT_REVISION)
  set(STEGNAV_GIT_REVISION "unknown")
endif()

stegnav_stage_library(core)
target_link_libraries(stegnav_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                                   PRIVATE OpenCV::imgcodecs OpenCV::imgproc OpenCV::core)
# only version.cpp sees the revision, so a new commit recompiles one file
set_source_files_properties(src/core/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "STEGNAV_VERSION=\"${PROJECT_VERSION}\";STEGNAV_GIT_REVISION=\"${STEGNAV_GIT_REVISION}\"")
# the data root's last fallback: the source tree (core/data_paths.hpp)
set_source_files_properties(src/core/data_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "STEGNAV_SOURCE_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")

# sim reads HM3D-format scenes; scene writes them and checks what it writes
# with the simulator (navigable grid, rendering), so scene links sim.
stegnav_stage_library(sim)
target_link_libraries(stegnav_sim PUBLIC stegnav_core
                                  PRIVATE embree assimp::assimp TBB::tbb PkgConfig::OSMESA RecastNavigation::RecastDetour)

stegnav_stage_library(scene)
target_link_libraries(stegnav_scene PUBLIC stegnav_sim stegnav_core PRIVATE OpenCV::imgproc OpenCV::core)

# episodes (GOAT-Bench / ObjectNav files), the episode generator and the metrics
stegnav_stage_library(dataset)
target_link_libraries(stegnav_dataset PUBLIC stegnav_scene stegnav_sim stegnav_core PRIVATE ZLIB::ZLIB)

# the detector and appearance features; the simulated detector reads the
# instance buffer it is handed, never the simulator itself
stegnav_stage_library(perception)
target_link_libraries(stegnav_perception PUBLIC stegnav_core PRIVATE OpenCV::dnn OpenCV::imgproc OpenCV::core)

# the agent side: never links sim, scene, dataset or eval (no ground truth)
stegnav_stage_library(vlm)
target_link_libraries(stegnav_vlm PUBLIC stegnav_core PRIVATE stegnav_perception CURL::libcurl OpenCV::imgcodecs OpenCV::imgproc OpenCV::core)

# the agent's own maps: scene graph, OctoMap occupancy, frontiers. Built only
# from RGB-D, pose and detections: links core and perception, never sim,
# scene, dataset or eval.
stegnav_stage_library(mapping)
target_include_directories(stegnav_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(stegnav_mapping PUBLIC stegnav_perception stegnav_core
                                      PRIVATE ${OCTOMAP_LIBRARIES} OpenCV::imgcodecs OpenCV::imgproc OpenCV::core)

# the STEGNav policy and the baselines: maps, VLM, perception; no ground truth
stegnav_stage_library(agent)
target_link_libraries(stegnav_agent PUBLIC stegnav_mapping stegnav_vlm stegnav_perception stegnav_core
                                    PRIVATE OpenCV::imgcodecs OpenCV::imgproc OpenCV::core)

# what only reads run folders: result files, merge, tables, charts, the report;
# links only core and dataset (the maps' ground truth comes through dataset)
stegnav_stage_library(results)
target_link_libraries(stegnav_results PUBLIC stegnav_dataset stegnav_core
                                      PRIVATE OpenCV::imgcodecs OpenCV::imgproc OpenCV::core)

# the evaluation: runs agents in the simulator, embodiment, oracle, error analysis
stegnav_stage_library(eval)
target_link_libraries(stegnav_eval PUBLIC stegnav_results stegnav_agent stegnav_dataset stegnav_scene stegnav_sim
                                          stegnav_mapping stegnav_vlm stegnav_perception stegnav_core
                                   PRIVATE OpenCV::imgcodecs OpenCV::imgproc OpenCV::core)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(stegnav ${cli_sources})
target_include_directories(stegnav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(stegnav PRIVATE stegnav_eval stegnav_results stegnav_agent stegnav_mapping stegnav_vlm
                                      stegnav_perception stegnav_dataset stegnav_scene stegnav_sim stegnav_core
                              OpenCV::imgproc OpenCV::core)

# Precompiled headers: Eigen, nlohmann-json and the standard library are in
# nearly every translation unit (Eigen alone is ~120k preprocessed lines), so
# one precompiled header, built once with stegnav_core's flags, serves every
# stage and the binary (and one with Catch2 added serves the tests).
option(STEGNAV_PCH "Precompile the heavy third-party headers" ON)
set(STEGNAV_PCH_HEADERS <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>
    <algorithm> <array> <cmath> <cstdint> <functional> <map> <memory> <optional> <set> <sstream>
    <string> <string_view> <unordered_map> <utility> <vector>)
if(STEGNAV_PCH)
  target_precompile_headers(stegnav_core PRIVATE ${STEGNAV_PCH_HEADERS})
  foreach(stage scene sim dataset perception mapping vlm agent results eval)
    target_precompile_headers(stegnav_${stage} REUSE_FROM stegnav_core)
  endforeach()
  target_precompile_headers(stegnav REUSE_FROM stegnav_core)
  # the two sources with definitions of their own compile without it
  set_source_files_properties(src/core/version.cpp src/core/data_paths.cpp
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# the layering, enforced: forbidden links stop the configure (FATAL_ERROR)
include(cmake/Layering.cmake)
stegnav_check_layering(${CMAKE_CURRENT_SOURCE_DIR})

# cmake --install: the binary, and the data root beside it (core/data_paths.hpp)
include(GNUInstallDirs)
install(TARGETS stegnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs templates DESTINATION ${CMAKE_INSTALL_DATADIR}/stegnav)

if(STEGNAV_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_library(stegnav_test_main STATIC tests/test_main.cpp tests/test_pch.cpp)
  # Catch's main and implementation (CATCH_CONFIG_MAIN) in a translation unit of its own
  set_source_files_properties(tests/test_main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(stegnav_test_main PUBLIC Catch2::Catch2 Eigen3::Eigen nlohmann_json::nlohmann_json)
  # the definitions the tests see, here too, so the tests' precompiled header matches them
  target_compile_definitions(stegnav_test_main PUBLIC
    STEGNAV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    STEGNAV_BINARY="$<TARGET_FILE:stegnav>")
  if(STEGNAV_PCH)
    target_precompile_headers(stegnav_test_main PRIVATE ${STEGNAV_PCH_HEADERS} <catch2/catch.hpp>)
    # CATCH_CONFIG_MAIN must come before catch.hpp
    set_source_files_properties(tests/test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
  file(GLOB_RECURSE support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/support/*.cpp)
  add_library(stegnav_test_support STATIC ${support_sources})
  # one object a file, so that a user of one helper (the benchmarks' scene
  # writer) does not pull in the Catch2 assertions of another
  set_target_properties(stegnav_test_support PROPERTIES UNITY_BUILD OFF)
  target_include_directories(stegnav_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # fault_server.cpp speaks the VLM wire format (stegnav_vlm)
  target_link_libraries(stegnav_test_support PUBLIC stegnav_scene stegnav_sim stegnav_vlm stegnav_core Catch2::Catch2)
  target_compile_definitions(stegnav_test_support PUBLIC
    STEGNAV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    STEGNAV_BINARY="$<TARGET_FILE:stegnav>")

  # One test executable per stage. Labels: unit (a stage's own tests), cli
  # (tests/cli: the binary end to end), system (tests/system: scripts,
  # browser, Slurm). By default every TEST_CASE is one ctest test; with
  # STEGNAV_TESTS_PER_EXECUTABLE=ON (the sanitizer build) each executable is
  # one ctest test running all its cases in one process, since an
  # instrumented process is slow to start.
  option(STEGNAV_TESTS_PER_EXECUTABLE "One ctest test per stage executable instead of one per case" OFF)
  function(stegnav_stage_tests stage)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${stage}/*_test.cpp)
    if(NOT sources)
      return()
    endif()
    set(label unit)
    set(extra "")
    if(stage STREQUAL "cli")
      # the CLI tests copy one tiny split made once (tests/cli/make_shared_split.cmake)
      set(label cli)
      set(extra FIXTURES_REQUIRED stegnav_tiny_split ENVIRONMENT STEGNAV_TEST_SPLIT=${CMAKE_CURRENT_BINARY_DIR}/test-split)
    endif()
    add_executable(test_${stage} ${sources})
    target_link_libraries(test_${stage} PRIVATE stegnav_test_main stegnav_test_support ${ARGN})
    if(STEGNAV_PCH)
      target_precompile_headers(test_${stage} REUSE_FROM stegnav_test_main)
    endif()
    if(STEGNAV_TESTS_PER_EXECUTABLE AND stage STREQUAL "cli")
      # the CLI cases run the instrumented binary for seconds each: one process
      # a test file (Catch's file-name tags), so both cores share them
      foreach(source IN LISTS sources)
        get_filename_component(file ${source} NAME_WE)
        add_test(NAME "${stage}: every case of ${file}" COMMAND test_${stage} --filenames-as-tags "[#${file}]"
                 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
        # the files that run the binary for minutes start first (ctest runs the
        # highest COST first), so the two cores finish together
        set(cost 1)
        if(file MATCHES "^(kill_resume|eval_shard|bad_input|secrets|fault_injection)_cli_test$")
          set(cost 100)
        endif()
        set_tests_properties("${stage}: every case of ${file}" PROPERTIES LABELS ${label} TIMEOUT 3600 COST ${cost}
                             ${extra})
      endforeach()
    elseif(STEGNAV_TESTS_PER_EXECUTABLE)
      add_test(NAME "${stage}: every case" COMMAND test_${stage}
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties("${stage}: every case" PROPERTIES LABELS ${label} TIMEOUT 3600 ${extra})
    else()
      catch_discover_tests(test_${stage} TEST_PREFIX "${stage}: "
                           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                           PROPERTIES TIMEOUT 600 LABELS ${label} ${extra})
    endif()
  endfunction()
  add_test(NAME "cli: the shared tiny split is generated"
           COMMAND ${CMAKE_COMMAND} -DSTEGNAV=$<TARGET_FILE:stegnav> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/test-split
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli/make_shared_split.cmake)
  set_tests_properties("cli: the shared tiny split is generated" PROPERTIES FIXTURES_SETUP stegnav_tiny_split
                       LABELS cli TIMEOUT 600)
  stegnav_stage_tests(core stegnav_core)
  stegnav_stage_tests(scene stegnav_scene)
  stegnav_stage_tests(sim stegnav_sim)
  stegnav_stage_tests(dataset stegnav_dataset)
  stegnav_stage_tests(perception stegnav_perception stegnav_dataset)
  stegnav_stage_tests(vlm stegnav_vlm)
  stegnav_stage_tests(mapping stegnav_mapping)
  stegnav_stage_tests(agent stegnav_agent)
  stegnav_stage_tests(eval stegnav_eval)
  stegnav_stage_tests(results stegnav_results)
  stegnav_stage_tests(cli stegnav_sim stegnav_vlm)
  # whole-system tests driven by scripts, one tests/system/<what>.cmake each
  file(GLOB stegnav_system_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/system/*.cmake)
  foreach(system_test ${stegnav_system_tests})
    include(${system_test})
  endforeach()
  # the layering check itself: scratch projects with a forbidden include and
  # a forbidden link must fail to configure (tests/layering/)
  include(tests/layering/layering_tests.cmake)
  if(TARGET test_cli)
    add_dependencies(test_cli stegnav)
  endif()
endif()

# Benchmark helpers (the figures themselves are in benchmarks/README.md);
# CI builds without them (scripts/test.sh, scripts/lib/instrumented_build.sh).
option(STEGNAV_BENCHMARKS "Build the benchmark helpers of benchmarks/" ON)
if(STEGNAV_BUILD_TESTS AND STEGNAV_BENCHMARKS)
  add_executable(write_bench_scene benchmarks/write_bench_scene.cpp)
  target_link_libraries(write_bench_scene PRIVATE stegnav_test_support)
  add_executable(mapping_occupancy_bench benchmarks/mapping_occupancy_bench.cpp)
  target_link_libraries(mapping_occupancy_bench PRIVATE stegnav_mapping stegnav_sim stegnav_core)
  add_executable(mapping_bench benchmarks/mapping_bench.cpp)
  target_link_libraries(mapping_bench PRIVATE stegnav_mapping stegnav_perception stegnav_sim stegnav_core)
  add_executable(navmesh_bench benchmarks/navmesh_bench.cpp)
  target_link_libraries(navmesh_bench PRIVATE stegnav_sim stegnav_core)
endif()

# libFuzzer targets (STEGNAV_FUZZ=ON, clang): fuzz_<what>, docs/hardening.md
include(cmake/Fuzz.cmake)
