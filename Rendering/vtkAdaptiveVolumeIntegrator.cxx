// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAdaptiveVolumeIntegrator.h"

#include "avrImage.h"
#include "avrIntegrator.h"
#include "vtkAdaptiveVolumeModel.h"
#include "vtkAdaptiveVolumeSettings.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iterator>
#include <limits>

vtkStandardNewMacro(vtkAdaptiveVolumeIntegrator);

// The class's constants are the core's enumerations.
static_assert(static_cast<int>(avr::Method::Riemann) == vtkAdaptiveVolumeIntegrator::RIEMANN &&
    static_cast<int>(avr::Method::Coupled) == vtkAdaptiveVolumeIntegrator::COUPLED &&
    static_cast<int>(avr::Method::Decoupled) == vtkAdaptiveVolumeIntegrator::DECOUPLED &&
    static_cast<int>(avr::Method::Reference) == vtkAdaptiveVolumeIntegrator::REFERENCE,
  "integration methods");
static_assert(static_cast<int>(avr::ErrorControl::Budget) == vtkAdaptiveVolumeIntegrator::BUDGET &&
    static_cast<int>(avr::ErrorControl::Paper) == vtkAdaptiveVolumeIntegrator::PAPER,
  "error controls");
static_assert(
  static_cast<int>(avr::RiemannPlacement::Midpoint) == vtkAdaptiveVolumeIntegrator::MIDPOINT &&
    static_cast<int>(avr::RiemannPlacement::Stock) == vtkAdaptiveVolumeIntegrator::STOCK,
  "Riemann placements");
vtkCxxSetObjectMacro(vtkAdaptiveVolumeIntegrator, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(vtkAdaptiveVolumeIntegrator, Camera, vtkCamera);

namespace
{
// Rows integrated between progress reports and abort checks.
constexpr int ProgressChunks = 20;

// The settings in world lengths, the reference's tolerance too.
avr::Settings MakeSettings(vtkAdaptiveVolumeIntegrator* self, double voxel)
{
  return avrvtk::ReadSettings<true>(self, voxel);
}
} // namespace

struct vtkAdaptiveVolumeIntegrator::vtkInternals
{
  vtkAdaptiveVolumeModel Model;
};

//------------------------------------------------------------------------------
vtkAdaptiveVolumeIntegrator::vtkAdaptiveVolumeIntegrator()
  : Internals(new vtkInternals)
{
  avrvtk::SetDefaults<true>(this);
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkAdaptiveVolumeIntegrator::~vtkAdaptiveVolumeIntegrator()
{
  this->SetVolumeProperty(nullptr);
  this->SetCamera(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumeIntegrator::GetIntegrationMethodAsString()
{
  return avr::ValueName(static_cast<avr::Method>(this->IntegrationMethod));
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumeIntegrator::GetErrorControlAsString()
{
  return avr::ValueName(static_cast<avr::ErrorControl>(this->ErrorControl));
}

//------------------------------------------------------------------------------
vtkMTimeType vtkAdaptiveVolumeIntegrator::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->VolumeProperty)
  {
    t = std::max(t, this->VolumeProperty->GetMTime());
  }
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeIntegrator::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  // Optional for the pipeline, so that a missing input gets this class's own message.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeIntegrator::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int w = std::max(this->OutputSize[0], 0), h = std::max(this->OutputSize[1], 0);
  int extent[6] = { 0, w - 1, 0, h - 1, 0, (w > 0 && h > 0) ? 0 : -1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  double spacing[3] = { 1.0, 1.0, 1.0 };
  double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeIntegrator::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Rays may cross the whole volume, whatever part of the image is asked for.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!inInfo)
  {
    return 1; // no input: RequestData says so
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkAdaptiveVolumeIntegrator::PrepareScene(vtkImageData* input)
{
  if (!input)
  {
    vtkErrorMacro(<< avr::NoInputMessage);
    return false;
  }
  if (!this->VolumeProperty)
  {
    vtkErrorMacro(<< "No volume property: call SetVolumeProperty().");
    return false;
  }
  const std::string settingsError = avr::Validate(MakeSettings(this, 1.0));
  if (!settingsError.empty())
  {
    vtkErrorMacro(<< settingsError);
    return false;
  }

  const bool nearest = this->VolumeProperty->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  return this->Internals->Model.UpdateField(
           input, input->GetPointData()->GetScalars(), nearest, this->WholeBounds, this) &&
    this->Internals->Model.UpdateTransfer(this->VolumeProperty, this);
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeIntegrator::IntegrateRay(
  const double origin[3], const double direction[3], double rgba[4])
{
  std::fill(rgba, rgba + 4, 0.0);
  this->LastEvaluations = 0;
  this->LastTruncatedRays = 0;
  if (vtkAlgorithm* producer = this->GetInputAlgorithm())
  {
    producer->Update();
  }
  if (!this->PrepareScene(vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0))))
  {
    return -1;
  }
  const glm::dvec3 o(origin[0], origin[1], origin[2]);
  const glm::dvec3 d(direction[0], direction[1], direction[2]);
  const double length = glm::length(d);
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(glm::length(o)))
  {
    vtkErrorMacro(<< "IntegrateRay needs a finite origin and a non-zero, finite direction.");
    return -1;
  }
  const avr::Volume& field = this->Internals->Model.GetField();
  avr::Ray ray;
  if (!avr::MakeRay(field, o, d, ray))
  {
    return 0;
  }
  const avr::Settings settings = MakeSettings(this, field.GetVoxelSize());
  const avr::RayResult r = avr::IntegrateRay(this->Internals->Model.GetScene(), ray, settings);
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = r.Rgba[c];
  }
  this->LastEvaluations = r.Evaluations;
  this->LastTruncatedRays = r.Truncated ? 1 : 0;
  return r.Evaluations;
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeIntegrator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  this->LastEvaluations = 0;
  this->LastTruncatedRays = 0;
  if (!this->PrepareScene(vtkImageData::GetData(inputVector[0], 0)))
  {
    return 1;
  }
  if (!this->Camera)
  {
    vtkErrorMacro(<< "No camera: call SetCamera() before Update().");
    return 1;
  }
  const int width = std::max(this->OutputSize[0], 1), height = std::max(this->OutputSize[1], 1);

  const vtkAdaptiveVolumeModel& model = this->Internals->Model;
  const avr::Scene scene = model.GetScene();
  const avr::Settings settings = MakeSettings(this, model.GetField().GetVoxelSize());

  // NDC to world, as the renderer's projection of a width x height viewport.
  vtkNew<vtkMatrix4x4> toWorld;
  toWorld->DeepCopy(this->Camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / height, -1.0, 1.0));
  const double determinant = toWorld->Determinant();
  toWorld->Invert();
  avr::ImageRays rays;
  rays.Width = this->OutputSize[0];
  rays.Height = this->OutputSize[1];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      // GLM is column-major; a singular projection has no inverse (CheckRays says so).
      rays.NdcToWorld[c][r] =
        determinant != 0.0 ? toWorld->GetElement(r, c) : std::numeric_limits<double>::quiet_NaN();
    }
  }
  const std::string raysError = avr::CheckRays(rays);
  if (!raysError.empty())
  {
    vtkErrorMacro(<< "Cannot render: " << raysError << ".");
    return 1;
  }

  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  vtkNew<vtkIntArray> evaluations;
  evaluations->SetName("Evaluations");
  evaluations->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  float* color = rgba->GetPointer(0);
  int* count = evaluations->GetPointer(0);

  std::atomic<vtkTypeInt64> totalEvaluations(0), truncated(0);
  const int rowsPerChunk = std::max(1, height / ProgressChunks);
  for (int row0 = 0; row0 < height; row0 += rowsPerChunk)
  {
    const int row1 = std::min(height, row0 + rowsPerChunk);
    vtkSMPTools::For(row0, row1, [&](int begin, int end) {
      for (int j = begin; j < end; ++j)
      {
        const avr::RowCost cost = avr::IntegrateRow(scene, settings, rays, j, color, count);
        totalEvaluations += cost.Evaluations;
        truncated += cost.TruncatedRays;
      }
    });
    this->UpdateProgress(static_cast<double>(row1) / height);
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }
  output->GetPointData()->SetScalars(rgba);
  output->GetPointData()->AddArray(evaluations);
  this->LastEvaluations = totalEvaluations;
  this->LastTruncatedRays = truncated;
  if (this->LastTruncatedRays > 0)
  {
    vtkWarningMacro(<< this->LastTruncatedRays << " rays reached MaxStepsPerRay ("
                    << this->MaxStepsPerRay << ") and were cut short.");
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeIntegrator::GetNumberOfSettings()
{
  return static_cast<int>(std::size(avr::SettingTable));
}

//------------------------------------------------------------------------------
int vtkAdaptiveVolumeIntegrator::GetNumberOfSharedSettings()
{
  return static_cast<int>(std::count_if(std::begin(avr::SettingTable), std::end(avr::SettingTable),
    [](const avr::SettingInfo& s) { return !s.CpuOnly; }));
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumeIntegrator::GetSettingName(int index)
{
  return index >= 0 && index < GetNumberOfSettings() ? avr::SettingTable[index].Name : nullptr;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeIntegrator::GetPaperSteps(int tuning, double steps[3])
{
  const avr::StepTuning& t = tuning == PAPER_GPU_STEPS ? avr::PaperGpuTuning : avr::PaperCpuTuning;
  steps[0] = t.InitialStep;
  steps[1] = t.MinStep;
  steps[2] = t.MaxStep;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  avrvtk::PrintSettings<true>(this, os, indent);
  os << indent << "OutputSize: " << this->OutputSize[0] << " x " << this->OutputSize[1] << "\n";
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "LastEvaluations: " << this->LastEvaluations << "\n";
  os << indent << "LastTruncatedRays: " << this->LastTruncatedRays << "\n";
}
