// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECDualAlgorithm
 * @brief   abstract base of the DEC filters that choose a dual complex: DualType
 *
 * The dual mesh, edge mesh, Hodge star, angle defect and Hodge decomposition
 * filters each build on one dual of the triangle mesh (docs/conventions.md,
 * "Dual complex"): BARYCENTRIC (always positive areas and lengths), CIRCUMCENTRIC
 * (the Voronoi dual of the DEC identities, whose signed areas and lengths are
 * negative next to obtuse triangles) or INCENTRIC. The codes are those of
 * vtkDECOptions (vtkDECComplex::Barycentric ... are the same numbers),
 * identical in every filter and in the ParaView XML. The property lives here
 * once; each subclass states its own default and what the dual changes for it.
 *
 * @sa vtkDECAlgorithm vtkDECOptions vtkDECComplex
 */

#ifndef vtkDECDualAlgorithm_h
#define vtkDECDualAlgorithm_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECAlgorithm.h"
#include "vtkDECOptions.h" // For the option codes

class DECFILTERS_EXPORT vtkDECDualAlgorithm : public vtkDECAlgorithm
{
public:
  vtkTypeMacro(vtkDECDualAlgorithm, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// DualType codes: aliases of vtkDECOptions.
  enum DualTypes
  {
    BARYCENTRIC = vtkDECOptions::Barycentric,
    CIRCUMCENTRIC = vtkDECOptions::Circumcentric,
    INCENTRIC = vtkDECOptions::Incentric
  };

  ///@{
  /// Which dual complex. The default is the subclass's (see its documentation).
  virtual void SetDualType(int value); // BARYCENTRIC, CIRCUMCENTRIC or INCENTRIC; else a warning, unchanged
  vtkGetMacro(DualType, int);
  void SetDualTypeToBarycentric() { this->SetDualType(BARYCENTRIC); }
  void SetDualTypeToCircumcentric() { this->SetDualType(CIRCUMCENTRIC); }
  void SetDualTypeToIncentric() { this->SetDualType(INCENTRIC); }
  ///@}

protected:
  explicit vtkDECDualAlgorithm(int defaultDualType = CIRCUMCENTRIC)
    : DualType(defaultDualType)
  {
  }
  ~vtkDECDualAlgorithm() override = default;

  int DualType;

private:
  vtkDECDualAlgorithm(const vtkDECDualAlgorithm&) = delete;
  void operator=(const vtkDECDualAlgorithm&) = delete;
};

#endif
