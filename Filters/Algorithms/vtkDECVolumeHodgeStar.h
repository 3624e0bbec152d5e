// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeHodgeStar
 * @brief   diagonal Hodge star on a grid of tetrahedra: primal k-form to dual (3-k)-form, or back
 *
 * The stars are diagonal, built from the dual complex of the chosen DualType
 * (docs/conventions.md, "Volumes"):
 *
 *     *0 = |dual cell of v|                  (point data           -> point data, dual 3-form)
 *     *1 = |dual face of e| / |e|            (field data, E tuples -> the same, dual 2-form)
 *     *2 = |dual edge of f| / |f|            (field data, F tuples -> the same, dual 1-form)
 *     *3 = 1 / |tetrahedron|                 (cell data            -> cell data, dual 0-form)
 *
 * A dual form is stored on the primal element it is dual to, so the output lives where the
 * input lives. With Inverse the input is read as a dual (3-k)-form and divided by the same
 * diagonal, giving the primal k-form back (*^-1 * = identity). Barycentric stars are positive.
 * Circumcentric ones are signed: *1 is minus the off-diagonal of the P1 finite-element
 * stiffness (negative on edges where the dual face turns inside out) and may be zero; where a
 * star is zero the inverse is not defined, the filter writes 0 and warns with the count and
 * the first such element. *3 does not depend on the dual.
 *
 * DualType (vtkDECVolumeDualAlgorithm): CIRCUMCENTRIC (default) or BARYCENTRIC. INCENTRIC is
 * accepted for symmetry with vtkDECHodgeStar but is defined on surfaces only: running with
 * it is an error.
 *
 * The grid needs a metric: a zero-volume tetrahedron is an error (vtkDECVolumeAlgorithm). The
 * output array (default "HodgeStar") carries vtkDECComplex::FORM_DEGREE() (3 - k, or k with
 * Inverse) and FORM_IS_DUAL(). When the input carries FORM_IS_DUAL and it contradicts Inverse,
 * a warning says so. Every component is transformed on its own. Output ports 1 and 2 are the
 * edges and the triangles with the 1- and 2-forms as cell data (vtkDECVolumeAlgorithm).
 *
 * @sa vtkDECHodgeStar vtkDECVolumeAlgorithm vtkDECVolumeExteriorDerivative
 */

#ifndef vtkDECVolumeHodgeStar_h
#define vtkDECVolumeHodgeStar_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECVolumeDualAlgorithm.h"

#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECVolumeHodgeStar : public vtkDECVolumeDualAlgorithm
{
public:
  static vtkDECVolumeHodgeStar* New();
  vtkTypeMacro(vtkDECVolumeHodgeStar, vtkDECVolumeDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The surface code of vtkDECHodgeStar's DualType that SetDualType accepts (see DualType).
  enum SurfaceDualTypes
  {
    INCENTRIC = vtkDECOptions::Incentric
  };

  ///@{
  /// Map a dual (3-k)-form back to the primal k-form (*^-1). Default off.
  vtkSetMacro(Inverse, bool);
  vtkGetMacro(Inverse, bool);
  vtkBooleanMacro(Inverse, bool);
  ///@}

  ///@{
  /// Name of the output array. Default "HodgeStar".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECVolumeHodgeStar();
  ~vtkDECVolumeHodgeStar() override = default;

  int Execute(vtkDECVolumeExecution& execution) override;

  bool Inverse = false;
  std::string OutputArrayName = "HodgeStar";

private:
  vtkDECVolumeHodgeStar(const vtkDECVolumeHodgeStar&) = delete;
  void operator=(const vtkDECVolumeHodgeStar&) = delete;
};

#endif
