"""vtkDEC: Discrete Exterior Calculus filters for VTK and ParaView.

The compiled classes come from three wrapped modules: ``vtkdec.DECCore``
(vtkDECComplex), ``vtkdec.DECIO`` (the readers) and ``vtkdec.DECFilters``
(the filters); all their names are here. ``operators`` (``piece_operators`` for
one rank's piece of a partitioned mesh), ``get_form``,
``set_form`` and ``form_info`` give numpy/scipy access to the operators and
stored forms (see ``vtkdec._forms``); ``vtkdec.meshes`` builds test meshes.
"""
from .DECCore import *  # noqa: F401,F403
from .DECIO import *  # noqa: F401,F403
from .DECFilters import *  # noqa: F401,F403
from ._forms import operators, VolumeOperators, piece_operators, get_form, set_form, form_info  # noqa: F401
from . import meshes  # noqa: F401
