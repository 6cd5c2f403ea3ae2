# cmake -DSOURCE=... -DBUILD=... -DBREAK=... -DSTEGNAV_SOURCE_DIR=... -P configure_and_build.cmake
# Configures and builds the scratch project; prints "build failed" with the
# compiler's output when the build fails (the configure failing is an error).
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BUILD} -DBREAK=${BREAK}
                        -DSTEGNAV_SOURCE_DIR=${STEGNAV_SOURCE_DIR}
                RESULT_VARIABLE configured OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configure failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD}
                RESULT_VARIABLE built OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT built EQUAL 0)
  message("build failed:\n${out}\n${err}")
  if(BREAK STREQUAL "none")
    message(FATAL_ERROR "the unbroken scratch project must build")
  endif()
else()
  message("configured and built")
  if(NOT BREAK STREQUAL "none")
    message(FATAL_ERROR "the build of BREAK=${BREAK} succeeded but must fail")
  endif()
endif()
