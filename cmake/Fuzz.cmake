# libFuzzer targets, one per parser of outside input (docs/hardening.md):
#   cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DSTEGNAV_FUZZ=ON
# builds fuzz_<what> from tests/fuzz/fuzz_<what>.cpp; the seed corpora are in
# tests/fuzz/corpus/<what>/ (scripts/fuzz.sh builds and runs them all, in the
# instrumented build scripts/sanitize.sh runs the test suite in: the
# libraries' coverage instrumentation costs the tests little, and the code is
# compiled once for both).
if(NOT STEGNAV_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STEGNAV_FUZZ=ON needs clang (libFuzzer), the compiler is ${CMAKE_CXX_COMPILER_ID}: "
                      "configure a new build folder with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(STEGNAV_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# Coverage and sanitizers in our own code too, not only in the target's file:
# the top-level CMakeLists.txt compiles every target of this build (the
# libraries, the binary, the tests) with -fsanitize=fuzzer-no-link and the
# sanitizers when STEGNAV_FUZZ is on, before any target is defined, so one
# precompiled header serves them all and the test suite runs on the same
# objects the fuzz targets link.

# fuzz_<what>: the file and the libraries it needs
function(stegnav_fuzz_target what)
  add_executable(fuzz_${what} ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/fuzz_${what}.cpp)
  target_include_directories(fuzz_${what} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_options(fuzz_${what} PRIVATE -fsanitize=fuzzer ${STEGNAV_FUZZ_SANITIZERS})
  target_link_options(fuzz_${what} PRIVATE -fsanitize=fuzzer ${STEGNAV_FUZZ_SANITIZERS})
  target_link_libraries(fuzz_${what} PRIVATE ${ARGN})
endfunction()

stegnav_fuzz_target(goat_episode stegnav_dataset)
stegnav_fuzz_target(objectnav_episode stegnav_dataset)
stegnav_fuzz_target(semantic_txt stegnav_sim)
stegnav_fuzz_target(navmesh stegnav_sim)
stegnav_fuzz_target(properties stegnav_scene)
stegnav_fuzz_target(vlm_replies stegnav_vlm)
stegnav_fuzz_target(openai_response stegnav_vlm)
stegnav_fuzz_target(config stegnav_eval)
