# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The project's version, once: the module's and the plugin's project() read it, and the pip
# package's metadata too (pyproject.toml's regex names this line).
set(AdaptiveVolume_RELEASE 0.1.0)
