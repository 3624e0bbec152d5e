<ServerManagerConfiguration>
  <!-- DECPrepareMesh (vtkDECPrepareMesh). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECPrepareMesh"
                 class="vtkDECPrepareMesh"
                 label="DEC Prepare Mesh">
      <Documentation long_help="Make a surface mesh DEC-ready: triangulate, merge coincident points, remove degenerate, duplicate and unused elements, split non-manifold edges and vertices, orient consistently."
                     short_help="Triangulate, weld, clean, split and orient a surface mesh.">
        The DEC Prepare Mesh filter repairs what commercial and scanned meshes
        usually bring along before the DEC filters see them. In order, each
        step optional (all on by default): split triangle strips, quads (along
        the shorter diagonal) and polygons (ear clipping) into triangles;
        merge points closer than Tolerance (exactly coincident points by
        default: this welds an OBJ file read with texture coordinates on its v
        records, so texture seams do not become boundaries); remove triangles
        that repeat a point or have zero area; remove triangles on the same
        three points as an earlier one, in either winding; make the mesh a
        manifold by cutting it open along edges of more than two triangles
        and giving each fan of triangles at a point its own copy of the point
        (bow ties); orient every connected component consistently (from its
        first triangle; a non-orientable component is reported and left as it
        is); remove points no triangle uses (also those with NaN or infinite
        coordinates). Vertices and lines are dropped. The point array
        "DECInputPointId" gives the input point of each output point (the
        same for every copy of a split point), the field array
        "DECOutputPointIds" the output point of each input point (its first
        copy when split, -1 when removed), the cell array
        "DECInputCellId" the input cell of each triangle; input point and cell
        data are carried over. With point texture coordinates, the cell array
        "CornerTextureCoordinates" (u0 v0 u1 v1 u2 v2) keeps each corner's
        own coordinates across welded seams. Field arrays
        NumberOfTriangulatedPolygons, NumberOfFanTriangulationFallbacks,
        NumberOfMergedPoints, NumberOfRemovedUnusedPoints,
        NumberOfRemovedNonFinitePoints, NumberOfRemovedDegenerateTriangles,
        NumberOfRemovedDuplicateTriangles, NumberOfSplitEdges,
        NumberOfSplitVertices, NumberOfAddedPoints,
        NumberOfFlippedTriangles, NumberOfNonOrientableComponents and
        NumberOfRemovedVertsAndLines count what was done, and a warning
        summarises it unless the mesh was already clean.
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>
          Any surface mesh (vtkPolyData) with polygons or triangle strips.
          Points with NaN or infinite coordinates are refused when a polygon
          or strip uses them, and removed (with RemoveUnusedPoints) when none
          does. Apply Extract
          Surface first to other data sets.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="TriangulatePolygons"
                         command="SetTriangulatePolygons"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Split triangle strips, quads and larger polygons into triangles.
          Quads are split along the shorter diagonal (unless only the other
          one keeps a non-convex quad unfolded); polygons of five or more
          corners are ear-clipped in their plane, falling back to a fan from
          the first corner when that fails (counted). Default on. When off,
          polygons and strips are passed on as they are and the output is not
          a triangle mesh.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MergePoints"
                         command="SetMergePoints"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Merge points closer than Tolerance (relative to the bounding box
          diagonal) into the one with the smallest id, which keeps its position
          and point data. Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance"
                            command="SetTolerance"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range"
                           min="0.0"
                           max="1.0" />
        <Documentation>
          Merge distance as a fraction of the diagonal of the input's bounding
          box. Default 0: only points with exactly equal coordinates are
          merged, which welds a mesh on the vertex records of its file without
          touching distinct vertices.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RemoveDegenerateTriangles"
                         command="SetRemoveDegenerateTriangles"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Remove triangles that use a point twice (after merging) or have zero
          area relative to their longest edge (2 A &lt;= 1e-12 l_max^2, the
          test by which the DEC filters refuse a mesh without a metric), and
          polygons of fewer than three points. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveDuplicateTriangles"
                         command="SetRemoveDuplicateTriangles"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Remove triangles on the same three points as an earlier triangle,
          whatever their order (so copies of opposite winding too). The first
          one is kept. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitNonManifold"
                         command="SetSplitNonManifold"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Make the mesh a manifold. Triangles are joined at a point only
          across edges of exactly two triangles, and each fan of joined
          triangles gets its own copy of the point (same position and point
          data): a bow-tie point gets one copy per fan, and the mesh is cut
          open along every edge of more than two triangles (two cubes sharing
          an edge become two closed cubes; three triangles on one edge become
          three separate triangles). Afterwards every edge has at most two
          triangles and every point one fan. A manifold mesh is left
          unchanged. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OrientConsistently"
                         command="SetOrientConsistently"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Flip triangles so that the two triangles of every manifold edge
          traverse it in opposite directions. Each connected component keeps
          the orientation of its lowest-numbered triangle (not necessarily the
          outward one); nothing is propagated across a non-manifold edge (there
          is none left when SplitNonManifold is on). A
          component that cannot be oriented (a Moebius strip) is counted and
          left as it is. Cell normals and primal 2-forms of flipped triangles
          change sign. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveUnusedPoints"
                         command="SetRemoveUnusedPoints"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Remove the points no output triangle uses and renumber the others in
          their input order (the copies made by SplitNonManifold after them).
          Points with NaN or infinite coordinates that no polygon or strip
          uses are removed this way, and refused when this is off. Default on.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
