# cmake -DSTEGNAV=<binary> -DOUT=<folder> -P make_shared_split.cmake
# The tiny split of tests/support/eval_runs.hpp (make_tiny_split), generated
# once for the whole CLI suite: OUT/1 and OUT/2 hold one generated house
# (seed 11, 3 to 4 rooms, one storey: the same commands as
# tests/support/eval_runs.cpp) and one or two GOAT episodes (seed 3) each.
foreach(episodes 1 2)
  set(root ${OUT}/${episodes})
  file(REMOVE_RECURSE ${root})
  execute_process(COMMAND ${STEGNAV} gen-scenes --out ${root} --count 1 --seed 11 --min-rooms 3 --max-rooms 4
                          --storeys 1
                  RESULT_VARIABLE scenes ERROR_VARIABLE scenes_err OUTPUT_QUIET)
  if(NOT scenes EQUAL 0)
    message(FATAL_ERROR "gen-scenes failed: ${scenes_err}")
  endif()
  execute_process(COMMAND ${STEGNAV} gen-episodes --scenes ${root}/scenes/val --out ${root}/episodes --kind goat
                          --episodes-per-scene ${episodes} --seed 3
                  RESULT_VARIABLE made ERROR_VARIABLE made_err OUTPUT_QUIET)
  if(NOT made EQUAL 0)
    message(FATAL_ERROR "gen-episodes failed: ${made_err}")
  endif()
endforeach()
message("the shared tiny split is in ${OUT}")
