// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeSharp
 * @brief   sharp of a primal 1-form on a grid of tetrahedra: a vector per tetrahedron and per vertex
 *
 * Turns the selected primal 1-form w (a field data array with E tuples in DECEdges order, one
 * component; select it with SetInputArrayToProcess(0, 0, 0,
 * vtkDataObject::FIELD_ASSOCIATION_NONE, name)) into a vector field by Whitney
 * interpolation. On tetrahedron t, with barycentric coordinates l_k and their gradients
 * grad l_k, the Whitney interpolant is
 *
 *     W(x) = sum over the six edges e = (i, j), i < j, of w_e (l_i grad l_j - l_j grad l_i)
 *
 * and its value at the centroid (l = 1/4), the per-tetrahedron sharp, is
 *
 *     X_t = sum_e w_e (grad l_j - grad l_i) / 4,
 *
 * which does not depend on the orientation of t. The per-vertex sharp is the average of X_t
 * over the tetrahedra of the vertex, weighted by their unsigned volumes.
 *
 * Exactness: for w = d0 u, X_t is the gradient of the linear interpolant of u on t, on any
 * grid. The Whitney space on a tetrahedron holds the fields a + b x p (the lowest-order
 * Nedelec space), so the sharp of vtkDECVolumeFlat's 1-form of a constant field gives the
 * field back exactly, per tetrahedron and per vertex, and that of a rigid-rotation field
 * a + b x p its value at each centroid exactly; a general linear field comes back at the
 * centroids with an error O(h) (the symmetric part of its gradient is not in the space).
 *
 * Output: a cell array (Location TETRAHEDRA, the default), a point array (VERTICES), or both
 * (BOTH), each named OutputArrayName (default "Sharp"), 3 components, the active vectors of
 * its attributes. They are vector fields, not forms: they carry no form keys. Points used by
 * no tetrahedron get 0. An array that is not a primal 1-form with one component (point or
 * cell data, a field array of F tuples, a dual form) is refused with an error.
 *
 * @sa vtkDECVolumeFlat vtkDECSharp vtkDECVolumeAlgorithm
 */

#ifndef vtkDECVolumeSharp_h
#define vtkDECVolumeSharp_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h"    // For the option codes
#include "vtkDECVolumeAlgorithm.h"

#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECVolumeSharp : public vtkDECVolumeAlgorithm
{
public:
  static vtkDECVolumeSharp* New();
  vtkTypeMacro(vtkDECVolumeSharp, vtkDECVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The codes of vtkDECSharp's Location (cell data 0, point data 1, both 2).
  enum LocationTypes
  {
    TETRAHEDRA = vtkDECOptions::Triangles,
    VERTICES = vtkDECOptions::Vertices,
    BOTH = vtkDECOptions::Both
  };

  ///@{
  /// Where the vectors go: cell data, point data or both. Default TETRAHEDRA.
  virtual void SetLocation(int value); // clamped to [TETRAHEDRA, BOTH] with a warning
  vtkGetMacro(Location, int);
  void SetLocationToTetrahedra() { this->SetLocation(TETRAHEDRA); }
  void SetLocationToVertices() { this->SetLocation(VERTICES); }
  void SetLocationToBoth() { this->SetLocation(BOTH); }
  ///@}

  ///@{
  /// Name of the output array(s). Default "Sharp".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECVolumeSharp();
  ~vtkDECVolumeSharp() override = default;

  int Execute(vtkDECVolumeExecution& execution) override;

  int Location = TETRAHEDRA;
  std::string OutputArrayName = "Sharp";

private:
  vtkDECVolumeSharp(const vtkDECVolumeSharp&) = delete;
  void operator=(const vtkDECVolumeSharp&) = delete;
};

#endif
