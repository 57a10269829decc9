# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""VTK's objects read into the numpy arrays the numerical core takes (adaptivevolume._core),
as the compiled module's vtkAdaptiveVolumeModel reads them: one component of point scalars,
origin at the extent's first point, component 0's piecewise-linear transfer functions."""
import warnings

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import VTK_CTF_RGB

from . import _core

def read_field(image, scalars):
    """(scalars (nz, ny, nx) in their own type, origin, spacing, range) of a
    vtkImageData and its point array scalars (None if it has none); raises ValueError with
    the core's message (avr::InputProblem) on what it cannot integrate."""
    dims = image.GetDimensions()
    direction = image.GetDirectionMatrix()
    problem = _core.input_problem(
        empty=image.GetNumberOfPoints() == 0 or min(dims) < 1, has_scalars=scalars is not None,
        components=scalars.GetNumberOfComponents() if scalars is not None else 1,
        scalars_name=(scalars.GetName() or "") if scalars is not None else "",
        oriented=direction is not None and not direction.IsIdentity())
    if problem:
        raise ValueError(problem)
    raw = vtk_to_numpy(scalars)
    values = raw.reshape(dims[2], dims[1], dims[0])  # a view: the core reads it in place
    extent, origin, spacing = image.GetExtent(), image.GetOrigin(), image.GetSpacing()
    start = [origin[k] + extent[2 * k] * spacing[k] for k in range(3)]
    return values, start, list(spacing), list(scalars.GetRange(0))


def _nodes(function, columns):
    """The nodes (n, columns), and whether any bends (_core.node_bends)."""
    size = function.GetSize()
    out = np.zeros((size, columns))
    bends = False
    for i in range(size):
        value = [0.0] * (columns + 2)
        function.GetNodeValue(i, value)
        out[i] = value[:columns]
        bends = bends or _core.node_bends(*value[columns:])
    return out, bends


def read_transfer(prop):
    """(opacity (n, 2), clamp, colour (n, 4), clamp, unit distance) of component 0, and what
    the model loses of them (_core.transfer_reading_warning; empty when nothing)."""
    opacity, bends = _nodes(prop.GetScalarOpacity(0), 2)
    not_rgb = False
    if prop.GetColorChannels(0) == 1:
        grey, grey_bends = _nodes(prop.GetGrayTransferFunction(0), 2)
        color = np.column_stack([grey[:, 0], grey[:, 1], grey[:, 1], grey[:, 1]])
        clamp_color = prop.GetGrayTransferFunction(0).GetClamping() != 0
        bends = bends or grey_bends
    else:
        rgb = prop.GetRGBTransferFunction(0)
        color, color_bends = _nodes(rgb, 4)
        clamp_color = rgb.GetClamping() != 0
        bends = bends or color_bends
        not_rgb = rgb.GetColorSpace() != VTK_CTF_RGB
    return (opacity, prop.GetScalarOpacity(0).GetClamping() != 0, color, clamp_color,
            prop.GetScalarOpacityUnitDistance(0), _core.transfer_reading_warning(bends, not_rgb))


def ndc_to_world(camera, width, height):
    """The inverse of the camera's composite projection for a width x height viewport (NaN
    where it has none)."""
    aspect = width / height if height > 0 else 1.0  # the core refuses the size itself
    matrix = camera.GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0)
    forward = np.array([[matrix.GetElement(r, c) for c in range(4)] for r in range(4)])
    try:
        return np.linalg.inv(forward)
    except np.linalg.LinAlgError:
        return np.full((4, 4), np.nan)  # the core says what is wrong with the camera


def nearest(prop):
    return prop.GetInterpolationType() == 0  # VTK_NEAREST_INTERPOLATION


class SceneCache:
    """The core's copy of an image and a volume property (adaptivevolume._core.ImageScene),
    made again only when either, or the interpolation, changes."""

    def __init__(self):
        self._key = None
        self.scene = None
        self.range = None

    def update(self, image, prop, scalars=None):
        """scalars: the point array to integrate (default: the image's active scalars)."""
        if image is None:
            raise ValueError(_core.NO_INPUT_MESSAGE)
        if scalars is None:
            scalars = image.GetPointData().GetScalars()
        key = (id(image), image.GetMTime(), id(scalars), id(prop), prop.GetMTime(),
               nearest(prop))
        if key != self._key:
            values, origin, spacing, self.range = read_field(image, scalars)
            opacity, clamp_opacity, color, clamp_color, unit, lost = read_transfer(prop)
            self.scene = _core.ImageScene(values, origin, spacing, nearest(prop), opacity,
                                          clamp_opacity, color, clamp_color, unit)
            for warning in (lost, self.scene.warning):
                if warning:
                    warnings.warn(warning, stacklevel=3)
            self._key = key
            return True
        return False
