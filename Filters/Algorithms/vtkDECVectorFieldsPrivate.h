// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECVectorFieldsPrivate.h
 * @brief  private helpers of the vector calculus filters (vtkDECSharp,
 *         vtkDECFlat, vtkDECGradient, vtkDECDivergence, vtkDECCurl)
 *
 * Not wrapped. Vector fields are Eigen matrices with 3 columns (x, y, z), one
 * row per triangle ("cell vectors", constant on each triangle) or per vertex
 * ("point vectors", linear along each edge). 1-forms are E values in DECEdges
 * order, edge e = (i, j), i < j, oriented i -> j. Everything here is one pass
 * over the triangles or edges (linear in the mesh size).
 *
 * Triangle t = (a, b, c) (corners 0, 1, 2, as stored) has the normal
 * n_t = (p_b - p_a) x (p_c - p_a) (length twice the area; the unit normal
 * follows the stored orientation) and the barycentric coordinate gradients
 * grad l_k = n_t x (p_{k+2} - p_{k+1}) / |n_t|^2 (tangent to t, length
 * 1 / height at k, pointing from the opposite edge towards corner k).
 */

#ifndef vtkDECVectorFieldsPrivate_h
#define vtkDECVectorFieldsPrivate_h

#include "vtkDECComplexPrivate.h"
#include "vtkDECFilterUtilities.h"

#include <Eigen/Dense>

#include <string>

class vtkAlgorithm;

namespace vtkDECVectorFields
{
using Field = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// Where the vector filters put (or read) vectors.
enum Location
{
  TRIANGLES = 0,
  VERTICES = 1,
  BOTH = 2
};

/// grad l_k of triangle t: 9 values (corner 0 xyz, corner 1 xyz, corner 2 xyz).
void BarycentricGradients(const vtkDECComplexPrivate& core, vtkIdType t, double grad[9]);

/// Unnormalized normal (p_b - p_a) x (p_c - p_a) of triangle t, at unit scale
/// (divided by the square of vtkDECComplexPrivate::LengthScale, so it never
/// overflows); its direction and the ratios of its length between triangles
/// (area weights) are those of the mesh.
Eigen::Vector3d TriangleNormal(const vtkDECComplexPrivate& core, vtkIdType t);

/// Unit vertex normals: the area-weighted sum of the triangle normals,
/// normalized (0 where the sum vanishes, e.g. at isolated points).
Field VertexNormals(const vtkDECComplexPrivate& core);

/**
 * Whitney sharp at the barycenters: for each triangle,
 * X_t = sum over its edges e = (i, j) of w_e (grad l_j - grad l_i) / 3, the
 * value at the barycenter of the Whitney interpolant
 * sum w_e (l_i grad l_j - l_j grad l_i). `oneForm` has E entries.
 */
Field SharpTriangles(const vtkDECComplexPrivate& core, const Eigen::VectorXd& oneForm);

/// Per-triangle gradient of a 0-form: sum_k u_k grad l_k (= SharpTriangles(d0 u)).
Field GradientTriangles(const vtkDECComplexPrivate& core, const Eigen::VectorXd& u);

/**
 * Per-vertex average of cell vectors, weighted by the triangle areas (not
 * projected: on a curved mesh the result may leave the tangent plane by
 * O(h * curvature)). Points used by no triangle get 0.
 */
Field TrianglesToVertices(vtkDECComplexPrivate& core, const Field& cellVectors);

/// Flat of point vectors: w_e = (X_i + X_j) / 2 . (p_j - p_i), the exact line
/// integral of the linear interpolant of X along e.
Eigen::VectorXd FlatFromVertices(const vtkDECComplexPrivate& core, const Field& pointVectors);

/// Flat of cell vectors: w_e = mean over the triangles t of e of X_t . (p_j - p_i).
Eigen::VectorXd FlatFromTriangles(const vtkDECComplexPrivate& core, const Field& cellVectors);

/// Rotation by +90 degrees about unit normals: rows n x X (normals unnormalized
/// are normalized; a zero normal gives 0).
Field Rotate(const Field& normals, const Field& vectors);

/// Unit normals of all triangles (rows).
Field TriangleUnitNormals(const vtkDECComplexPrivate& core);

/// -d0^T *1 w: the integrated (weak) divergence of the 1-form w over each
/// primal vertex's dual cell (a dual 2-form). starType: vtkDECComplex dual type
/// of *1 (Circumcentric for the cotan weights, Barycentric for the original
/// library's operator).
Eigen::VectorXd WeakDivergence(vtkDECComplexPrivate& core, const Eigen::VectorXd& oneForm, int starType);

/**
 * Divide a dual 2-form by the lumped mass chosen like vtkDECLaplacian's Mass
 * (0 barycentric, 1 circumcentric, 2 mixed), in place. Vertices with a
 * non-positive mass get 0; returns how many referenced vertices that hit and
 * the first one in `first`.
 */
vtkIdType DivideByMass(vtkDECComplexPrivate& core, int mass, Eigen::VectorXd& values, vtkIdType& first);

/// Store vectors (3 columns) like utils::StoreForm, without the form keys (a
/// vector field is not a form); the active vectors of its attributes.
void StoreVectors(vtkPolyData* output, vtkDECComplex* complex, vtkDECFilterUtilities::Element where,
  const Field& values, const std::string& name);

/// Store per-triangle vectors at `location` (vtkDECOptions::Triangles, Vertices
/// or Both): on the triangles as they are, on the vertices area-averaged
/// (TrianglesToVertices).
void StoreVectorsAt(vtkPolyData* output, vtkDECComplex* complex, vtkDECComplexPrivate& core,
  const Field& cells, int location, const std::string& name);

/// Error (through `self`) when the array carries form keys other than
/// (degree, primal/dual); arrays without keys pass.
bool RequireFormKind(vtkAlgorithm* self, vtkDataArray* array, int degree, bool dual, const char* operation);

/**
 * The flat of the selected vector field (point or cell vectors, 3 components),
 * for vtkDECFlat, vtkDECDivergence and vtkDECCurl. When `rotate`, X is first
 * turned by +90 degrees about the unit normals (triangle normals for cell
 * vectors, area-weighted vertex normals for point vectors). False with an
 * error through `self` for a field data array or a wrong number of components.
 */
bool FlatOfSelected(vtkAlgorithm* self, vtkDECComplexPrivate& core,
  const vtkDECFilterUtilities::InputForm& form, bool rotate, const char* operation,
  Eigen::VectorXd& oneForm);

/// Error (through `self`) unless the array has `components` components.
bool RequireComponents(vtkAlgorithm* self, int have, int components, const char* operation);
}

#endif
// VTK-HeaderTest-Exclude: vtkDECVectorFieldsPrivate.h
