"""vtkDEC: Discrete Exterior Calculus filters for VTK and ParaView."""
from .DECFilters import *  # noqa: F401,F403
