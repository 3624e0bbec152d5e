# SPDX-License-Identifier: BSD-3-Clause
# DEC::IO: the readers. They depend on nothing of the calculus.
vtk_module_add_module(DEC::IO
  CLASSES
    vtkDECMeshReader
    vtkDECOFFReader
    vtkDECPLYReader)
