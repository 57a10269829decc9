// The integration settings that vtkAdaptiveVolumeIntegrator and vtkAdaptiveVolumeMapper share,
// read and written through their equally named accessors: one set of defaults (the core's),
// one conversion to the core's world lengths, one way to print them. Not wrapped: a private
// header of this module.
#ifndef vtkAdaptiveVolumeSettings_h
#define vtkAdaptiveVolumeSettings_h

#include "avrIntegrator.h"

#include "vtkIndent.h"

#include <ostream>

namespace avrvtk
{
/// Whether (xmin, xmax, ymin, ymax, zmin, zmax) is a box: WholeBounds' "empty" is a min above
/// its max.
inline bool IsBox(const double b[6])
{
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}

/// The core's defaults (lengths in voxel units, which the core's defaults are).
template <class T>
void SetDefaults(T* self)
{
  const avr::Settings defaults;
  self->SetIntegrationMethod(static_cast<int>(defaults.IntegrationMethod));
  self->SetErrorControl(static_cast<int>(defaults.Control));
  self->SetRiemannPlacement(static_cast<int>(defaults.Placement));
  self->SetTolerance(defaults.Tolerance);
  self->SetInitialStep(defaults.InitialStep);
  self->SetMinStep(defaults.MinStep);
  self->SetMaxStep(defaults.MaxStep);
  self->SetRiemannStep(defaults.RiemannStep);
  self->SetMaxStepsPerRay(defaults.MaxStepsPerRay);
}

/// The settings in world lengths: voxel units times \p voxel, the smallest spacing.
template <class T>
avr::Settings ReadSettings(T* self, double voxel)
{
  avr::Settings s;
  s.IntegrationMethod = static_cast<avr::Method>(self->GetIntegrationMethod());
  s.Control = static_cast<avr::ErrorControl>(self->GetErrorControl());
  s.Placement = static_cast<avr::RiemannPlacement>(self->GetRiemannPlacement());
  s.Tolerance = self->GetTolerance();
  s.InitialStep = self->GetInitialStep();
  s.MinStep = self->GetMinStep();
  s.MaxStep = self->GetMaxStep();
  s.RiemannStep = self->GetRiemannStep();
  s.MaxStepsPerRay = self->GetMaxStepsPerRay();
  return avr::InWorldLengths(s, voxel);
}

template <class T>
void PrintSettings(T* self, std::ostream& os, vtkIndent indent)
{
  const avr::Settings s = ReadSettings(self, 1.0);
  os << indent << "IntegrationMethod: " << avr::MethodName(s.IntegrationMethod) << "\n";
  os << indent << "ErrorControl: " << avr::ErrorControlName(s.Control) << "\n";
  os << indent << "RiemannPlacement: " << avr::PlacementName(s.Placement) << "\n";
  os << indent << "Tolerance: " << s.Tolerance << "\n";
  os << indent << "InitialStep: " << s.InitialStep << " voxels\n";
  os << indent << "MinStep: " << s.MinStep << " voxels\n";
  os << indent << "MaxStep: " << s.MaxStep << " voxels\n";
  os << indent << "RiemannStep: " << s.RiemannStep << " voxels\n";
  os << indent << "MaxStepsPerRay: " << s.MaxStepsPerRay << "\n";
  const double* b = self->GetWholeBounds();
  os << indent << "WholeBounds: ";
  if (IsBox(b))
  {
    os << "(" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << ", " << b[4] << ", "
       << b[5] << ")\n";
  }
  else
  {
    os << "(the input's)\n";
  }
}
} // namespace avrvtk

#endif
