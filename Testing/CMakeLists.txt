# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the project as a whole, not of one module: find_package from a downstream project,
# and the benchmark's quick mode.
add_subdirectory(Benchmarks)
add_subdirectory(Install)
