"""Accurate volume rendering by adaptive numerical integration, for VTK.

The compiled VTK module's classes, e.g.::

    from adaptivevolume import vtkAdaptiveVolumeIntegrator, vtkMarschnerLobbSource
"""
from .AdaptiveVolumeData import *  # noqa: F401,F403
from .AdaptiveVolumeRendering import *  # noqa: F401,F403
