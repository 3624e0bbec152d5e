// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECSharp
 * @brief   sharp of a primal 1-form: a tangent vector per triangle and per vertex
 *
 * Turns the selected primal 1-form w (a field data array with E tuples in
 * DECEdges order, one component; select it with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_NONE, name))
 * into a vector field by Whitney interpolation. On triangle t = (a, b, c),
 * with barycentric coordinates l_k and their gradients grad l_k, the Whitney
 * interpolant is
 *
 *     W(x) = sum over the edges e = (i, j), i < j, of w_e (l_i grad l_j - l_j grad l_i)
 *
 * and its value at the barycenter (l = 1/3), the per-triangle sharp, is
 *
 *     X_t = sum_e w_e (grad l_j - grad l_i) / 3,
 *
 * a vector in the plane of t that does not depend on the orientation of t.
 * The per-vertex sharp is the area-weighted average of X_t over the triangles
 * of the vertex (not projected onto a tangent plane: on a curved mesh it may
 * have a normal component of order h times the curvature).
 *
 * Exactness: for w = d0 u, X_t = grad u on t (the gradient of the linear
 * interpolant of u, see vtkDECGradient), on any mesh; so a constant field
 * (w_e = X . (p_j - p_i)) comes back exactly, per triangle and, on a flat
 * mesh, per vertex. More generally the Whitney space on a triangle holds the
 * in-plane constant-plus-rotation fields, so for a rigid-motion field
 * X(p) = W p + c (W antisymmetric, e.g. e_z x p on a sphere) the sharp of
 * vtkDECFlat's 1-form of its point values is X at the barycenter, projected on
 * the triangle's plane, exactly, on any mesh; other smooth fields get O(h).
 * A general linear field (e.g. (x, y, 0), the gradient of a quadratic) is not
 * reproduced exactly. On each triangle, X_t . (p_j - p_i) = w_e - s (d1 w)_t / 3
 * (s = +1 where t runs e as i -> j): vtkDECFlat of X_t gives w back exactly
 * when w is closed (d1 w = 0).
 *
 * Output: a cell array (Location TRIANGLES, the default), a point array
 * (VERTICES), or both (BOTH), each named OutputArrayName (default "Sharp"),
 * 3 components, the active vectors of its attributes. They are vector
 * fields, not forms: they carry no form keys. Cells that are not triangles
 * (verts, lines) get 0; points used by no triangle get 0.
 *
 * @sa vtkDECFlat vtkDECGradient vtkDECComplex
 */

#ifndef vtkDECSharp_h
#define vtkDECSharp_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h" // For the option codes
#include "vtkDECAlgorithm.h"

class DECFILTERS_EXPORT vtkDECSharp : public vtkDECAlgorithm
{
public:
  static vtkDECSharp* New();
  vtkTypeMacro(vtkDECSharp, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LocationTypes
  {
    TRIANGLES = vtkDECOptions::Triangles,
    VERTICES = vtkDECOptions::Vertices,
    BOTH = vtkDECOptions::Both
  };

  ///@{
  /// Where the vectors go: cell data, point data or both. Default TRIANGLES.
  virtual void SetLocation(int value); // clamped to [TRIANGLES, BOTH] with a warning
  vtkGetMacro(Location, int);
  void SetLocationToTriangles() { this->SetLocation(TRIANGLES); }
  void SetLocationToVertices() { this->SetLocation(VERTICES); }
  void SetLocationToBoth() { this->SetLocation(BOTH); }
  ///@}

  ///@{
  /// Name of the output array(s). Default "Sharp".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECSharp();
  ~vtkDECSharp() override = default;

  int Execute(vtkDECExecution& execution) override;

  int Location = TRIANGLES;
  std::string OutputArrayName = "Sharp";

private:
  vtkDECSharp(const vtkDECSharp&) = delete;
  void operator=(const vtkDECSharp&) = delete;
};

#endif
