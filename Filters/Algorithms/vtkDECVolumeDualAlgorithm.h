// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeDualAlgorithm
 * @brief   abstract base of the DEC volume filters that choose a dual complex: DualType
 *
 * The volume Hodge star, dual mesh and Hodge decomposition filters each build on one dual
 * of the grid of tetrahedra (docs/conventions.md, "Volumes"): BARYCENTRIC (dual vertices at
 * the centroids of the tetrahedra, triangles and edges; positive stars) or CIRCUMCENTRIC (at
 * the circumcenters; signed stars, d0^T *1 d0 the P1 stiffness). The codes are those of
 * vtkDECOptions, the codes of vtkDECDualAlgorithm, identical in every filter and in the
 * ParaView XML. The property lives here once, as vtkDECDualAlgorithm's does for the
 * surfaces; each subclass states its own default and what the dual changes for it.
 *
 * Incentric (2, the incenter of a triangle) is a surface dual. A subclass that offers the
 * INCENTRIC code for symmetry with its surface filter (it declares the constant and
 * constructs this base with acceptsIncentric) lets SetDualType accept it and refuses it when
 * it runs, with an error (CheckVolumeDualType()); for the others SetDualType refuses 2 with a
 * warning. Any other code is refused with a warning and DualType keeps its value.
 *
 * @sa vtkDECVolumeAlgorithm vtkDECDualAlgorithm vtkDECOptions
 */

#ifndef vtkDECVolumeDualAlgorithm_h
#define vtkDECVolumeDualAlgorithm_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h"    // For the option codes
#include "vtkDECVolumeAlgorithm.h"

#include <vector> // For std::vector

class DECFILTERS_EXPORT vtkDECVolumeDualAlgorithm : public vtkDECVolumeAlgorithm
{
public:
  vtkTypeMacro(vtkDECVolumeDualAlgorithm, vtkDECVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// DualType codes: aliases of vtkDECOptions (the codes of vtkDECDualAlgorithm).
  enum DualTypes
  {
    BARYCENTRIC = vtkDECOptions::Barycentric,
    CIRCUMCENTRIC = vtkDECOptions::Circumcentric
  };

  ///@{
  /// Which dual complex. The default is the subclass's (see its documentation).
  virtual void SetDualType(int value); // BARYCENTRIC or CIRCUMCENTRIC (and see above); else a warning, unchanged
  vtkGetMacro(DualType, int);
  void SetDualTypeToBarycentric() { this->SetDualType(BARYCENTRIC); }
  void SetDualTypeToCircumcentric() { this->SetDualType(CIRCUMCENTRIC); }
  ///@}

protected:
  vtkDECVolumeDualAlgorithm(int defaultDualType, bool acceptsIncentric);
  ~vtkDECVolumeDualAlgorithm() override = default;

  /// True when DualType is a volume dual; false, with the error, for Incentric.
  bool CheckVolumeDualType();
  /// The codes SetDualType accepts: Barycentric, Circumcentric (and Incentric when accepted).
  std::vector<int> AcceptedDualTypes() const;

  int DualType;
  /// Whether SetDualType takes the surface code Incentric (then refused when running).
  const bool AcceptsIncentric;

private:
  vtkDECVolumeDualAlgorithm(const vtkDECVolumeDualAlgorithm&) = delete;
  void operator=(const vtkDECVolumeDualAlgorithm&) = delete;
};

#endif
