# Installs the module into a scratch prefix, then configures, builds and runs the downstream
# example Examples/Cxx/IntegrateImage against it with find_package(AdaptiveVolume).
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P TestFindPackage.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
foreach (step
    "install;${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${WORK_DIR}/prefix"
    "configure;${CMAKE_COMMAND};-S;${SOURCE_DIR}/Examples/Cxx/IntegrateImage;-B;${WORK_DIR}/build;-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix;-DCMAKE_BUILD_TYPE=Release"
    "build;${CMAKE_COMMAND};--build;${WORK_DIR}/build"
    "run;${WORK_DIR}/build/IntegrateImage;${WORK_DIR}/IntegrateImage.png")
  list(POP_FRONT step name)
  execute_process(COMMAND ${step} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "${name} failed (${result}):\n${out}")
  endif ()
  message(STATUS "${name}: ok")
endforeach ()
if (NOT EXISTS "${WORK_DIR}/IntegrateImage.png")
  message(FATAL_ERROR "the example wrote no image")
endif ()
