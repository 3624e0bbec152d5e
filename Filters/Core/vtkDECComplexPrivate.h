// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECComplexPrivate
 * @brief   C++ core of vtkDECComplex: tables, lazily cached geometry, Eigen operators
 *
 * Private to the DEC::Filters module (not wrapped). Every quantity is computed
 * on first request and cached; each accessor asks for what it depends on.
 * Element-first plural names follow geometry-central (EdgeLengths,
 * VertexDualAreas). The conventions are stated once in docs/conventions.md.
 */

#ifndef vtkDECComplexPrivate_h
#define vtkDECComplexPrivate_h

#include "DECCoreModule.h" // For export macro

#include "vtkType.h"
#include "vtkDECParallel.h" // For Prefetch

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

class vtkPoints;
class vtkPolyData;
class vtkUnstructuredGrid;
class vtkDECIntrinsicTriangulation;

/// The corner pairs of the six edges of a tetrahedron, the order of TetrahedronEdges().
inline constexpr int vtkDECTetrahedronEdgePairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 },
  { 1, 2 }, { 1, 3 }, { 2, 3 } };

class DECCORE_EXPORT vtkDECComplexPrivate
{
public:
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  using Vector = Eigen::VectorXd;
  using Triplet = Eigen::Triplet<double, int>;

  /// Read triangles and points; false with `error` set on invalid input.
  bool Build(vtkPolyData* mesh, std::string& error);
  /// Forget everything (an empty complex).
  void Reset();
  /// Copy NumberOfVertices points and set the length scale; false (with `error`) on NaN/Inf.
  bool ReadPoints(vtkPoints* points, std::string& error);
  /// Edges, incidences and the vertex flags from Triangles (called by Build).
  /// The sort runs on 32-bit entries when 6F and V fit in them, else on 64-bit ones;
  /// `wideIndices` forces the latter (the tables are the same: the tests compare them).
  /// `scratch` (optional, `scratchBytes` long) is memory the caller no longer needs, used for
  /// the sort when it is large enough (the volume build hands over its face buffer: no fresh
  /// pages to fault in).
  void BuildEdges(bool wideIndices = false, void* scratch = nullptr, std::size_t scratchBytes = 0);

  // ---- topology (filled by Build) -------------------------------------
  vtkIdType NumberOfVertices = 0;
  vtkIdType CellOffset = 0; ///< cell id of triangle 0 (verts + lines)
  /**
   * The tables' index: 32 bits, as the operators' (Eigen's int), so the tables take half the
   * memory of vtkIdType ones; Build refuses a mesh whose ids or 3F do not fit.
   */
  using Index = std::int32_t;
  /// The complex's tables: tens of megabytes each at a million triangles, on huge pages.
  template <typename T>
  using Table = vtkDECParallel::LargeVector<T>;
  Table<std::array<Index, 3>> Triangles;
  Table<std::array<Index, 2>> Edges;         ///< (i < j), sorted
  Table<std::array<Index, 3>> TriangleEdges; ///< edge k is opposite corner k
  Table<std::array<signed char, 3>> TriangleEdgeSigns;
  Table<Index> EdgeTriangleOffsets{ 0 }; ///< CSR: triangles of edge e
  Table<Index> EdgeTriangles;            ///< triangle ids
  /// 1 where two of the edge's triangles cross it the same way (see MeshDefects()).
  Table<unsigned char> EdgeHasOrientationConflict;
  Table<double> Points;                 ///< 3V coordinates
  Table<unsigned char> VertexIsReferenced;
  Table<unsigned char> VertexIsBoundary;
  vtkIdType NumberOfReferencedVertices = 0;
  vtkIdType NumberOfBoundaryEdges = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType FirstNonManifoldEdge = -1;

  vtkIdType NumberOfEdges() const { return static_cast<vtkIdType>(this->Edges.size()); }
  vtkIdType NumberOfTriangles() const { return static_cast<vtkIdType>(this->Triangles.size()); }
  vtkIdType EdgeDegree(vtkIdType e) const
  {
    return this->EdgeTriangleOffsets[e + 1] - this->EdgeTriangleOffsets[e];
  }
  const double* Point(vtkIdType v) const { return this->Points.data() + 3 * v; }
  /// Position k (0, 1 or 2) of edge e in triangle t: edge k is opposite corner k (e must be an edge of t).
  int EdgeSlot(vtkIdType t, vtkIdType e) const
  {
    const auto& te = this->TriangleEdges[t];
    return te[0] == e ? 0 : (te[1] == e ? 1 : 2);
  }
  /// +1 where edge e = (i, j) runs i -> j along triangle t's orientation, -1 where it runs j -> i.
  int EdgeSign(vtkIdType t, vtkIdType e) const
  {
    return this->TriangleEdgeSigns[t][this->EdgeSlot(t, e)];
  }
  /// Position k (0, 1 or 2) of vertex v in triangle t (v must be a corner of t).
  int CornerSlot(vtkIdType t, vtkIdType v) const
  {
    const auto& tri = this->Triangles[t];
    return tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
  }

  /**
   * The mesh scale: a power of two within a factor 2 of the largest extent of
   * the points' bounding box (1 for an empty or one-point mesh), and its
   * inverse. Metric quantities are computed from coordinate differences
   * divided by it (exact, a power of two), so no square, cross product or
   * product of lengths under- or overflows at any scale, and the results are
   * the same, bit for bit, as at unit scale, multiplied by the right power of
   * the scale. See UnitDifference().
   */
  double LengthScale = 1.0;
  double InverseLengthScale = 1.0;

  /// (b - a) / LengthScale for two points given by their coordinates (exact).
  void UnitDifference(const double* a, const double* b, double r[3]) const
  {
    r[0] = (b[0] - a[0]) * this->InverseLengthScale;
    r[1] = (b[1] - a[1]) * this->InverseLengthScale;
    r[2] = (b[2] - a[2]) * this->InverseLengthScale;
  }
  /// Prefetch (vtkDECParallel::Prefetch) the points of triangle t if t < end.
  void PrefetchTrianglePoints(vtkIdType t, vtkIdType end) const
  {
    if (t < end)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->PrefetchPoint(this->Triangles[t][k]);
      }
    }
  }
  /// Prefetch what a scatter over triangle t (if it exists) reads per edge and writes per corner.
  void PrefetchCornerScatter(vtkIdType t, const double* perEdge, const double* perVertex) const
  {
    if (t < this->NumberOfTriangles())
    {
      for (int k = 0; k < 3; ++k)
      {
        if (perEdge)
        {
          vtkDECParallel::Prefetch(perEdge + this->TriangleEdges[t][k]);
        }
        if (perVertex)
        {
          vtkDECParallel::Prefetch(perVertex + this->Triangles[t][k]);
        }
      }
    }
  }
  void PrefetchPoint(vtkIdType v) const
  {
    const double* p = this->Points.data() + 3 * static_cast<std::size_t>(v);
    vtkDECParallel::Prefetch(p);
    vtkDECParallel::Prefetch(p + 2); // a point may straddle two cache lines
  }
  /// Distance between two positions, computed at unit scale (no overflow).
  double Distance(const double* a, const double* b) const;
  /// Area of the triangle (a, b, c) of positions, computed at unit scale.
  double TriangleArea(const double* a, const double* b, const double* c) const;

  /// Number of boundary loops (components of the boundary-edge graph).
  vtkIdType NumberOfBoundaryLoops();

  /**
   * Connected component of each vertex, connected through edges (so a bow-tie
   * vertex joins its pieces), numbered 0, 1, ... in the order of their smallest
   * vertex id; -1 for isolated points. Union-find, near-linear.
   */
  const std::vector<vtkIdType>& VertexComponents();
  /// Number of connected components (isolated points are not components).
  vtkIdType NumberOfComponents();

  /// What makes a mesh less than a clean oriented 2-manifold (one lazy pass).
  struct Defects
  {
    vtkIdType NonManifoldVertices = 0; ///< bow ties: more than one fan of triangles
    vtkIdType FirstNonManifoldVertex = -1;
    vtkIdType OrientationConflicts = 0; ///< edges two triangles cross the same way
    vtkIdType FirstOrientationConflict = -1;
    vtkIdType NonOrientableComponents = 0; ///< no choice of orientation is consistent
    vtkIdType FirstNonOrientableTriangle = -1;
    vtkIdType DuplicateTriangles = 0; ///< same vertex set as another triangle
    vtkIdType FirstDuplicateTriangle = -1;
    /**
     * Referenced points at exactly the position of another referenced point.
     * Counted only when the triangles are pieces of one or two (components >= F / 2,
     * F >= 16), the mark of an unwelded soup; 0 otherwise.
     */
    vtkIdType CoincidentPoints = 0;
    vtkIdType ReferencedPoints = 0;
    /// An unwelded soup: most triangles their own component and half the points coincide.
    bool IsUnweldedSoup() const
    {
      return this->ReferencedPoints > 0 && 2 * this->CoincidentPoints >= this->ReferencedPoints;
    }
    std::vector<unsigned char> VertexIsNonManifold;
    // (per edge: the complex's own EdgeHasOrientationConflict, made with its edges)
    std::vector<unsigned char> ComponentIsOrientable; ///< by VertexComponents() id
  };
  const Defects& MeshDefects();

  // ---- volume: the complex of a tetrahedral grid (BuildVolume) --------
  /**
   * Read the tetrahedra and points of a grid; false with `error` on invalid
   * input (a cell that is not a tetrahedron, an out-of-range or repeated point
   * id, a non-finite point). The triangles are then every distinct face of the
   * tetrahedra as (i < j < k), sorted lexicographically, and the edges are built
   * from them as for a surface (BuildEdges), so d0 and d1 are the surface code's.
   * Dimension becomes 3. O(T) time and memory: counting sorts, no search.
   */
  bool BuildVolume(vtkUnstructuredGrid* grid, std::string& error);
  /// 2 for a triangle mesh (Build), 3 for a tetrahedral grid (BuildVolume).
  int Dimension = 2;
  std::vector<std::array<Index, 4>> Tetrahedra;           ///< the grid's cells, in order
  std::vector<std::array<Index, 4>> TetrahedronTriangles; ///< triangle k is opposite corner k
  /// Row of d2: the sign of triangle k in the boundary of the tetrahedron,
  /// (-1)^k times the parity of the sort of the other three corners.
  std::vector<std::array<signed char, 4>> TetrahedronTriangleSigns;
  std::vector<Index> TriangleTetrahedronOffsets{ 0 }; ///< CSR: tetrahedra of triangle f
  std::vector<Index> TriangleTetrahedra;              ///< tetrahedron ids, ascending
  std::vector<unsigned char> TriangleIsBoundary;      ///< 1 where one tetrahedron has f
  std::vector<unsigned char> EdgeIsBoundary;          ///< 1 on the edges of those
  vtkIdType NumberOfBoundaryTriangles = 0;
  vtkIdType NumberOfNonManifoldTriangles = 0; ///< more than two tetrahedra
  vtkIdType FirstNonManifoldTriangle = -1;
  /// Interior triangles whose two tetrahedra induce the same orientation on them.
  vtkIdType NumberOfOrientationConflictTriangles = 0;
  vtkIdType FirstOrientationConflictTriangle = -1;

  vtkIdType NumberOfTetrahedra() const { return static_cast<vtkIdType>(this->Tetrahedra.size()); }
  vtkIdType TriangleDegree(vtkIdType f) const
  {
    return this->TriangleTetrahedronOffsets[f + 1] - this->TriangleTetrahedronOffsets[f];
  }
  /// The sign of triangle f in the boundary of tetrahedron t, its entry of d2 (f must be a face of t).
  int TriangleSign(vtkIdType t, vtkIdType f) const
  {
    const auto& faces = this->TetrahedronTriangles[t];
    const int k = faces[0] == f ? 0 : (faces[1] == f ? 1 : (faces[2] == f ? 2 : 3));
    return this->TetrahedronTriangleSigns[t][k];
  }
  /**
   * The six edges of tetrahedron t in the order of its corner pairs
   * (0,1), (0,2), (0,3), (1,2), (1,3), (2,3) (vtkDECTetrahedronEdgePairs).
   */
  void TetrahedronEdges(vtkIdType t, Index edges[6]) const
  {
    const auto& table = this->TetrahedronEdgeTable[t];
    std::copy(table.begin(), table.end(), edges);
  }
  /// TetrahedronEdges of every tetrahedron (filled by BuildVolume).
  std::vector<std::array<Index, 6>> TetrahedronEdgeTable;
  /**
   * Gradients of the barycentric coordinates of tetrahedron t, computed at unit scale (the
   * real gradients are g / LengthScale). Returns det(b - a, c - a, d - a) at unit scale, six
   * times the signed volume over LengthScale^3.
   */
  double TetrahedronUnitGradients(vtkIdType t, double g[4][3]) const;
  /// Signed volume of each tetrahedron, det(b - a, c - a, d - a) / 6: positive when right-handed.
  const std::vector<double>& TetrahedronVolumes();
  /// Tetrahedra whose volume is zero relative to their longest edge (no metric), and the first.
  vtkIdType NumberOfDegenerateTetrahedra();
  vtkIdType FirstDegenerateTetrahedron();
  /// Tetrahedra with a negative signed volume (left-handed vertex order), and the first.
  vtkIdType NumberOfInvertedTetrahedra();
  vtkIdType FirstInvertedTetrahedron();
  /**
   * The diagonal Hodge stars of the volume complex (docs/conventions.md, "Volumes"):
   * degree 0 the dual cell volume of each vertex, 1 the dual face area over the
   * edge length, 2 the dual edge length over the triangle area, 3 one over the
   * (unsigned) tetrahedron volume. Circumcentric ones are signed: the *1 of
   * d0^T *1 d0 is then the P1 finite-element stiffness, exactly.
   */
  const std::vector<double>& VolumeStar(int degree, int dualType);
  /// Dual vertex of each tetrahedron (centroid or circumcenter), 3T coordinates.
  const std::vector<double>& TetrahedronDualPoints(int dualType);
  /// T x F exterior derivative on 2-forms (d2 = boundary3^T), d2 d1 = 0 exactly.
  const SparseMatrix& D2();

  // ---- geometry (lazy) ------------------------------------------------
  const std::vector<double>& EdgeLengths();
  const std::vector<double>& TriangleAreas();
  /// Interior angle at corner k of triangle t: index 3t + k.
  const std::vector<double>& CornerAngles();
  /// Cotangent of the angle at corner k (opposite edge k): index 3t + k.
  const std::vector<double>& CornerCotangents();
  /**
   * Angle defect of each vertex: 2 pi - sum of its angles - (pi/2) sum over its
   * edges of (2 - triangles at the edge), i.e. 2 pi - sum at interior vertices
   * and pi - sum at ordinary boundary vertices; its sum is exactly 2 pi chi on
   * every triangle mesh. 0 at isolated points.
   */
  const std::vector<double>& VertexAngleDefects();
  /**
   * The intrinsic Delaunay triangulation of the mesh (vtkDECIntrinsicTriangulation.h),
   * flipped once on first request and shared by every filter that asks
   * (Laplacian, heat, Poisson, geodesics).
   */
  std::shared_ptr<const vtkDECIntrinsicTriangulation> IntrinsicDelaunayTriangulation();
  /// The mesh's own triangulation in the same form (no flip), kept like the intrinsic one.
  std::shared_ptr<const vtkDECIntrinsicTriangulation> PlainTriangulation();
  /// IntrinsicDelaunayTriangulation() when `intrinsicDelaunay`, else PlainTriangulation().
  std::shared_ptr<const vtkDECIntrinsicTriangulation> Triangulation(bool intrinsicDelaunay)
  {
    return intrinsicDelaunay ? this->IntrinsicDelaunayTriangulation() : this->PlainTriangulation();
  }
  /// Triangles whose area is zero relative to their longest edge.
  vtkIdType NumberOfDegenerateTriangles();
  vtkIdType FirstDegenerateTriangle();
  /// Per triangle: 1 where NumberOfDegenerateTriangles() counts it (zero area).
  const std::vector<unsigned char>& TriangleIsDegenerate();

  /// 3F coordinates of the dual vertex of each triangle.
  const std::vector<double>& TriangleDualPoints(int dualType);
  /// The dual vertex of triangle t alone (what TriangleDualPoints holds for it), uncached.
  void TriangleDualPoint(vtkIdType t, int dualType, double center[3]) const;
  /// Length of the dual edge (signed for Circumcentric).
  const std::vector<double>& EdgeDualLengths(int dualType);
  /// Area of the dual cell of each vertex (signed for Circumcentric).
  const std::vector<double>& VertexDualAreas(int dualType);
  /// Meyer et al. 2003 mixed area: Voronoi, clamped on obtuse triangles.
  const std::vector<double>& VertexMixedAreas();

  /// Diagonals of the Hodge stars.
  Vector Star0(int dualType);
  Vector Star1(int dualType);
  Vector Star2();

  // ---- operators (lazy) -----------------------------------------------
  const SparseMatrix& D0();
  const SparseMatrix& D1();
  /// K = d0^T diag(w) d0 assembled from edge weights w (positive semi-definite
  /// when w >= 0). The analyst's-sign Laplacian is -K.
  SparseMatrix Stiffness(const Vector& edgeWeights) const;

private:
  std::recursive_mutex Mutex; // lazy caches may be filled from several filters
  std::vector<double> EdgeLengthsCache, TriangleAreasCache, CornerAnglesCache,
    CornerCotangentsCache, MixedAreasCache;
  std::array<std::vector<double>, 3> DualPointsCache, DualLengthsCache, DualAreasCache;
  std::unique_ptr<SparseMatrix> D0Cache, D1Cache, D2Cache;
  std::vector<double> VolumesCache;
  std::array<std::array<std::vector<double>, 4>, 2> VolumeStarCache; // [dualType][degree]
  std::array<std::vector<double>, 2> TetrahedronDualPointsCache;
  vtkIdType DegenerateTetrahedra = -1, FirstDegenerateTet = -1;
  vtkIdType InvertedTetrahedra = -1, FirstInvertedTet = -1;
  void ResetVolume();
  std::unique_ptr<Defects> DefectsCache;
  std::vector<double> AngleDefectsCache;
  std::shared_ptr<const vtkDECIntrinsicTriangulation> IntrinsicCache;
  std::shared_ptr<const vtkDECIntrinsicTriangulation> PlainCache;
  vtkIdType DegenerateCount = -1;
  vtkIdType FirstDegenerate = -1;
  vtkIdType BoundaryLoops = -1;
  std::vector<vtkIdType> ComponentsCache;
  vtkIdType ComponentCount = -1;
  std::vector<unsigned char> DegenerateFlagsCache;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECComplexPrivate.h
