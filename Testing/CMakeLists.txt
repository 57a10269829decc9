# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(Benchmarks)
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Install)
add_subdirectory(Python)
