// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAdaptiveVolumeMapper.h"

#include "avrConstants.h"
#include "avrIntegrator.h"
#include "avrShaderInputs.h"
#include "vtkAdaptiveVolumeModel.h"
#include "vtkAdaptiveVolumeSettings.h"

// The GLSL, encoded at build time from Rendering/Shaders and avrConstants.h.
#include "avrBudgetFS.h"
#include "avrConstantsFS.h"
#include "avrModelFS.h"
#include "avrPaperFS.h"
#include "avrProxyFS.h"
#include "avrRayCastFS.h"
#include "avrRiemannFS.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLUniforms.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkUniforms.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

vtkStandardNewMacro(vtkAdaptiveVolumeMapper);

struct vtkAdaptiveVolumeMapper::vtkInternals
{
  vtkAdaptiveVolumeModel Model;
  vtkNew<vtkTextureObject> Blocks;   // RGBA32F 3D: Tables.Blocks
  vtkNew<vtkTextureObject> Transfer; // RGBA32F 2D: Tables.Transfer
  int TablesFieldVersion = -1;
  int TablesTransferVersion = -1;
  avr::ShaderTables Tables;
  avr::ShaderView View; // this frame's camera

  vtkWeakPointer<vtkVolume> ShaderVolume; // the volume our GLSL is installed on
  std::string ShaderDefines;              // the switches of what is installed there
  std::string CustomDeclarations;         // and the other custom uniforms declared there
  std::string ToleranceWarning;           // the last one given (once per tolerance)
  std::string PrecisionWarning;           // likewise, once per input
  vtkSmartPointer<vtkImageData> Slab;     // a single-slice input made two points thick
  vtkImageData* SlabSource = nullptr;     // identity of the input it copies (not owned)
  vtkTimeStamp SlabTime;
  vtkImageData* Integrated = nullptr;    // what this frame integrates: the input or its slab
  vtkSmartPointer<vtkImageData> Shifted; // its scalars shifted to unsigned texels
  vtkImageData* ShiftedSource = nullptr; // identity of what it copies (not owned)
  vtkTimeStamp ShiftedTime;
};

//------------------------------------------------------------------------------
vtkAdaptiveVolumeMapper::vtkAdaptiveVolumeMapper()
  : Internals(new vtkInternals)
{
  avrvtk::SetDefaults<false>(this);
  // The mapper's sample distance only sets the opacity table's correction, which tau undoes:
  // it must not follow the interaction or the spacing on its own.
  this->AutoAdjustSampleDistances = 0;
  this->LockSampleDistanceToInputSpacing = 0;
}

//------------------------------------------------------------------------------
vtkAdaptiveVolumeMapper::~vtkAdaptiveVolumeMapper()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeMapper::GetMaxPieces()
{
  return avr::ShaderMaxPieces;
}

//------------------------------------------------------------------------------
double vtkAdaptiveVolumeMapper::GetMinTolerance()
{
  return avr::ShaderMinTolerance;
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumeMapper::GetIntegrationMethodAsString()
{
  return avr::ValueName(static_cast<avr::Method>(this->IntegrationMethod));
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumeMapper::GetErrorControlAsString()
{
  return avr::ValueName(static_cast<avr::ErrorControl>(this->ErrorControl));
}

//------------------------------------------------------------------------------
vtkDataArray* vtkAdaptiveVolumeMapper::SelectedScalars(vtkImageData* image, bool* cells)
{
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    image, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (cells)
  {
    *cells = cellFlag != 0;
  }
  return scalars;
}

//------------------------------------------------------------------------------
avr::ShaderSceneTraits vtkAdaptiveVolumeMapper::SceneTraits(vtkVolume* vol)
{
  avr::ShaderSceneTraits traits;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  traits.ImageData = input != nullptr;
  if (!input)
  {
    return traits;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  bool cells = false;
  vtkDataArray* scalars = this->SelectedScalars(input, &cells);
  traits.CompositeBlend = this->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND;
  traits.OneComponentPoints = scalars && !cells && scalars->GetNumberOfComponents() == 1;
  traits.Shade = property->GetShade(0) != 0;
  traits.TransferFunction2D = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  traits.GradientOpacity = property->HasGradientOpacity(0);
  traits.Cropping = this->GetCropping() != 0;
  traits.Mask = this->GetMaskInput() != nullptr;
  vtkMatrix3x3* direction = input->GetDirectionMatrix();
  traits.Oriented = direction && !direction->IsIdentity();
  return traits;
}

//------------------------------------------------------------------------------
bool vtkAdaptiveVolumeMapper::UpdateSceneTextures(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  vtkVolumeProperty* property = vol->GetProperty();
  const bool nearest = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  if (!in.Model.UpdateField(
        in.Integrated, this->SelectedScalars(in.Integrated), nearest, this->WholeBounds, this) ||
    !in.Model.UpdateTransfer(property, this))
  {
    return false;
  }
  if (in.TablesFieldVersion == in.Model.GetFieldVersion() &&
    in.TablesTransferVersion == in.Model.GetTransferVersion() && in.Blocks->GetHandle() != 0)
  {
    return true;
  }
  in.Tables = avr::MakeShaderTables(in.Model.GetScene(), in.Model.GetScalarRange(),
    property->GetScalarOpacityUnitDistance(0),
    avr::ShaderTexelsShifted(in.Model.GetField().GetScalarType(), in.Model.GetScalarRange()));
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  for (vtkTextureObject* texture : { in.Blocks.Get(), in.Transfer.Get() })
  {
    texture->SetContext(window);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    texture->SetWrapR(vtkTextureObject::ClampToEdge);
  }
  const glm::ivec3& blocks = in.Tables.BlockCount;
  const int width = avr::ShaderBlockTexels * blocks.x;
  if (!in.Blocks->Create3DFromRaw(width, blocks.y, blocks.z, 4, VTK_FLOAT, in.Tables.Blocks.data()))
  {
    vtkErrorMacro(<< "Could not create the " << width << " x " << blocks.y << " x " << blocks.z
                  << " min-max block texture.");
    return false;
  }
  const int rows = in.Tables.TransferRows;
  if (!in.Transfer->Create2DFromRaw(
        avr::ShaderPieceTexels, rows, 4, VTK_FLOAT, in.Tables.Transfer.data()))
  {
    vtkErrorMacro(<< "Could not create the " << avr::ShaderPieceTexels << " x " << rows
                  << " transfer-function texture.");
    return false;
  }
  in.TablesFieldVersion = in.Model.GetFieldVersion();
  in.TablesTransferVersion = in.Model.GetTransferVersion();
  return true;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::InstallShader(vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  // The switches that choose the GLSL: the code is composed only when they change.
  avr::ShaderSwitches switches;
  switches.IntegrationMethod = static_cast<avr::Method>(this->IntegrationMethod);
  switches.Control = static_cast<avr::ErrorControl>(this->ErrorControl);
  switches.Placement = static_cast<avr::RiemannPlacement>(this->RiemannPlacement);
  switches.Nearest = vol->GetProperty()->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  switches.ExactInterpolation = this->ExactInterpolation;
  switches.EvaluationOutput = this->EvaluationOutput;
  switches.WholeBounds = in.Model.GetField().HasWholeBounds();
  switches.PieceSearchSteps = in.Tables.PieceSearchSteps;
  switches.SharpKnots = in.Tables.SharpKnots > 0;
  switches.OnsetKnots = in.Tables.OnsetKnots > 0;
  switches.ColorKnots = in.Tables.ColorKnots > 0;
  const std::string defines = avr::ShaderDefines(switches);
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  vtkOpenGLUniforms* uniforms =
    vtkOpenGLUniforms::SafeDownCast(shaderProperty->GetFragmentCustomUniforms());
  const std::string custom =
    avr::ShaderCustomDeclarations(uniforms ? uniforms->GetDeclarations() : std::string());
  if (in.ShaderVolume == vol && in.ShaderDefines == defines && in.CustomDeclarations == custom)
  {
    return; // unchanged: no rebuild
  }
  const std::string declarations = avr::ShaderDeclarations(
    switches, { avrConstantsFS, avrModelFS, avrRiemannFS, avrPaperFS, avrBudgetFS, avrRayCastFS });
  if (in.ShaderVolume && in.ShaderVolume != vol)
  {
    this->RemoveShader(in.ShaderVolume);
  }
  // Applied before VTK's substitutions.
  for (const avr::ShaderReplacement& r : avr::ShaderReplacements(declarations, custom, avrProxyFS))
  {
    if (r.Vertex)
    {
      shaderProperty->AddVertexShaderReplacement(r.Tag, true, r.Text, false);
    }
    else
    {
      shaderProperty->AddFragmentShaderReplacement(r.Tag, true, r.Text, false);
    }
  }
  in.ShaderVolume = vol;
  in.ShaderDefines = defines;
  in.CustomDeclarations = custom;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::RemoveShader(vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  if (vol && in.ShaderVolume == vol)
  {
    vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
    for (const avr::ShaderReplacement& r : avr::ShaderReplacements("", "", ""))
    {
      if (r.Vertex)
      {
        shaderProperty->ClearVertexShaderReplacement(r.Tag, true);
      }
      else
      {
        shaderProperty->ClearFragmentShaderReplacement(r.Tag, true);
      }
    }
    vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
    for (int i = uniforms->GetNumberOfUniforms() - 1; i >= 0; --i)
    {
      const std::string name = uniforms->GetNthUniformName(i);
      if (avr::IsShaderUniform(name))
      {
        uniforms->RemoveUniform(name.c_str());
      }
    }
    in.ShaderVolume = nullptr;
    in.ShaderDefines.clear();
    in.CustomDeclarations.clear();
  }
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::RenderStock(
  vtkRenderer* ren, vtkVolume* vol, const std::string& reason)
{
  if (reason != this->FallbackReason)
  {
    vtkWarningMacro(<< avr::ShaderFallbackWarning(reason));
  }
  this->FallbackReason = reason;
  this->RemoveShader(vol);
  // The stock step is RiemannStep voxels (other data sets keep the superclass's distance).
  if (vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput()))
  {
    double spacing[3];
    image->GetSpacing(spacing);
    this->SetSampleDistance(static_cast<float>(
      this->RiemannStep * std::min(spacing[0], std::min(spacing[1], spacing[2]))));
  }
  this->Superclass::GPURender(ren, vol);
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  if (!this->GetInput())
  {
    vtkErrorMacro(<< avr::NoInputMessage);
    return;
  }
  // VTK's ray caster draws no box for an axis with one point: such an input is drawn as the
  // slab one spacing thick that the model makes of it, through a copy with two equal points
  // half a spacing either side. The superclass renders what TransformedInputs holds.
  vtkDataSet* original = this->TransformedInputs[0];
  vtkImageData* slab = this->SlabOf(vtkImageData::SafeDownCast(this->GetInput()));
  if (slab)
  {
    this->TransformedInputs[0] = slab;
  }
  // The model reads the user's input (its modified time is the data's, unlike the copy the
  // superclass makes on every frame), or the slab.
  in.Integrated = slab ? slab : vtkImageData::SafeDownCast(this->GetInput());
  this->RenderInput(ren, vol);
  this->TransformedInputs[0] = original;
}

//------------------------------------------------------------------------------
vtkImageData* vtkAdaptiveVolumeMapper::SlabOf(vtkImageData* image)
{
  vtkInternals& in = *this->Internals;
  int dims[3];
  if (!image || (image->GetDimensions(dims), dims[0] > 1 && dims[1] > 1 && dims[2] > 1))
  {
    return nullptr;
  }
  if (in.Slab && in.SlabTime > image->GetMTime() && in.SlabSource == image)
  {
    return in.Slab;
  }
  bool cells = false;
  vtkDataArray* from = this->SelectedScalars(image, &cells);
  if (!from || cells)
  {
    return nullptr; // the fallback check reports it
  }
  int slabDims[3];
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  int extent[6];
  image->GetExtent(extent);
  for (int k = 0; k < 3; ++k)
  {
    origin[k] += extent[2 * k] * spacing[k] - (dims[k] == 1 ? 0.5 * spacing[k] : 0.0);
    slabDims[k] = std::max(dims[k], 2);
  }
  in.Slab = vtkSmartPointer<vtkImageData>::New();
  in.Slab->SetDimensions(slabDims);
  in.Slab->SetOrigin(origin);
  in.Slab->SetSpacing(spacing);
  vtkSmartPointer<vtkDataArray> to = vtkSmartPointer<vtkDataArray>::Take(from->NewInstance());
  to->SetName(from->GetName());
  to->SetNumberOfComponents(from->GetNumberOfComponents());
  to->SetNumberOfTuples(static_cast<vtkIdType>(slabDims[0]) * slabDims[1] * slabDims[2]);
  for (int z = 0; z < slabDims[2]; ++z)
  {
    for (int y = 0; y < slabDims[1]; ++y)
    {
      for (int x = 0; x < slabDims[0]; ++x)
      {
        const int i = std::min(x, dims[0] - 1), j = std::min(y, dims[1] - 1),
                  k = std::min(z, dims[2] - 1);
        to->SetTuple((static_cast<vtkIdType>(z) * slabDims[1] + y) * slabDims[0] + x,
          (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i, from);
      }
    }
  }
  in.Slab->GetPointData()->SetScalars(to);
  in.SlabSource = image;
  in.SlabTime.Modified();
  return in.Slab;
}

//------------------------------------------------------------------------------
vtkImageData* vtkAdaptiveVolumeMapper::ShiftedOf(vtkImageData* image)
{
  vtkInternals& in = *this->Internals;
  if (in.Shifted && in.ShiftedTime > image->GetMTime() && in.ShiftedSource == image)
  {
    return in.Shifted;
  }
  vtkDataArray* from = this->SelectedScalars(image, nullptr);
  const bool bytes = from->GetDataType() == VTK_SIGNED_CHAR;
  vtkSmartPointer<vtkDataArray> to = vtkSmartPointer<vtkDataArray>::Take(bytes
      ? static_cast<vtkDataArray*>(vtkUnsignedCharArray::New())
      : static_cast<vtkDataArray*>(vtkUnsignedShortArray::New()));
  const double shift = avr::ShaderTexelShift(in.Model.GetField().GetScalarType());
  to->SetName(from->GetName());
  to->SetNumberOfTuples(from->GetNumberOfTuples());
  for (vtkIdType i = 0; i < from->GetNumberOfTuples(); ++i)
  {
    to->SetTuple1(i, from->GetTuple1(i) + shift);
  }
  in.Shifted = vtkSmartPointer<vtkImageData>::New();
  in.Shifted->CopyStructure(image);
  in.Shifted->GetPointData()->SetScalars(to);
  in.ShiftedSource = image;
  in.ShiftedTime.Modified();
  return in.Shifted;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::RenderInput(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  avr::ShaderSceneTraits traits = this->SceneTraits(vol);
  std::string reason = avr::ShaderFallbackReason(traits);
  if (!reason.empty())
  {
    this->RenderStock(ren, vol, reason);
    return;
  }

  const std::string invalid = avr::Validate(avrvtk::ReadSettings<false>(this, 1.0));
  if (!invalid.empty())
  {
    vtkErrorMacro(<< invalid);
    return;
  }
  const std::string clamped = avr::ShaderToleranceWarning(this->Tolerance);
  if (!clamped.empty() && clamped != in.ToleranceWarning)
  {
    vtkWarningMacro(<< clamped);
  }
  in.ToleranceWarning = clamped;
  // Where the model cannot read the input or property, it has said why; the stock ray caster
  // draws what VTK makes of it, as the Python variant (which cannot stop VTK's own render) does.
  traits.Unreadable = !this->UpdateSceneTextures(ren, vol);
  traits.PieceCount = traits.Unreadable ? 0 : in.Tables.PieceCount;
  reason = avr::ShaderFallbackReason(traits);
  if (!reason.empty())
  {
    this->RenderStock(ren, vol, reason);
    return;
  }
  const std::string imprecise = avr::ShaderPrecisionWarning(
    in.Model.GetField(), in.Model.GetScalarRange(), in.Tables.TexelsShifted);
  if (!imprecise.empty() && imprecise != in.PrecisionWarning)
  {
    vtkWarningMacro(<< imprecise);
  }
  in.PrecisionWarning = imprecise;
  this->FallbackReason.clear();

  // One table sample distance for every step (a voxel): tau undoes its correction.
  this->SetSampleDistance(static_cast<float>(in.Tables.VoxelSize));
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* worldToDevice =
    camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1.0, 1.0);
  glm::dmat4 dataToWorld, projection;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      dataToWorld[c][r] = vol->GetMatrix()->GetElement(r, c); // GLM is column-major
      projection[c][r] = worldToDevice->GetElement(r, c);
    }
  }
  in.View =
    avr::ViewInData(glm::make_vec3(camera->GetPosition()), glm::make_vec3(camera->GetFocalPoint()),
      camera->GetClippingRange()[0], camera->GetClippingRange()[1], projection, dataToWorld);
  in.Blocks->Activate();
  in.Transfer->Activate();
  this->SetUniforms(vol);
  this->InstallShader(vol);
  // VTK uploads what TransformedInputs holds: the scalars shifted where GL's signed texels
  // cannot hold them (the model reads the unshifted ones).
  vtkDataSet* uploaded = this->TransformedInputs[0];
  if (in.Tables.TexelsShifted)
  {
    this->TransformedInputs[0] = this->ShiftedOf(in.Integrated);
  }
  else
  {
    in.Shifted = nullptr; // not held for an input that no longer needs it
  }
  this->Superclass::GPURender(ren, vol);
  this->TransformedInputs[0] = uploaded;
  in.Transfer->Deactivate();
  in.Blocks->Deactivate();
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::SetUniforms(vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  vtkUniforms* uniforms = vol->GetShaderProperty()->GetFragmentCustomUniforms();
  for (const avr::ShaderUniform& u :
    avr::ShaderUniforms(avrvtk::ReadSettings<false>(this, in.Tables.VoxelSize), in.Tables, in.View,
      in.Blocks->GetTextureUnit(), in.Transfer->GetTextureUnit()))
  {
    const float* v = u.Values.data();
    switch (u.Values.size())
    {
      case 1:
        u.Integer ? uniforms->SetUniformi(u.Name.c_str(), static_cast<int>(v[0]))
                  : uniforms->SetUniformf(u.Name.c_str(), v[0]);
        break;
      case 2:
        uniforms->SetUniform2f(u.Name.c_str(), v);
        break;
      case 3:
        uniforms->SetUniform3f(u.Name.c_str(), v);
        break;
      default:
        uniforms->SetUniform1fv(u.Name.c_str(), static_cast<int>(u.Values.size()), v);
    }
  }
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  // Only textures that were made: releasing one makes the window current, which a window
  // being destroyed (ParaView's views at exit) may no longer be.
  for (vtkTextureObject* texture :
    { this->Internals->Blocks.Get(), this->Internals->Transfer.Get() })
  {
    if (texture->GetHandle() != 0)
    {
      texture->ReleaseGraphicsResources(window);
    }
  }
  this->Internals->TablesFieldVersion = -1;
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  avrvtk::PrintSettings<false>(this, os, indent);
  os << indent << "ExactInterpolation: " << (this->ExactInterpolation ? "On" : "Off") << "\n";
  os << indent << "EvaluationOutput: " << (this->EvaluationOutput ? "On" : "Off") << "\n";
  os << indent << "FallbackReason: "
     << (this->FallbackReason.empty() ? "(none)" : this->FallbackReason.c_str()) << "\n";
}
