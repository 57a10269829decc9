# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The Python package on Debian's VTK: the wrapped modules land in
# <python_destination>/adaptivevolume; the package's Python files go beside them, in the build
# tree and when installed. (The pip package, pip/, installs the same files beside its own
# extension instead.)
set(python_package_dir "${CMAKE_BINARY_DIR}/${python_destination}/adaptivevolume")
file(GLOB python_package_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/adaptivevolume"
  CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/adaptivevolume/*.py")
foreach (file IN LISTS python_package_files)
  configure_file("adaptivevolume/${file}" "${python_package_dir}/${file}" COPYONLY)
  install(FILES "${python_package_dir}/${file}"
    DESTINATION "${python_destination}/adaptivevolume"
    COMPONENT python)
endforeach ()
