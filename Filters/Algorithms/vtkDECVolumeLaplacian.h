// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeLaplacian
 * @brief   Laplacian of a 0-form (point data) on a grid of tetrahedra
 *
 * Computes, for the selected point array u (any number of components, each treated alone),
 *
 *     Delta u = -M^-1 d0^T *1 d0 u      (pointwise, default)
 *     L u     = -d0^T *1 d0 u           (Weak: integrated over the dual cells)
 *
 * with the analyst's sign of the surface filter (docs/conventions.md, "Volumes"): for
 * u = x^2 + y^2 + z^2, Delta u tends to 6. Formulation chooses the *1 of the stiffness
 * K = d0^T *1 d0: COTAN (default) is the circumcentric *1, with which K is exactly the P1
 * finite-element stiffness matrix of the grid (the 3D cotan formula (1/6) sum l cot theta
 * over the opposite edges and dihedral angles; some weights are negative, K stays positive
 * semi-definite); BARYCENTRIC_DEC is the *1 of the barycentric dual (dual face areas over edge
 * lengths). Linear functions have L u = 0 at every interior vertex with the cotan formulation,
 * exactly (P1 reproduces them), and L 1 = 0 with either.
 *
 * Mass and Formulation are vtkDECVolumeLaplaceAlgorithm's properties.
 * Mass (the lumped M, the *0 dual cell volumes): MASS_BARYCENTRIC (default: a quarter of each
 * incident tetrahedron, always positive) or MASS_CIRCUMCENTRIC (signed Voronoi volumes, which
 * can be zero or negative next to badly shaped tetrahedra: those vertices get 0 and a
 * warning names the first). MASS_MIXED (Meyer et al.'s clamped Voronoi areas) is defined on
 * surfaces only: the setter accepts its code, as vtkDECLaplacian's does, and running with
 * it is an error.
 *
 * The output point array (default name "Laplacian") is a primal 0-form, or with Weak a dual
 * 3-form (an integrated quantity), marked with vtkDECComplex::FORM_DEGREE() and
 * FORM_IS_DUAL(); it becomes the active scalars (vectors for 3 components). Points used by no
 * tetrahedron get 0. The input must be a point array: other forms are refused with an error.
 *
 * @sa vtkDECLaplacian vtkDECVolumeAlgorithm vtkDECVolumeHodgeStar
 */

#ifndef vtkDECVolumeLaplacian_h
#define vtkDECVolumeLaplacian_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h"    // For the option codes
#include "vtkDECVolumeLaplaceAlgorithm.h"

#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECVolumeLaplacian : public vtkDECVolumeLaplaceAlgorithm
{
public:
  static vtkDECVolumeLaplacian* New();
  vtkTypeMacro(vtkDECVolumeLaplacian, vtkDECVolumeLaplaceAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The surface code of vtkDECLaplacian's Mass that SetMass accepts (see Mass).
  enum SurfaceMassTypes
  {
    MASS_MIXED = vtkDECOptions::Mixed
  };

  ///@{
  /// Output the integrated (weak) Laplacian, without dividing by the mass. Default off.
  vtkSetMacro(Weak, bool);
  vtkGetMacro(Weak, bool);
  vtkBooleanMacro(Weak, bool);
  ///@}

  ///@{
  /// Name of the output point array. Default "Laplacian".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECVolumeLaplacian();
  ~vtkDECVolumeLaplacian() override = default;

  int Execute(vtkDECVolumeExecution& execution) override;

  bool Weak = false;
  std::string OutputArrayName = "Laplacian";

private:
  vtkDECVolumeLaplacian(const vtkDECVolumeLaplacian&) = delete;
  void operator=(const vtkDECVolumeLaplacian&) = delete;
};

#endif
