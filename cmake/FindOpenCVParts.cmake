# Finds the OpenCV modules stegnav uses from Debian's split -dev packages
# (libopencv-core-dev, libopencv-imgproc-dev, libopencv-imgcodecs-dev,
# libopencv-dnn-dev for the ONNX detector and CLIP encoder), which
# ship neither a CMake package nor a pkg-config file without libopencv-dev.
# Defines one imported target per module: OpenCV::core, OpenCV::imgproc, ...
find_path(OpenCVParts_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module IN LISTS OpenCVParts_FIND_COMPONENTS)
  find_library(OpenCVParts_${module}_LIBRARY opencv_${module} REQUIRED)
  if(NOT TARGET OpenCV::${module})
    add_library(OpenCV::${module} UNKNOWN IMPORTED)
    set_target_properties(OpenCV::${module} PROPERTIES
      IMPORTED_LOCATION "${OpenCVParts_${module}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${OpenCVParts_INCLUDE_DIR}")
  endif()
endforeach()
set(OpenCVParts_FOUND TRUE)
