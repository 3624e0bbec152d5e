// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECGradient
 * @brief   gradient of a 0-form (point scalars) as a tangent vector per triangle
 *
 * For the selected point array u (one component; the default is the active
 * point scalars), the per-triangle gradient is the gradient of the linear
 * interpolant of u on each triangle t,
 *
 *     grad u |_t = sum over the corners k of u_k grad l_k,
 *
 * grad l_k the gradients of the barycentric coordinates (in the plane of t).
 * It equals sharp(d0 u) (vtkDECSharp of vtkDECExteriorDerivative's output),
 * and its flat with cell vectors (vtkDECFlat) is exactly d0 u, so
 * vtkDECDivergence of it (cell vectors) is vtkDECLaplacian of u to round-off.
 * Exact for linear u on any flat mesh; on a curved mesh it is the gradient of
 * the linear interpolant, the tangential part on each triangle.
 *
 * The per-vertex gradient is the area-weighted average of the gradients of
 * the vertex's triangles (exact for linear u on a flat mesh; not projected on
 * a tangent plane).
 *
 * Output: a cell array (Location TRIANGLES, the default), a point array
 * (VERTICES) or both (BOTH), named OutputArrayName (default "Gradient"), 3
 * components, the active vectors; vector fields carry no form keys. Cells that
 * are not triangles and points used by no triangle get 0.
 *
 * @sa vtkDECSharp vtkDECDivergence vtkDECLaplacian
 */

#ifndef vtkDECGradient_h
#define vtkDECGradient_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h" // For the option codes
#include "vtkDECAlgorithm.h"

class DECFILTERS_EXPORT vtkDECGradient : public vtkDECAlgorithm
{
public:
  static vtkDECGradient* New();
  vtkTypeMacro(vtkDECGradient, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LocationTypes
  {
    TRIANGLES = vtkDECOptions::Triangles,
    VERTICES = vtkDECOptions::Vertices,
    BOTH = vtkDECOptions::Both
  };

  ///@{
  /// Where the gradient goes: cell data, point data or both. Default TRIANGLES.
  virtual void SetLocation(int value); // clamped to [TRIANGLES, BOTH] with a warning
  vtkGetMacro(Location, int);
  void SetLocationToTriangles() { this->SetLocation(TRIANGLES); }
  void SetLocationToVertices() { this->SetLocation(VERTICES); }
  void SetLocationToBoth() { this->SetLocation(BOTH); }
  ///@}

  ///@{
  /// Name of the output array(s). Default "Gradient".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECGradient();
  ~vtkDECGradient() override = default;

  int Execute(vtkDECExecution& execution) override;

  int Location = TRIANGLES;
  std::string OutputArrayName = "Gradient";

private:
  vtkDECGradient(const vtkDECGradient&) = delete;
  void operator=(const vtkDECGradient&) = delete;
};

#endif
