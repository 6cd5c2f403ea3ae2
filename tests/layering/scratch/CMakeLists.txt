# A scratch project for the layering tests (tests/layering/layering_tests.cmake):
# five stages shaped like stegnav's, each one source file; -DBREAK=<rule>
# breaks one rule of cmake/Layering.cmake, and the configure must stop.
#   BREAK=none             every rule kept: the configure succeeds
#   BREAK=include          src/agent includes a sim header it does not link
#   BREAK=private_include  src/agent includes sim's private header by path
#   BREAK=link             mapping (and agent) reach sim through core (transitively)
#   BREAK=results_link     results links sim
cmake_minimum_required(VERSION 3.20)
project(stegnav_layering_scratch LANGUAGES CXX)
set(BREAK "none" CACHE STRING "which rule to break")
set(root ${CMAKE_CURRENT_BINARY_DIR}/tree)
file(REMOVE_RECURSE ${root})
file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/include DESTINATION ${root})
if(BREAK STREQUAL "include")
  file(WRITE ${root}/src/agent/agent.cpp "#include \"stegnav/sim/simulator.hpp\"\nint agent_step() { return 1; }\n")
elseif(BREAK STREQUAL "private_include")
  file(WRITE ${root}/src/agent/agent.cpp "#include \"sim/embree_scene.hpp\"\nint agent_step() { return 1; }\n")
endif()
foreach(stage core sim dataset mapping agent results)
  add_library(stegnav_${stage} STATIC ${root}/src/${stage}/${stage}.cpp)
  target_include_directories(stegnav_${stage} PUBLIC ${root}/include PRIVATE ${root}/src/${stage})
endforeach()
target_link_libraries(stegnav_sim PUBLIC stegnav_core)
target_link_libraries(stegnav_dataset PUBLIC stegnav_sim stegnav_core)
target_link_libraries(stegnav_mapping PUBLIC stegnav_core)
target_link_libraries(stegnav_agent PUBLIC stegnav_mapping stegnav_core)
target_link_libraries(stegnav_results PUBLIC stegnav_dataset stegnav_core)
if(BREAK STREQUAL "link")
  # sim links core, so core linking sim is a cycle CMake accepts for static libraries
  target_link_libraries(stegnav_core PRIVATE stegnav_sim)
elseif(BREAK STREQUAL "results_link")
  target_link_libraries(stegnav_results PRIVATE stegnav_sim)
endif()
include(${STEGNAV_SOURCE_DIR}/cmake/Layering.cmake)
stegnav_check_layering(${root})
# a private header of sim included by path compiles only with src/ on the
# include path, which no stage has: building agent fails
