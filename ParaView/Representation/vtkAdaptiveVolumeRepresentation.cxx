#include "vtkAdaptiveVolumeRepresentation.h"

#include "vtkAdaptiveVolumeMapper.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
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
  vtkNew<vtkCallbackCommand> grab;
  grab->SetClientData(this);
  grab->SetCallback([](vtkObject*, unsigned long, void* self, void* program) {
    static_cast<vtkAdaptiveVolumeRepresentation*>(self)->ShaderProgramHandle =
      static_cast<vtkShaderProgram*>(program)->GetHandle();
  });
  this->VolumeMapper->AddObserver(vtkCommand::UpdateShaderEvent, grab);
}

//------------------------------------------------------------------------------
vtkAdaptiveVolumeRepresentation::~vtkAdaptiveVolumeRepresentation() = default;

// Each setting is the mapper's own: one accessor pair each, forwarded.
#define avrForwardSetting(name, type)                                                          \
  void vtkAdaptiveVolumeRepresentation::Set##name(type value)                                  \
  {                                                                                            \
    AdaptiveMapper(this->VolumeMapper)->Set##name(value);                                      \
  }                                                                                            \
  type vtkAdaptiveVolumeRepresentation::Get##name()                                            \
  {                                                                                            \
    return AdaptiveMapper(this->VolumeMapper)->Get##name();                                    \
  }
avrForwardSetting(IntegrationMethod, int);
avrForwardSetting(ErrorControl, int);
avrForwardSetting(RiemannPlacement, int);
avrForwardSetting(Tolerance, double);
avrForwardSetting(InitialStep, double);
avrForwardSetting(MinStep, double);
avrForwardSetting(MaxStep, double);
avrForwardSetting(RiemannStep, double);
avrForwardSetting(MaxStepsPerRay, int);
#undef avrForwardSetting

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
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
