// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAdaptiveVolumePresets
 * @brief   named transfer-function presets for the tests, examples and benchmarks
 *
 * Each preset defines an opacity and a colour function over the normalised scalar range
 * [0, 1]; Apply() maps that range onto [rangeMin, rangeMax] of the data (e.g. [0, 255] for
 * 8-bit data) and sets both functions, RGB interpolation and the unit distance on a
 * vtkVolumeProperty. The presets are also the project's hard cases: a smooth ramp, a spike
 * narrower than the smallest step, an opaque band, mostly empty space.
 */
#ifndef vtkAdaptiveVolumePresets_h
#define vtkAdaptiveVolumePresets_h

#include "AdaptiveVolumeDataModule.h" // for export macro
#include "vtkObject.h"

class vtkVolumeProperty;

class ADAPTIVEVOLUMEDATA_EXPORT vtkAdaptiveVolumePresets : public vtkObject
{
public:
  static vtkAdaptiveVolumePresets* New();
  vtkTypeMacro(vtkAdaptiveVolumePresets, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  static int GetNumberOfPresets();
  static const char* GetPresetName(int index);
  static const char* GetPresetDescription(int index);

  /**
   * Sets the named preset on \p property over the data range [rangeMin, rangeMax]. Returns
   * false, with an error, for an unknown name or a missing property.
   */
  static bool Apply(
    const char* name, vtkVolumeProperty* property, double rangeMin = 0.0, double rangeMax = 1.0);

protected:
  vtkAdaptiveVolumePresets() = default;
  ~vtkAdaptiveVolumePresets() override = default;

private:
  vtkAdaptiveVolumePresets(const vtkAdaptiveVolumePresets&) = delete;
  void operator=(const vtkAdaptiveVolumePresets&) = delete;
};

#endif
