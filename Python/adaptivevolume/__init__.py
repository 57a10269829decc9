# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Accurate volume rendering by adaptive numerical integration, for VTK.

One import for either VTK::

    from adaptivevolume import vtkAdaptiveVolumeMapper

gives the compiled VTK module's mapper where the module was built against the running VTK
(e.g. Debian's VTK 9.1), and on VTK from PyPI (no C++ SDK) a Python class on top of
vtkOpenGLGPUVolumeRayCastMapper with the same methods, defaults and GLSL. Both variants have:

- attach(volume): the one extra line the Python variant needs, harmless on the compiled one;
- ImageIntegrator(image, property).render(camera, width, height, **settings): the CPU path,
  and integrate_image(image, property, camera, width, height, **settings) for one image;
- capture_float(renderer, mapper=None): a render read back as 32-bit float;
- compare(image, reference, tolerance, covered=None): the per-channel error;
- marschner_lobb(size), apply_preset(name, property, low, high): the test data;
- COMPILED: which variant this is; REFERENCE: the IntegrationMethod of the CPU reference.
"""
import importlib.util

if importlib.util.find_spec(__name__ + ".AdaptiveVolumeRendering") is not None:
    from ._compiled_variant import *  # noqa: F401,F403
else:
    from ._python_variant import *  # noqa: F401,F403
