# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""VTK's objects read into the numpy arrays the numerical core takes (adaptivevolume._core),
as the compiled module's vtkAdaptiveVolumeModel reads them: one component of point scalars,
origin at the extent's first point, component 0's piecewise-linear transfer functions."""
import warnings

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from . import _core

def read_field(image, scalars):
    """(scalars (nz, ny, nx) in their own type, origin, spacing, range) of a
    vtkImageData and its point array scalars (None if it has none); raises ValueError with
    the compiled module's messages on what it cannot integrate."""
    dims = image.GetDimensions()
    if image.GetNumberOfPoints() == 0 or min(dims) < 1:
        raise ValueError("The input's extent is empty.")
    if scalars is None:
        raise ValueError("The input has no point scalars.")
    if scalars.GetNumberOfComponents() != 1:
        raise ValueError('The input scalars "%s" have %d components; exactly one is supported.'
                         % (scalars.GetName() or "", scalars.GetNumberOfComponents()))
    direction = image.GetDirectionMatrix()
    if direction is not None and not direction.IsIdentity():
        raise ValueError("Oriented image data (a direction matrix other than identity) is not "
                         "supported.")
    raw = vtk_to_numpy(scalars)
    values = raw.reshape(dims[2], dims[1], dims[0])  # a view: the core reads it in place
    extent, origin, spacing = image.GetExtent(), image.GetOrigin(), image.GetSpacing()
    start = [origin[k] + extent[2 * k] * spacing[k] for k in range(3)]
    return values, start, list(spacing), list(scalars.GetRange(0))


def _nodes(function, columns):
    size = function.GetSize()
    out = np.zeros((size, columns))
    for i in range(size):
        value = [0.0] * (columns + 2)
        function.GetNodeValue(i, value)
        out[i] = value[:columns]
    return out


def read_transfer(prop):
    """(opacity (n, 2), clamp, colour (n, 4), clamp, unit distance) of component 0."""
    opacity = prop.GetScalarOpacity(0)
    if prop.GetColorChannels(0) == 1:
        grey = _nodes(prop.GetGrayTransferFunction(0), 2)
        color = np.column_stack([grey[:, 0], grey[:, 1], grey[:, 1], grey[:, 1]])
        clamp_color = prop.GetGrayTransferFunction(0).GetClamping() != 0
    else:
        rgb = prop.GetRGBTransferFunction(0)
        color = _nodes(rgb, 4)
        clamp_color = rgb.GetClamping() != 0
    return (_nodes(opacity, 2), opacity.GetClamping() != 0, color, clamp_color,
            prop.GetScalarOpacityUnitDistance(0))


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
            opacity, clamp_opacity, color, clamp_color, unit = read_transfer(prop)
            self.scene = _core.ImageScene(values, origin, spacing, nearest(prop), opacity,
                                          clamp_opacity, color, clamp_color, unit)
            if self.scene.warning:
                warnings.warn(self.scene.warning, stacklevel=3)
            self._key = key
            return True
        return False
