// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECFlat
 * @brief   flat of a vector field: a primal 1-form on the edges
 *
 * Turns the selected vector field X (3 components) into the primal 1-form
 * w = X-flat, stored as a field data array with E tuples in DECEdges order
 * (edge e = (i, j), i < j, oriented i -> j), marked as a primal 1-form.
 *
 * - Point vectors (SetInputArrayToProcess(0, 0, 0,
 *   vtkDataObject::FIELD_ASSOCIATION_POINTS, name); the default is the active
 *   point vectors) are interpolated linearly along each edge:
 *   w_e = (X_i + X_j) / 2 . (p_j - p_i), the exact line integral of X along e
 *   for X linear along the edge.
 * - Cell vectors (FIELD_ASSOCIATION_CELLS; one constant vector per triangle,
 *   e.g. the output of vtkDECSharp or vtkDECGradient):
 *   w_e = the mean over the triangles t of e of X_t . (p_j - p_i), the original
 *   library's flat for dual vector fields. For X_t = grad u (vtkDECGradient)
 *   this is exactly w = d0 u, on any mesh.
 *
 * Only the component of X along each edge matters, so normal components
 * contribute only where edges leave the tangent plane. Round trips (see
 * vtkDECSharp): a constant X goes through flat then sharp exactly on a flat
 * mesh, and a closed 1-form through sharp then flat (cell vectors) exactly on
 * any mesh.
 *
 * @sa vtkDECSharp vtkDECDivergence vtkDECCurl
 */

#ifndef vtkDECFlat_h
#define vtkDECFlat_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECAlgorithm.h"

class DECFILTERS_EXPORT vtkDECFlat : public vtkDECAlgorithm
{
public:
  static vtkDECFlat* New();
  vtkTypeMacro(vtkDECFlat, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Name of the output field data array (the 1-form). Default "Flat".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECFlat();
  ~vtkDECFlat() override = default;

  int Execute(vtkDECExecution& execution) override;

  std::string OutputArrayName = "Flat";

private:
  vtkDECFlat(const vtkDECFlat&) = delete;
  void operator=(const vtkDECFlat&) = delete;
};

#endif
