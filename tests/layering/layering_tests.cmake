# The layering check's own tests: tests/layering/scratch configured with each
# rule broken in turn must stop with the rule's message; unbroken, it must
# configure (and build: a private header cannot be reached from another stage).
set(stegnav_layering_cases
  "include|layering: src/agent/agent.cpp: #include .stegnav/sim/simulator.hpp.: stage agent includes stage sim"
  "link|layering: stegnav_mapping reaches the ground-truth stage sim .mapping -> core -> sim.: agent, mapping, vlm and perception must never link"
  "results_link|layering: stegnav_results links stegnav_sim")
foreach(case IN LISTS stegnav_layering_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 rule)
  list(GET parts 1 expected)
  # CMake wraps a message's lines at spaces
  string(REPLACE " " "[ \n]+" expected "${expected}")
  set(name "architecture: the configure stops a forbidden ${rule}")
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/tests/layering/scratch
                   -B ${CMAKE_CURRENT_BINARY_DIR}/layering/${rule} -DBREAK=${rule}
                   -DSTEGNAV_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties("${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${expected}" LABELS unit)
endforeach()
# configure_and_build.cmake on the scratch project with BREAK=<rule>
function(stegnav_layering_build_test name rule)
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/tests/layering/scratch
                   -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/layering/${rule} -DBREAK=${rule}
                   -DSTEGNAV_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/layering/configure_and_build.cmake)
  set_tests_properties("${name}" PROPERTIES LABELS unit ${ARGN})
endfunction()
# unbroken: configures and builds
stegnav_layering_build_test("architecture: the scratch project with every rule kept configures and builds" none)
# a private header of another stage: the configure passes (no "stegnav/" path)
# but the build fails, as no stage has src/ on its include path
stegnav_layering_build_test("architecture: the build stops a forbidden private include" private_include
                            PASS_REGULAR_EXPRESSION "build failed.*sim/embree_scene.hpp")
