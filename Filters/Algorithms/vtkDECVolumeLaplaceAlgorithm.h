// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeLaplaceAlgorithm
 * @brief   abstract base of the DEC volume filters built on the Laplace system: Mass and Formulation
 *
 * The volume Laplacian, heat and Poisson filters compose the same two choices as their
 * surface filters (vtkDECLaplaceAlgorithm; docs/conventions.md, "Volumes"):
 *
 * - Formulation: which Hodge star *1 (the dual of the edges) enters K = d0^T *1 d0. COTAN
 *   (default) is the circumcentric *1, with which K is exactly the P1 finite-element
 *   stiffness matrix of the grid; BARYCENTRIC_DEC builds *1 from the barycentric dual (dual
 *   face areas over edge lengths).
 * - Mass: the lumped mass M = *0 (the dual cell volumes) that turns an integrated value into
 *   a pointwise one. MASS_BARYCENTRIC (default: a quarter of each incident tetrahedron's
 *   volume, always positive) or MASS_CIRCUMCENTRIC (signed circumcentric dual cell volumes,
 *   which can be zero or negative next to badly shaped tetrahedra).
 *
 * Mixed (3, Meyer et al.'s clamped Voronoi areas) is a surface mass. A subclass that offers
 * the MASS_MIXED code for symmetry with its surface filter (it declares the constant and
 * constructs this base with acceptsMixedMass) lets SetMass accept it and refuses it when it
 * runs, with an error (CheckVolumeMass()); for the others SetMass refuses 3 with a warning.
 * Any other code is refused with a warning and the property keeps its value.
 *
 * The codes are those of vtkDECOptions, identical in every filter and in the ParaView XML.
 * The properties live here once; each subclass says in its own documentation what the
 * choices change for it.
 *
 * @sa vtkDECVolumeAlgorithm vtkDECLaplaceAlgorithm vtkDECOptions
 */

#ifndef vtkDECVolumeLaplaceAlgorithm_h
#define vtkDECVolumeLaplaceAlgorithm_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h"    // For the option codes
#include "vtkDECVolumeAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

struct vtkDECLaplaceOptions;

class DECFILTERS_EXPORT vtkDECVolumeLaplaceAlgorithm : public vtkDECVolumeAlgorithm
{
public:
  vtkTypeMacro(vtkDECVolumeLaplaceAlgorithm, vtkDECVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Mass codes: aliases of vtkDECOptions, the codes of vtkDECLaplaceAlgorithm.
  enum MassTypes
  {
    MASS_BARYCENTRIC = vtkDECOptions::Barycentric,
    MASS_CIRCUMCENTRIC = vtkDECOptions::Circumcentric
  };
  /// Formulation codes: the dual of *1, aliases of vtkDECOptions (cotan = circumcentric *1).
  enum FormulationTypes
  {
    BARYCENTRIC_DEC = vtkDECOptions::Barycentric,
    COTAN = vtkDECOptions::Circumcentric
  };

  ///@{
  /// Lumped mass M (dual cell volumes). Default MASS_BARYCENTRIC.
  virtual void SetMass(int value); // MASS_BARYCENTRIC or MASS_CIRCUMCENTRIC (and see above); else a warning, unchanged
  vtkGetMacro(Mass, int);
  void SetMassToBarycentric() { this->SetMass(MASS_BARYCENTRIC); }
  void SetMassToCircumcentric() { this->SetMass(MASS_CIRCUMCENTRIC); }
  ///@}

  ///@{
  /// Which *1 builds K: COTAN (circumcentric, the P1 stiffness) or BARYCENTRIC_DEC. Default COTAN.
  virtual void SetFormulation(int value); // COTAN or BARYCENTRIC_DEC; else a warning, unchanged
  vtkGetMacro(Formulation, int);
  void SetFormulationToCotan() { this->SetFormulation(COTAN); }
  void SetFormulationToBarycentricDEC() { this->SetFormulation(BARYCENTRIC_DEC); }
  ///@}

protected:
  explicit vtkDECVolumeLaplaceAlgorithm(bool acceptsMixedMass);
  ~vtkDECVolumeLaplaceAlgorithm() override = default;

  /// True when Mass is a volume mass; false, with the error, for Mixed.
  bool CheckVolumeMass();
  /// The codes SetMass accepts: Barycentric, Circumcentric (and Mixed when accepted).
  std::vector<int> AcceptedMasses() const;
  /// Mass and Formulation as the core solvers' options; false with `error` for a bad code.
  bool GetCoreLaplaceOptions(vtkDECLaplaceOptions& options, std::string& error) const;

  int Mass = MASS_BARYCENTRIC;
  int Formulation = COTAN;
  /// Whether SetMass takes the surface code Mixed (then refused when running).
  const bool AcceptsMixedMass;

private:
  vtkDECVolumeLaplaceAlgorithm(const vtkDECVolumeLaplaceAlgorithm&) = delete;
  void operator=(const vtkDECVolumeLaplaceAlgorithm&) = delete;
};

#endif
