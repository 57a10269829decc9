# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkAdaptiveVolumeMapper for VTK from PyPI: a Python class on top of
vtkOpenGLGPUVolumeRayCastMapper with the compiled mapper's methods, defaults and GLSL.

VTK calls no Python override from C++, so the class works through the mapper's render events,
and it needs to be told its volume once (VTK does not tell a mapper which volume it draws)::

    adaptivevolume.attach(volume)   # after volume.SetMapper(mapper)

What differs from the compiled class: a single-slice input falls back to the stock ray caster
(the compiled mapper hands VTK a two-point slab through a protected member), and invalid
settings are reported and the last valid ones kept.
"""
import os

import numpy as np
from vtkmodules.vtkCommonCore import (VTK_FLOAT, reference, vtkCommand, vtkOutputWindow,
                                      vtkWeakReference)
from vtkmodules.vtkRenderingCore import vtkAbstractMapper, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkTextureObject
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

from . import _core, _scene

# The shaders the pip build installs beside this file (Rendering/Shaders/avrShaderFiles.cmake's
# one list), each known by its name less the prefix: avrRiemann.glsl is "riemann".
SHADER_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "shaders")
SHADER_PREFIX = "avr"

_DEFAULTS = _core.defaults()
# The enumerations' ranges (clamped, as vtkSetClampMacro does; the mapper has no reference).
_ENUMS = {"IntegrationMethod": (_core.RIEMANN, _core.DECOUPLED),
          "ErrorControl": (_core.BUDGET, _core.PAPER),
          "RiemannPlacement": (_core.MIDPOINT, _core.STOCK)}
# The others (the core's one list of settings, less the CPU path's own), by kind.
_UNIFORM_SETTINGS = {name: kind for name, kind, cpu_only in _core.settings()
                     if not cpu_only and kind != "enumeration"}


def _shader_sources():
    sources = {}
    for name in sorted(os.listdir(SHADER_DIR)):
        key = os.path.splitext(name)[0][len(SHADER_PREFIX):].lower()
        with open(os.path.join(SHADER_DIR, name)) as f:
            sources[key] = f.read()
    return sources


def _message(kind, mapper, text):
    """An error or warning through VTK's output window, as vtkErrorMacro would print it."""
    window = vtkOutputWindow.GetInstance()
    display = window.DisplayErrorText if kind == "Error" else window.DisplayWarningText
    display("%s: In vtkAdaptiveVolumeMapper (Python) %#x:\n%s\n" % (kind, id(mapper), text))


class vtkAdaptiveVolumeMapper(vtkOpenGLGPUVolumeRayCastMapper):
    """The adaptive GPU mapper: see the compiled class's documentation (README)."""

    RIEMANN, COUPLED, DECOUPLED = _core.RIEMANN, _core.COUPLED, _core.DECOUPLED
    BUDGET, PAPER = _core.BUDGET, _core.PAPER
    MIDPOINT, STOCK = _core.MIDPOINT, _core.STOCK

    def __init__(self):
        super().__init__()
        self._settings = {name: _DEFAULTS[name]
                          for name in tuple(_ENUMS) + tuple(_UNIFORM_SETTINGS)}
        self._valid = dict(self._settings)
        self._exact = True
        self._evaluations = False
        self._volume = None
        self._fallback = ""
        self._tolerance_warning = ""
        self._precision_warning = ""
        self._cache = _scene.SceneCache()
        self._scene = None
        self._blocks = vtkTextureObject()
        self._transfer = vtkTextureObject()
        self._textures_window = None
        self._textures_active = False
        self._installed = None  # (volume id, declarations) of what is on the shader property
        self._sources = _shader_sources()
        # The shader's table correction is undone by tau: the distance must stay fixed.
        self.AutoAdjustSampleDistancesOff()
        self.LockSampleDistanceToInputSpacingOff()
        # Module functions, not bound methods: a bound method held by the C++ observer would
        # keep this Python object, and through it the mapper, alive for ever. VTK hands the
        # callback the mapper, with this class and its attributes, however often re-wrapped.
        self.AddObserver(vtkCommand.VolumeMapperRenderStartEvent, _on_render_start)
        self.AddObserver(vtkCommand.VolumeMapperRenderEndEvent, _on_render_end)

    # --- the compiled class's API ----------------------------------------------------------

    @staticmethod
    def GetMaxPieces():
        return _core.MAX_PIECES

    @staticmethod
    def GetMinTolerance():
        return _core.MIN_TOLERANCE

    def GetIntegrationMethodAsString(self):
        return _core.method_name(self._settings["IntegrationMethod"])

    def GetErrorControlAsString(self):
        return _core.error_control_name(self._settings["ErrorControl"])

    def GetFallbackReason(self):
        return self._fallback

    def SetExactInterpolation(self, on):
        self._exact = bool(on)

    def GetExactInterpolation(self):
        return int(self._exact)

    def ExactInterpolationOn(self):
        self._exact = True

    def ExactInterpolationOff(self):
        self._exact = False

    def SetEvaluationOutput(self, on):
        self._evaluations = bool(on)

    def GetEvaluationOutput(self):
        return int(self._evaluations)

    def EvaluationOutputOn(self):
        self._evaluations = True

    def EvaluationOutputOff(self):
        self._evaluations = False

    def SetIntegrationMethodToRiemann(self):
        self.SetIntegrationMethod(self.RIEMANN)

    def SetIntegrationMethodToCoupled(self):
        self.SetIntegrationMethod(self.COUPLED)

    def SetIntegrationMethodToDecoupled(self):
        self.SetIntegrationMethod(self.DECOUPLED)

    def SetErrorControlToBudget(self):
        self.SetErrorControl(self.BUDGET)

    def SetErrorControlToPaper(self):
        self.SetErrorControl(self.PAPER)

    def SetRiemannPlacementToMidpoint(self):
        self.SetRiemannPlacement(self.MIDPOINT)

    def SetRiemannPlacementToStock(self):
        self.SetRiemannPlacement(self.STOCK)

    def __str__(self):
        """VTK's PrintSelf of the superclass, then the integrator's settings."""
        s = self._settings
        lines = ["IntegrationMethod: %s" % self.GetIntegrationMethodAsString(),
                 "ErrorControl: %s" % self.GetErrorControlAsString(),
                 "RiemannPlacement: %s" % _core.placement_name(s["RiemannPlacement"])]
        lines += ["%s: %s%s" % (name, s[name] if isinstance(s[name], int) else "%g" % s[name],
                                " voxels" if kind == "length" else "")
                  for name, kind in _UNIFORM_SETTINGS.items()]
        lines += ["ExactInterpolation: %s" % ("On" if self._exact else "Off"),
                  "EvaluationOutput: %s" % ("On" if self._evaluations else "Off"),
                  "FallbackReason: %s" % (self._fallback or "(none)")]
        return super().__str__() + "".join("  %s\n" % line for line in lines)

    def attach(self, volume):
        """Tells the mapper the volume it draws (adaptivevolume.attach does it). Held weakly, at
        the C++ level: the volume holds the mapper."""
        self._volume = vtkWeakReference()
        self._volume.Set(volume)

    # --- one frame -------------------------------------------------------------------------

    def _selected_scalars(self, image):
        """The array of image this mapper draws, as the superclass selects it (ScalarMode,
        ArrayName or ArrayId), and whether it is cell data."""
        cells = reference(0)
        scalars = vtkAbstractMapper.GetScalars(image, self.GetScalarMode(),
                                               self.GetArrayAccessMode(), self.GetArrayId(),
                                               self.GetArrayName(), cells)
        return scalars, int(cells) != 0

    def _scene_traits(self, volume, image):
        """What of the scene decides whether the GLSL draws it (the compiled mapper's
        avr::ShaderSceneTraits), for _core.shader_fallback_reason."""
        if image is None or not image.IsA("vtkImageData"):
            return {"image_data": False}
        prop = volume.GetProperty()
        scalars, cells = self._selected_scalars(image)
        direction = image.GetDirectionMatrix()
        return {"composite_blend": self.GetBlendMode() == self.COMPOSITE_BLEND,
                "one_component_points": (scalars is not None and not cells and
                                         scalars.GetNumberOfComponents() == 1),
                "shade": bool(prop.GetShade(0)),
                "transfer_function_2d": prop.GetTransferFunctionMode() == prop.TF_2D,
                "gradient_opacity": bool(prop.HasGradientOpacity(0)),
                "cropping": bool(self.GetCropping()),
                "mask": self.GetMaskInput() is not None,
                "oriented": direction is not None and not direction.IsIdentity(),
                "single_slice": min(image.GetDimensions()) < 2}

    def _render_stock(self, volume, reason):
        if reason != self._fallback:
            _message("Warning", self, _core.shader_fallback_warning(reason))
        self._fallback = reason
        self._remove_shader(volume)
        image = self.GetInput()
        if image is not None and image.IsA("vtkImageData"):
            self.SetSampleDistance(self._settings["RiemannStep"] * min(image.GetSpacing()))

    def _remove_shader(self, volume):
        if self._installed and self._installed[0] == id(volume):
            shader = volume.GetShaderProperty()
            for vertex, tag, _ in _core.shader_replacements("", "", ""):
                if vertex:
                    shader.ClearVertexShaderReplacement(tag, True)
                else:
                    shader.ClearFragmentShaderReplacement(tag, True)
            uniforms = shader.GetFragmentCustomUniforms()
            for name in [uniforms.GetNthUniformName(i)
                         for i in range(uniforms.GetNumberOfUniforms())]:
                if _core.is_shader_uniform(name):
                    uniforms.RemoveUniform(name)
            self._installed = None

    def _renderer(self, volume):
        for i in range(volume.GetNumberOfConsumers()):
            consumer = volume.GetConsumer(i)
            if isinstance(consumer, vtkRenderer) and consumer.GetRenderWindow() is not None:
                return consumer
        return None

    def _window(self, volume):
        renderer = self._renderer(volume)
        return renderer.GetRenderWindow() if renderer is not None else None

    def _uniforms(self, volume):
        """(name, integer, values) of the shader's uniforms for this frame's camera."""
        renderer = self._renderer(volume)
        camera = renderer.GetActiveCamera()
        rows = lambda m: [[m.GetElement(r, c) for c in range(4)] for r in range(4)]  # noqa: E731
        projection = camera.GetCompositeProjectionTransformMatrix(
            renderer.GetTiledAspectRatio(), -1.0, 1.0)
        return self._scene.uniforms(self._valid, camera.GetPosition(), camera.GetFocalPoint(),
                                    camera.GetClippingRange(), rows(projection),
                                    rows(volume.GetMatrix()),
                                    self._blocks.GetTextureUnit(),
                                    self._transfer.GetTextureUnit())

    def _update_scene(self, volume, image, window):
        """The core's shader tables, rebuilt when the input or the property change."""
        prop = volume.GetProperty()
        if self._cache.update(image, prop, self._selected_scalars(image)[0]):
            self._scene = _core.ShaderScene(self._cache.scene, self._cache.range,
                                            prop.GetScalarOpacityUnitDistance(0))
            self._textures_window = None
        if self._textures_window is not window:
            for texture in (self._blocks, self._transfer):
                texture.SetContext(window)
                for wrap in (texture.SetWrapS, texture.SetWrapT, texture.SetWrapR):
                    wrap(vtkTextureObject.ClampToEdge)
            nx, ny, nz = self._scene.block_count
            nx *= _core.BLOCK_TEXELS
            blocks = np.ascontiguousarray(self._scene.blocks)
            if not self._blocks.Create3DFromRaw(nx, ny, nz, 4, VTK_FLOAT, blocks):
                raise ValueError("Could not create the %d x %d x %d min-max block texture."
                                 % (nx, ny, nz))
            transfer = np.ascontiguousarray(self._scene.transfer)
            if not self._transfer.Create2DFromRaw(_core.PIECE_TEXELS, transfer.shape[0], 4,
                                                  VTK_FLOAT, transfer):
                raise ValueError("Could not create the %d x %d transfer-function texture."
                                 % (_core.PIECE_TEXELS, transfer.shape[0]))
            self._textures_window = window

    def _install_shader(self, volume):
        s = self._settings
        nearest = volume.GetProperty().GetInterpolationType() == 0
        declarations = _core.shader_declarations(
            s["IntegrationMethod"], s["ErrorControl"], s["RiemannPlacement"], nearest,
            self._exact, self._evaluations, self._scene.piece_search_steps,
            self._scene.sharp_knots, self._scene.onset_knots, self._scene.color_knots,
            self._sources)
        custom = _core.shader_custom_declarations(
            volume.GetShaderProperty().GetFragmentCustomUniforms().GetDeclarations())
        installed = (id(volume), declarations, custom)
        if self._installed == installed:
            return  # unchanged: no rebuild
        if self._installed and self._installed[0] != id(volume):
            self._installed = None
        shader = volume.GetShaderProperty()
        # Applied before VTK's substitutions.
        for vertex, tag, text in _core.shader_replacements(declarations, custom,
                                                           self._sources["proxy"]):
            if vertex:
                shader.AddVertexShaderReplacement(tag, True, text, False)
            else:
                shader.AddFragmentShaderReplacement(tag, True, text, False)
        self._installed = installed

    def _set_uniforms(self, volume):
        uniforms = volume.GetShaderProperty().GetFragmentCustomUniforms()
        for name, integer, values in self._uniforms(volume):
            if len(values) == 1:
                if integer:
                    uniforms.SetUniformi(name, int(values[0]))
                else:
                    uniforms.SetUniformf(name, values[0])
            elif len(values) in (2, 3):
                getattr(uniforms, "SetUniform%df" % len(values))(name, values)
            else:
                uniforms.SetUniform1fv(name, len(values), values)

    def _render_start(self):
        volume = self._volume.Get() if self._volume else None
        if volume is None or volume.GetMapper() is not self:
            _message("Error", self, "Call adaptivevolume.attach(volume) once the volume has "
                     "this mapper: VTK does not tell a mapper which volume it draws.")
            return
        image = self.GetInput()
        if image is None:
            _message("Error", self, _core.NO_INPUT_MESSAGE)
            return
        traits = self._scene_traits(volume, image)
        reason = _core.shader_fallback_reason(**traits)
        if reason:
            self._render_stock(volume, reason)
            return
        invalid = _core.validate(self._settings)
        if invalid:
            _message("Error", self, invalid + " (the last valid ones are used)")
        else:
            self._valid = dict(self._settings)
        clamped = _core.shader_tolerance_warning(self._valid["Tolerance"])
        if clamped and clamped != self._tolerance_warning:
            _message("Warning", self, clamped)
        self._tolerance_warning = clamped
        window = self._window(volume)
        # Where the model cannot read the input or property, it says why; the stock ray caster
        # draws what VTK makes of it.
        try:
            self._update_scene(volume, image, window)
            traits["piece_count"] = self._scene.piece_count
        except ValueError as error:
            _message("Error", self, str(error))
            traits["unreadable"] = True
        reason = _core.shader_fallback_reason(**traits)
        if reason:
            self._render_stock(volume, reason)
            return
        imprecise = _core.shader_precision_warning(self._cache.scene, self._cache.range)
        if imprecise and imprecise != self._precision_warning:
            _message("Warning", self, imprecise)
        self._precision_warning = imprecise
        self._fallback = ""
        # One table sample distance for every step (a voxel): tau undoes its correction.
        self.SetSampleDistance(self._scene.voxel_size)
        self._blocks.Activate()
        self._transfer.Activate()
        self._textures_active = True
        self._set_uniforms(volume)
        self._install_shader(volume)

    def _render_end(self):
        if self._textures_active:
            self._transfer.Deactivate()
            self._blocks.Deactivate()
            self._textures_active = False


def _on_render_start(mapper, event):
    mapper._render_start()


def _on_render_end(mapper, event):
    mapper._render_end()


def _settings_accessors(name, kind, low=None, high=None):
    def get(self):
        return self._settings[name]

    def set(self, value):
        value = kind(value)
        if low is not None:
            value = max(low, min(high, value))
        self._settings[name] = value

    get.__name__, set.__name__ = "Get" + name, "Set" + name
    return get, set


for _name, _kind in _UNIFORM_SETTINGS.items():
    _get, _set = _settings_accessors(_name, int if _kind == "count" else float)
    setattr(vtkAdaptiveVolumeMapper, "Get" + _name, _get)
    setattr(vtkAdaptiveVolumeMapper, "Set" + _name, _set)
for _name, (_low, _high) in _ENUMS.items():
    _get, _set = _settings_accessors(_name, int, _low, _high)
    setattr(vtkAdaptiveVolumeMapper, "Get" + _name, _get)
    setattr(vtkAdaptiveVolumeMapper, "Set" + _name, _set)
