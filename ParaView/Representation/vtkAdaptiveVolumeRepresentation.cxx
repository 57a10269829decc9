// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAdaptiveVolumeRepresentation.h"

#include "avrIntegrator.h"
#include "vtkAdaptiveVolumeMapper.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkPVRenderView.h"
#include "vtkShaderProgram.h"

#include <algorithm>

vtkStandardNewMacro(vtkAdaptiveVolumeRepresentation);

namespace
{
vtkAdaptiveVolumeMapper* AdaptiveMapper(vtkVolumeMapper* mapper)
{
  return static_cast<vtkAdaptiveVolumeMapper*>(mapper);
}
} // namespace

//------------------------------------------------------------------------------
vtkAdaptiveVolumeRepresentation::vtkAdaptiveVolumeRepresentation()
{
  // The superclass's mapper (a smart pointer) replaced: everything else is ParaView's.
  this->VolumeMapper = vtkSmartPointer<vtkAdaptiveVolumeMapper>::New();
  // After each render of the mapper the program it drew with is the last one bound.
  vtkNew<vtkCallbackCommand> grab;
  grab->SetClientData(this);
  grab->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* representation = static_cast<vtkAdaptiveVolumeRepresentation*>(self);
    vtkPVRenderView* view = vtkPVRenderView::SafeDownCast(representation->GetView());
    vtkOpenGLRenderWindow* window =
      view ? vtkOpenGLRenderWindow::SafeDownCast(view->GetRenderWindow()) : nullptr;
    vtkShaderProgram* program = window ? window->GetShaderCache()->GetLastShaderBound() : nullptr;
    representation->ShaderProgramHandle = program ? program->GetHandle() : 0;
  });
  this->VolumeMapper->AddObserver(vtkCommand::VolumeMapperRenderEndEvent, grab);
  vtkAdaptiveVolumeMapper* mapper = AdaptiveMapper(this->VolumeMapper);
  this->CustomSteps[0] = mapper->GetInitialStep();
  this->CustomSteps[1] = mapper->GetMinStep();
  this->CustomSteps[2] = mapper->GetMaxStep();
}

//------------------------------------------------------------------------------
vtkAdaptiveVolumeRepresentation::~vtkAdaptiveVolumeRepresentation() = default;

// Each setting is the mapper's own: one accessor pair each, forwarded.
#define avrForwardSetting(name, type)                                                              \
  void vtkAdaptiveVolumeRepresentation::Set##name(type value)                                      \
  {                                                                                                \
    AdaptiveMapper(this->VolumeMapper)->Set##name(value);                                          \
  }                                                                                                \
  type vtkAdaptiveVolumeRepresentation::Get##name()                                                \
  {                                                                                                \
    return AdaptiveMapper(this->VolumeMapper)->Get##name();                                        \
  }
avrForwardSetting(IntegrationMethod, int);
avrForwardSetting(ErrorControl, int);
avrForwardSetting(RiemannPlacement, int);
avrForwardSetting(Tolerance, double);
avrForwardSetting(RiemannStep, double);
avrForwardSetting(MaxStepsPerRay, int);
#undef avrForwardSetting

// The steps are kept as set, and reach the mapper through the tuning.
#define avrStepSetting(name, index)                                                                \
  void vtkAdaptiveVolumeRepresentation::Set##name(double value)                                    \
  {                                                                                                \
    this->CustomSteps[index] = value;                                                              \
    this->ApplySteps();                                                                            \
  }                                                                                                \
  double vtkAdaptiveVolumeRepresentation::Get##name()                                              \
  {                                                                                                \
    return AdaptiveMapper(this->VolumeMapper)->Get##name();                                        \
  }
avrStepSetting(InitialStep, 0);
avrStepSetting(MinStep, 1);
avrStepSetting(MaxStep, 2);
#undef avrStepSetting

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeRepresentation::SetStepTuning(int tuning)
{
  if (tuning < CUSTOM_STEPS || tuning > PAPER_GPU_STEPS)
  {
    vtkErrorMacro(<< "StepTuning " << tuning << " is none of CUSTOM_STEPS, PAPER_CPU_STEPS, "
                  << "PAPER_GPU_STEPS.");
    return;
  }
  this->StepTuning = tuning;
  this->ApplySteps();
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeRepresentation::ApplySteps()
{
  const avr::StepTuning custom{ this->CustomSteps[0], this->CustomSteps[1], this->CustomSteps[2] };
  const avr::StepTuning& steps = this->StepTuning == PAPER_CPU_STEPS ? avr::PaperCpuTuning
    : this->StepTuning == PAPER_GPU_STEPS                            ? avr::PaperGpuTuning
                                                                     : custom;
  vtkAdaptiveVolumeMapper* mapper = AdaptiveMapper(this->VolumeMapper);
  mapper->SetInitialStep(steps.InitialStep);
  mapper->SetMinStep(steps.MinStep);
  mapper->SetMaxStep(steps.MaxStep);
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumeRepresentation::GetMapperClassName()
{
  return this->VolumeMapper->GetClassName();
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumeRepresentation::GetFallbackReason()
{
  return AdaptiveMapper(this->VolumeMapper)->GetFallbackReason();
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  // A brick of a larger dataset: the whole extent's box, in this brick's world coordinates.
  double bounds[6] = { 1, -1, 1, -1, 1, -1 };
  vtkImageData* brick = vtkImageData::SafeDownCast(this->Cache);
  if (brick && this->WholeExtent[0] <= this->WholeExtent[1] &&
    this->WholeExtent[2] <= this->WholeExtent[3] && this->WholeExtent[4] <= this->WholeExtent[5])
  {
    int extent[6];
    brick->GetExtent(extent);
    if (!std::equal(extent, extent + 6, this->WholeExtent))
    {
      double origin[3], spacing[3];
      brick->GetOrigin(origin);
      brick->GetSpacing(spacing);
      for (int k = 0; k < 6; ++k)
      {
        bounds[k] = origin[k / 2] + this->WholeExtent[k] * spacing[k / 2];
      }
    }
  }
  AdaptiveMapper(this->VolumeMapper)->SetWholeBounds(bounds);

  vtkPVRenderView* view = vtkPVRenderView::SafeDownCast(this->GetView());
  if (view && view->GetUseFXAA() && !this->WarnedFXAA)
  {
    vtkWarningMacro(<< "The view's FXAA anti-aliasing filters the image after integration, "
                       "by more than the tolerance along edges (0.2 measured): turn it off "
                       "(the view's UseFXAA) to keep the tolerance.");
    this->WarnedFXAA = true;
  }
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepTuning: " << this->StepTuning << "\n";
  os << indent << "CustomSteps: " << this->CustomSteps[0] << ", " << this->CustomSteps[1] << ", "
     << this->CustomSteps[2] << " voxels\n";
  os << indent << "Mapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
