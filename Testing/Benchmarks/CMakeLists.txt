# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark's quick mode is a test: it checks that every output is written and consistent,
# never the timings. It needs the Python package and matplotlib (Module/setup.sh installs it).
add_test(NAME AdaptiveVolumeBenchmark-Quick
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchmarkQuick.py"
    "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(AdaptiveVolumeBenchmark-Quick PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination}:${CMAKE_CURRENT_SOURCE_DIR}"
  TIMEOUT 300)
