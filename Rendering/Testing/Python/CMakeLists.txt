# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Python tests run with Debian's interpreter (the one that owns python3-vtk9) and find the
# wrapped package in the build tree. Each gets the baseline and temporary directories.
foreach (test IN ITEMS TestAdaptiveVolumeMapper TestBricks TestIntegratorAPI)
  add_test(NAME AdaptiveVolumePython-${test}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py"
      "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline" "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(AdaptiveVolumePython-${test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination};AdaptiveVolume_MRI_DIR=${AdaptiveVolume_MRI_DIR}")
endforeach ()

# A short run of the random scenes (Testing/run-random-scenes.sh runs a thousand), of others
# seen along their axes, and the scenes that once missed epsilon.
add_test(NAME AdaptiveVolumePython-TestRandomScenes
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRandomScenes.py" --scenes 40)
add_test(NAME AdaptiveVolumePython-TestRandomScenesAlongAxes
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRandomScenes.py" --axis
    --seed 2 --scenes 20)
add_test(NAME AdaptiveVolumePython-TestRandomScenesOnceMissed
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRandomScenes.py" --once-missed)
add_test(NAME AdaptiveVolumePython-TestRandomScenesOnceMissedAlongAxes
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRandomScenes.py" --once-missed
    --axis)
set_tests_properties(AdaptiveVolumePython-TestRandomScenes
  AdaptiveVolumePython-TestRandomScenesAlongAxes
  AdaptiveVolumePython-TestRandomScenesOnceMissed
  AdaptiveVolumePython-TestRandomScenesOnceMissedAlongAxes PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination}")

# The Python examples run as documented (on VTK from PyPI too: run-pypi-tests.sh).
# The head example is not run where there is no head (CTest lists it as disabled).
set(no_head ON)
if (EXISTS "${AdaptiveVolume_MRI_DIR}/ch2.nii.gz")
  set(no_head OFF)
endif ()
add_test(NAME AdaptiveVolumePython-ExampleRenderVolume
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/render_volume.py"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/render_volume.png"
    "${AdaptiveVolume_MRI_DIR}/ch2.nii.gz")
set_tests_properties(AdaptiveVolumePython-ExampleRenderVolume PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination}"
  DISABLED ${no_head})
add_test(NAME AdaptiveVolumePython-ExampleFiveLines
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/five_lines.py"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(AdaptiveVolumePython-ExampleFiveLines PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination}")
