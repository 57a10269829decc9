# Python tests run with Debian's interpreter (the one that owns python3-vtk9) and find the
# wrapped package in the build tree.
foreach (test IN ITEMS TestIntegratorAPI)
  add_test(NAME AdaptiveVolumePython-${test}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties(AdaptiveVolumePython-${test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination}")
endforeach ()
