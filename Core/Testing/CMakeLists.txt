# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the VTK-free numerical core: they link the core alone.
add_executable(TestAdaptiveVolumeCore TestAdaptiveVolumeCore.cxx)
target_link_libraries(TestAdaptiveVolumeCore PRIVATE AdaptiveVolumeCore)

foreach (part IN ITEMS closed-forms convergence reference hard-cases hostile pixel-rays piece-bins guard-bounds)
  add_test(NAME AdaptiveVolumeCore-${part} COMMAND TestAdaptiveVolumeCore ${part})
endforeach ()
