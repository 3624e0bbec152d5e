// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECLaplaceAlgorithm
 * @brief   abstract base of the DEC filters built on the Laplace system: Mass and Formulation
 *
 * The Laplacian, heat, Poisson, divergence and curl filters all compose the
 * same two choices (docs/conventions.md, "Option codes"):
 *
 * - Formulation: which Hodge star *1 (the dual of the edges) enters
 *   d0^T *1 d0 and its pieces. COTAN (default) is the circumcentric *1, the
 *   cotan weights (cot a + cot b) / 2; BARYCENTRIC_DEC builds *1 from the
 *   barycentric dual edge lengths (the original library's operator).
 * - Mass: the lumped mass M (dual cell areas) that turns an integrated value
 *   into a pointwise one. MASS_BARYCENTRIC (a third of each triangle),
 *   MASS_CIRCUMCENTRIC (signed Voronoi areas, non-positive next to obtuse
 *   triangles) or MASS_MIXED (default: Voronoi, clamped on obtuse triangles
 *   as in Meyer et al. 2003 and libigl; positive on every triangle of
 *   non-zero area).
 *
 * The codes are those of vtkDECOptions, identical in every filter and in the
 * ParaView XML. The properties live here once; each subclass says in its own
 * documentation what the choices change for it.
 *
 * @sa vtkDECAlgorithm vtkDECOptions vtkDECLaplacian
 */

#ifndef vtkDECLaplaceAlgorithm_h
#define vtkDECLaplaceAlgorithm_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECAlgorithm.h"
#include "vtkDECOptions.h" // For the option codes

class DECFILTERS_EXPORT vtkDECLaplaceAlgorithm : public vtkDECAlgorithm
{
public:
  vtkTypeMacro(vtkDECLaplaceAlgorithm, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Mass codes: aliases of vtkDECOptions (Mixed is 3; 2, Incentric, is not a mass).
  enum MassTypes
  {
    MASS_BARYCENTRIC = vtkDECOptions::Barycentric,
    MASS_CIRCUMCENTRIC = vtkDECOptions::Circumcentric,
    MASS_MIXED = vtkDECOptions::Mixed
  };
  /// Formulation codes: the dual of *1, aliases of vtkDECOptions (cotan = circumcentric *1).
  enum FormulationTypes
  {
    BARYCENTRIC_DEC = vtkDECOptions::Barycentric,
    COTAN = vtkDECOptions::Circumcentric
  };

  ///@{
  /// Lumped mass M (dual cell areas). Default MASS_MIXED.
  virtual void SetMass(int value); // MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC or MASS_MIXED; else a warning, unchanged
  vtkGetMacro(Mass, int);
  void SetMassToBarycentric() { this->SetMass(MASS_BARYCENTRIC); }
  void SetMassToCircumcentric() { this->SetMass(MASS_CIRCUMCENTRIC); }
  void SetMassToMixed() { this->SetMass(MASS_MIXED); }
  ///@}

  ///@{
  /// Which *1 builds the operator: COTAN (circumcentric) or BARYCENTRIC_DEC. Default COTAN.
  virtual void SetFormulation(int value); // COTAN or BARYCENTRIC_DEC; else a warning, unchanged
  vtkGetMacro(Formulation, int);
  void SetFormulationToCotan() { this->SetFormulation(COTAN); }
  void SetFormulationToBarycentricDEC() { this->SetFormulation(BARYCENTRIC_DEC); }
  ///@}

protected:
  vtkDECLaplaceAlgorithm() = default;
  ~vtkDECLaplaceAlgorithm() override = default;

  /**
   * One warning when dividing by the mass met `count` non-positive entries
   * (`first` the first vertex): names the Mass that caused it and the remedy;
   * `quantity` is what was set to 0 there ("Laplacian", "divergence"...).
   */
  void WarnNonPositiveMass(vtkIdType count, vtkIdType first, const char* quantity);

  int Mass = MASS_MIXED;
  int Formulation = COTAN;

private:
  vtkDECLaplaceAlgorithm(const vtkDECLaplaceAlgorithm&) = delete;
  void operator=(const vtkDECLaplaceAlgorithm&) = delete;
};

#endif
