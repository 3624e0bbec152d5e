"""Out-of-range properties are clamped with a warning, never silently (issue 7, item 8).

The setters are those of vtkDECPropertyRange.h (vtkDECSetClampedPropertyMacro);
the enum-coded ones (vtkDECSetEnumPropertyMacro) are in test_options.py.

Each clamped property of every DEC filter, set below and above its documented
range and to NaN: the value is clamped to the range (NaN keeps the old value)
and a warning names the property. The ranges are the ones the headers and the
ParaView help document, written out here.
"""

import math

import pytest

import vtkdec

import dectest

# (class, property, low, high); enum properties are integers. DualType, Mass and
# Formulation take the non-contiguous vtkDECOptions codes: test_options.py.
RANGES = [
    ("vtkDECCurl", "Location", 0, 1),
    ("vtkDECCurvature", "BoundaryHandling", 0, 3),
    ("vtkDECDeRham", "Degree", 0, 2),
    ("vtkDECDeRham", "QuadraturePoints", 1, 6),
    ("vtkDECGradient", "Location", 0, 2),
    ("vtkDECHeatSolve", "NumberOfSteps", 1, None),
    ("vtkDECHeatSolve", "Scheme", 0, 2),
    ("vtkDECHeatSolve", "BoundaryCondition", 0, 1),
    ("vtkDECHeatSolve", "LinearSolver", 0, 2),
    ("vtkDECPoissonSolve", "BoundaryCondition", 0, 1),
    ("vtkDECSharp", "Location", 0, 2),
    ("vtkDECGeodesicDistance", "BoundaryCondition", 0, 2),
]
DOUBLE_RANGES = [
    ("vtkDECHeatSolve", "Time", 0.0, None),
    ("vtkDECHeatSolve", "DiffusionCoefficient", 0.0, None),
    ("vtkDECCurvature", "ClampWarningTolerance", 0.0, None),
    ("vtkDECPrepareMesh", "Tolerance", 0.0, 1.0),
]


def set_and_capture(obj, prop, value):
    with dectest.capture_vtk_messages(obj) as messages:
        getattr(obj, "Set" + prop)(value)
    return getattr(obj, "Get" + prop)(), messages.warnings


@pytest.mark.parametrize("cls, prop, low, high", RANGES + DOUBLE_RANGES)
def test_out_of_range_property_is_clamped_with_a_warning(cls, prop, low, high):
    obj = getattr(vtkdec, cls)()
    below = low - 1
    value, warnings = set_and_capture(obj, prop, below)
    assert value == low
    assert len(warnings) == 1 and prop in warnings[0] and "range" in warnings[0], warnings
    if high is not None:
        value, warnings = set_and_capture(obj, prop, high + 7)
        assert value == high
        assert len(warnings) == 1 and prop in warnings[0], warnings
    # In range: no word.
    value, warnings = set_and_capture(obj, prop, low)
    assert value == low and not warnings


@pytest.mark.parametrize("cls, prop, low, high", DOUBLE_RANGES)
def test_nan_property_is_refused_with_a_warning(cls, prop, low, high):
    obj = getattr(vtkdec, cls)()
    before = getattr(obj, "Get" + prop)()
    value, warnings = set_and_capture(obj, prop, math.nan)
    assert value == before
    assert len(warnings) == 1 and "NaN" in warnings[0] and prop in warnings[0]


def test_heat_time_minus_one_is_not_silently_zero():
    heat = vtkdec.vtkDECHeatSolve()
    value, warnings = set_and_capture(heat, "Time", -1.0)
    assert value == 0.0 and warnings and "Time -1" in warnings[0]


def test_quadrature_points_0_and_100_are_clamped_with_a_warning():
    de_rham = vtkdec.vtkDECDeRham()
    value, warnings = set_and_capture(de_rham, "QuadraturePoints", 0)
    assert value == 1 and "QuadraturePoints 0" in warnings[0]
    value, warnings = set_and_capture(de_rham, "QuadraturePoints", 100)
    assert value == 6 and "QuadraturePoints 100" in warnings[0]
