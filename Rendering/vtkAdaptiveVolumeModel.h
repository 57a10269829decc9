// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAdaptiveVolumeModel
 * @brief   the numerical core's model of a VTK volume scene, rebuilt when its inputs change
 *
 * Converts a vtkImageData into an avr::Volume and a vtkVolumeProperty into an
 * avr::TransferFunction, and keeps them until the input or the property is modified. The CPU
 * integrator and the GPU mapper share it, so that both integrate the same field and the same
 * transfer functions. Not wrapped: a private helper of this module.
 */
#ifndef vtkAdaptiveVolumeModel_h
#define vtkAdaptiveVolumeModel_h

#include "avrModel.h"

#include "vtkType.h"

#include <array>

class vtkDataArray;
class vtkImageData;
class vtkObject;
class vtkVolumeProperty;

class vtkAdaptiveVolumeModel
{
public:
  /// Rebuilds the field if \p input, \p scalars (its point array to integrate, as the
  /// caller's mapper selects it; nullptr if none) or \p nearest changed. \p wholeBounds (xmin,
  /// xmax, ..., world coordinates) is the box of the dataset \p input is a brick of, empty (a min
  /// above its max) when it is the whole (avr::Volume::SetWholeBounds). False, with an error
  /// reported through \p reporter, if the input cannot be integrated.
  bool UpdateField(vtkImageData* input, vtkDataArray* scalars, bool nearest,
    const double wholeBounds[6], vtkObject* reporter);

  /// Rebuilds the transfer functions if \p property changed (component 0 is used).
  bool UpdateTransfer(vtkVolumeProperty* property, vtkObject* reporter);

  const avr::Volume& GetField() const { return this->Field; }
  const avr::TransferFunction& GetTransfer() const { return this->Transfer; }
  avr::Scene GetScene() const { return avr::Scene{ &this->Field, &this->Transfer, &this->Index }; }

  /// Range of the input scalars (finite values only), as VTK's tables span it.
  const double* GetScalarRange() const { return this->ScalarRange; }

  /// Incremented on each rebuild, so that users of the model know when to refresh copies.
  int GetFieldVersion() const { return this->FieldVersion; }
  int GetTransferVersion() const { return this->TransferVersion; }

private:
  void UpdateIndex(); // once both the field and the transfer functions are valid

  avr::Volume Field;
  avr::TransferFunction Transfer;
  avr::SceneIndex Index; // of Field and Transfer, rebuilt with either
  double ScalarRange[2] = { 0.0, 0.0 };
  vtkImageData* FieldSource = nullptr; // identity of the cached input (not owned)
  vtkDataArray* FieldArray = nullptr;  // and of its array (not owned)
  vtkMTimeType FieldTime = 0;
  bool FieldNearest = false;
  std::array<double, 6> FieldWholeBounds{};
  bool FieldValid = false;
  int FieldVersion = 0;
  vtkVolumeProperty* TransferSource = nullptr; // identity of the cached property (not owned)
  vtkMTimeType TransferTime = 0;
  bool TransferValid = false;
  int TransferVersion = 0;
};

#endif
