# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The VTK-free core and its unit tests under AddressSanitizer and UndefinedBehaviorSanitizer, a
# project of its own (VTK is built without them): Testing/run-tests.sh configures it into
# build/sanitizers and runs its tests.
cmake_minimum_required(VERSION 3.16)
project(AdaptiveVolumeSanitizers LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(glm REQUIRED)
enable_testing()

# Any finding stops the test that makes it.
add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined
  -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)

# The core's and its tests' own lists, not copies.
add_subdirectory(../.. core)
add_subdirectory(.. tests)
