# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The tests of AdaptiveVolume::Rendering (vtk_module_build adds this folder): the mapper and the
# integrator from C++ and through the Python package, baselines in Data/Baseline.
add_subdirectory(Cxx)
add_subdirectory(Python)
