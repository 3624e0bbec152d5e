// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeFlat
 * @brief   flat of a vector field on a grid of tetrahedra: a primal 1-form on the edges
 *
 * Turns the selected vector field X (3 components) into the primal 1-form w = X-flat,
 * stored as a field data array with E tuples in DECEdges order (edge e = (i, j), i < j,
 * oriented i -> j), marked as a primal 1-form (docs/conventions.md, "Volumes").
 *
 * - Point vectors (SetInputArrayToProcess(0, 0, 0,
 *   vtkDataObject::FIELD_ASSOCIATION_POINTS, name); the default is the active point
 *   vectors) are interpolated linearly along each edge (the trapezoid rule):
 *   w_e = (X_i + X_j) / 2 . (p_j - p_i), the exact line integral of X along e for X linear
 *   along the edge (in particular for every constant and every linear field).
 * - Cell vectors (FIELD_ASSOCIATION_CELLS; one constant vector per tetrahedron, e.g. the
 *   output of vtkDECVolumeSharp): w_e = sum_t |V_t| X_t . (p_j - p_i) / sum_t |V_t|, the
 *   mean over the tetrahedra t that hold e, weighted by their unsigned volumes V_t (the plain
 *   mean where they all have zero volume). For X_t the gradient of the linear interpolant
 *   of a 0-form u on every tetrahedron, X_t . (p_j - p_i) = u_j - u_i on each of them, so
 *   w = d0 u exactly, on any grid, whatever the weights.
 *
 * A field data array (a form already) or an array without 3 components is refused with an
 * error. Round trips with vtkDECVolumeSharp: a constant field comes back exactly (the Whitney
 * space holds the constants), per tetrahedron and per vertex.
 *
 * Output ports 1 and 2 are the edges and the triangles with the 1- and 2-forms as cell data
 * (vtkDECVolumeAlgorithm).
 *
 * @sa vtkDECVolumeSharp vtkDECFlat vtkDECVolumeAlgorithm
 */

#ifndef vtkDECVolumeFlat_h
#define vtkDECVolumeFlat_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECVolumeAlgorithm.h"

#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECVolumeFlat : public vtkDECVolumeAlgorithm
{
public:
  static vtkDECVolumeFlat* New();
  vtkTypeMacro(vtkDECVolumeFlat, vtkDECVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Name of the output field data array (the 1-form). Default "Flat".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECVolumeFlat();
  ~vtkDECVolumeFlat() override = default;

  int Execute(vtkDECVolumeExecution& execution) override;
  /// The trapezoid rule needs no metric; the cell rule weighs by |volume| (zero is allowed).
  bool NeedsMetric() override { return false; }
  /// The vectors are read in Execute(): the default selection is the active point vectors.
  bool ReadsInputForm() override { return false; }

  std::string OutputArrayName = "Flat";

private:
  vtkDECVolumeFlat(const vtkDECVolumeFlat&) = delete;
  void operator=(const vtkDECVolumeFlat&) = delete;
};

#endif
