# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs the module into a scratch prefix, then configures, builds and runs the downstream
# examples Examples/Cxx/IntegrateImage (CPU path) and Examples/Cxx/RenderVolume (GPU mapper,
# needs DISPLAY) against it with find_package(AdaptiveVolume).
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P TestFindPackage.cmake
function (run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "${name} failed (${result}):\n${out}")
  endif ()
  message(STATUS "${name}: ok")
endfunction ()

file(REMOVE_RECURSE "${WORK_DIR}")
run_step(install "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
foreach (example IN ITEMS IntegrateImage RenderVolume)
  run_step("configure ${example}" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples/Cxx/${example}"
    -B "${WORK_DIR}/${example}" "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release)
  run_step("build ${example}" "${CMAKE_COMMAND}" --build "${WORK_DIR}/${example}")
  run_step("run ${example}" "${WORK_DIR}/${example}/${example}" "${WORK_DIR}/${example}.png")
  if (NOT EXISTS "${WORK_DIR}/${example}.png")
    message(FATAL_ERROR "${example} wrote no image")
  endif ()
endforeach ()
