// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECCurl
 * @brief   curl (vorticity) of a tangent vector field, per vertex or per triangle
 *
 * For the selected vector field X (point or cell vectors, 3 components; the
 * default is the active point vectors), computes the scalar curl (vorticity)
 * of X with respect to the surface's orientation: counter-clockwise
 * circulation, seen from the side the normals point to, is positive. So on a
 * flat mesh whose triangles face +z, X = (-y, x, 0) has curl +2, and
 * X = (x, y, 0) curl 0. The result depends on the orientation of the
 * triangles (vtkDECPrepareMesh makes it consistent).
 *
 * Location VERTICES (default): a 0-form,
 *
 *     curl X = M^-1 d0^T *1 flat(J X)   (= -div(J X), see vtkDECDivergence)
 *
 * where J turns vectors by +90 degrees about the unit normal (J X = n x X):
 * the triangle's normal for cell vectors, the normalized area-weighted vertex
 * normal for point vectors. This is the circulation of X around each vertex's
 * dual cell divided by its area (the flux of J X through a dual edge is the
 * circulation of X along it). Weak on: the circulation itself, a dual 2-form
 * (point data). Mass and Formulation as in vtkDECDivergence. On a closed
 * surface the weak curl sums to 0 (Stokes). Exact like the divergence: on a
 * flat mesh, at interior vertices, with circumcentric (or mixed, no obtuse
 * triangle) mass, point vectors X(p) = a p + b J p + c (J p = (-y, x, 0)) get
 * exactly 2 b; a general linear field A p + c gets A_yx - A_xy up to O(h).
 *
 * Location TRIANGLES: a dual 0-form (cell data), the circulation of flat(X)
 * around each triangle divided by its area, curl X = *2 d1 flat(X); with Weak
 * the circulation d1 flat(X) itself, a primal 2-form. Exact on a flat mesh for
 * every linear point vector field A p + c (A_yx - A_xy on each triangle: the
 * line integrals are exact and Stokes' theorem holds on each triangle). Cell
 * vectors are averaged onto the edges by flat, so a piecewise-constant field
 * generally has a nonzero circulation.
 *
 * The output array (default "Curl", point or cell data) is marked with the
 * form keys and becomes the active scalars. Points used by no triangle get 0.
 *
 * @sa vtkDECDivergence vtkDECFlat vtkDECExteriorDerivative
 */

#ifndef vtkDECCurl_h
#define vtkDECCurl_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECLaplaceAlgorithm.h"

class DECFILTERS_EXPORT vtkDECCurl : public vtkDECLaplaceAlgorithm
{
public:
  static vtkDECCurl* New();
  vtkTypeMacro(vtkDECCurl, vtkDECLaplaceAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LocationTypes
  {
    TRIANGLES = vtkDECOptions::Triangles,
    VERTICES = vtkDECOptions::Vertices
  };

  ///@{
  /// Where the curl lives: per vertex (0-form) or per triangle (dual 0-form). Default VERTICES.
  virtual void SetLocation(int value); // clamped to [TRIANGLES, VERTICES] with a warning
  vtkGetMacro(Location, int);
  void SetLocationToTriangles() { this->SetLocation(TRIANGLES); }
  void SetLocationToVertices() { this->SetLocation(VERTICES); }
  ///@}

  ///@{
  /// Output the circulation (not divided by the area). Default off.
  vtkSetMacro(Weak, bool);
  vtkGetMacro(Weak, bool);
  vtkBooleanMacro(Weak, bool);
  ///@}

  ///@{
  /// Name of the output array. Default "Curl".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  /// J X at a vertex uses its normal, which needs that vertex's whole star: two rings of ghosts.
  int GhostLevels() override { return 2; }
  vtkDECCurl();
  ~vtkDECCurl() override = default;

  int Execute(vtkDECExecution& execution) override;

  int Location = VERTICES;
  bool Weak = false;
  std::string OutputArrayName = "Curl";

private:
  vtkDECCurl(const vtkDECCurl&) = delete;
  void operator=(const vtkDECCurl&) = delete;
};

#endif
