"""vtkDEC: Discrete Exterior Calculus filters for VTK and ParaView.

The compiled filters (vtkDECComplex, vtkDECLaplacian, ...) come from the
wrapped module ``vtkdec.DECFilters``. ``operators``, ``get_form``,
``set_form`` and ``form_info`` give numpy/scipy access to the operators and
stored forms (see ``vtkdec._forms``); ``vtkdec.meshes`` builds test meshes.
"""
from .DECFilters import *  # noqa: F401,F403
from ._forms import operators, get_form, set_form, form_info  # noqa: F401
from . import meshes  # noqa: F401
