# The pipeline's layering, enforced at configure time.
#
# Each stage is a library stegnav_<stage> whose links say which stages it may
# use. stegnav_check_layering(ROOT) stops the configure with FATAL_ERROR when
#   1. a ground-truth-free stage (agent, mapping, vlm, perception) reaches a
#      ground-truth stage (sim, scene, dataset, eval, results) through its
#      links, directly or transitively;
#   2. results links another stage than core and dataset;
#   3. a source or public header of a stage includes the public header of a
#      stage it does not link directly ("stegnav/<other>/...").
# Private headers sit in src/<stage>/ beside their sources, and no target has
# src/ on its include path, so no other stage can include them.
# tests/layering/ configures scratch projects that break each rule and
# expects this module to stop them.

set(STEGNAV_STAGES core scene sim dataset perception mapping vlm agent eval results)
set(STEGNAV_GROUND_TRUTH_FREE_STAGES agent mapping vlm perception)
set(STEGNAV_GROUND_TRUTH_STAGES sim scene dataset eval results)

# The stages `target` links directly (its LINK_LIBRARIES), as stage names.
function(_stegnav_direct_stages target out)
  set(stages "")
  get_target_property(links ${target} LINK_LIBRARIES)
  if(links)
    foreach(link IN LISTS links)
      # plain names and generator expressions such as $<LINK_ONLY:stegnav_x>
      string(REGEX MATCHALL "stegnav_[a-z_]+" names "${link}")
      foreach(name IN LISTS names)
        string(REGEX REPLACE "^stegnav_" "" stage "${name}")
        if(stage IN_LIST STEGNAV_STAGES)
          list(APPEND stages ${stage})
        endif()
      endforeach()
    endforeach()
  endif()
  list(REMOVE_DUPLICATES stages)
  set(${out} "${stages}" PARENT_SCOPE)
endfunction()

# Every stage reachable from `stage` through links, each with the path that
# reaches it ("agent -> mapping -> sim") in <out>_PATH_<stage>.
function(_stegnav_reachable stage out)
  set(seen "")
  set(todo ${stage})
  set(path_${stage} "${stage}")
  while(todo)
    list(POP_FRONT todo current)
    if(NOT TARGET stegnav_${current})
      continue()
    endif()
    _stegnav_direct_stages(stegnav_${current} next)
    foreach(n IN LISTS next)
      if(NOT n IN_LIST seen AND NOT n STREQUAL stage)
        list(APPEND seen ${n})
        list(APPEND todo ${n})
        set(path_${n} "${path_${current}} -> ${n}")
        set(${out}_PATH_${n} "${path_${n}}" PARENT_SCOPE)
      endif()
    endforeach()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()

# The #include "stegnav/<other>/..." lines of a stage's sources and public
# headers that name a stage it does not link directly.
function(_stegnav_check_includes root stage allowed)
  file(GLOB_RECURSE files ${root}/src/${stage}/*.cpp ${root}/src/${stage}/*.hpp
                          ${root}/include/stegnav/${stage}/*.hpp)
  foreach(file IN LISTS files)
    file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]stegnav/")
    foreach(line IN LISTS lines)
      string(REGEX MATCH "stegnav/([a-z_]+)/" match "${line}")
      set(other "${CMAKE_MATCH_1}")
      if(other STREQUAL stage OR NOT other IN_LIST STEGNAV_STAGES)
        continue()
      endif()
      if(NOT other IN_LIST allowed)
        file(RELATIVE_PATH shown ${root} ${file})
        string(STRIP "${line}" text)
        message(FATAL_ERROR "layering: ${shown}: ${text}: stage ${stage} includes stage ${other}, "
                            "which stegnav_${stage} does not link (its stages: ${allowed})")
      endif()
    endforeach()
  endforeach()
endfunction()

function(stegnav_check_layering root)
  foreach(stage IN LISTS STEGNAV_STAGES)
    if(NOT TARGET stegnav_${stage})
      continue()
    endif()
    _stegnav_direct_stages(stegnav_${stage} direct)
    _stegnav_reachable(${stage} reachable)
    if(stage IN_LIST STEGNAV_GROUND_TRUTH_FREE_STAGES)
      foreach(bad IN LISTS STEGNAV_GROUND_TRUTH_STAGES)
        if(bad IN_LIST reachable)
          message(FATAL_ERROR "layering: stegnav_${stage} reaches the ground-truth stage ${bad} "
                              "(${reachable_PATH_${bad}}): agent, mapping, vlm and perception must never "
                              "link sim, scene, dataset, eval or results")
        endif()
      endforeach()
    endif()
    if(stage STREQUAL "results")
      foreach(d IN LISTS direct)
        if(NOT d MATCHES "^(core|dataset)$")
          message(FATAL_ERROR "layering: stegnav_results links stegnav_${d}: results reads run folders "
                              "and links only core and dataset")
        endif()
      endforeach()
    endif()
    _stegnav_check_includes(${root} ${stage} "${direct}")
  endforeach()
  message(STATUS "layering: every stage's links and includes follow the pipeline")
endfunction()
