<ServerManagerConfiguration>
  <!--
    Mesh analysis: DEC Topology (counts, components, genus, Betti numbers,
    manifoldness, orientation, triangle and edge quality) and DEC Edge Mesh
    (the edges as line cells, so that 1-forms and other per-edge field arrays
    can be shown in a render view). Both in the Filters > DEC menu.
  -->
  <ProxyGroup name="filters">

    <!-- ================================================================== -->
    <SourceProxy name="DECTopology"
                 class="vtkDECTopology"
                 label="DEC Topology">
      <Documentation long_help="Analyse a triangle mesh: Euler characteristic, components, boundary loops, genus, Betti numbers, manifoldness, orientability, triangle and edge quality."
                     short_help="Topology and quality report of a triangle mesh.">
        The DEC Topology filter tells what a triangle mesh is before any DEC
        operator is trusted on it. The output is the input with arrays added.
        Field data, one value each, listed in the Information panel:
        NumberOfVertices (vertices used by a triangle), NumberOfEdges,
        NumberOfTriangles, EulerCharacteristic (V - E + F),
        NumberOfComponents (connected through edges, so a bow-tie vertex joins
        its pieces), BoundaryLoops, Genus (the sum over components of
        (2 - chi - b) / 2; -1 when the mesh is not manifold or not
        orientable), BettiNumbers (b0, b1, b2 over the rationals, exact, equal
        to what the ranks of d0 and d1 give), IsManifold, IsOrientable
        (decided from the connectivity, whatever the stored vertex order),
        IsConsistentlyOriented (no two triangles run an edge the same way),
        MeanValence, counts of isolated points, boundary, non-manifold and
        orientation-conflict edges, non-manifold vertices, zero-area, obtuse
        triangles and non-Delaunay edges, AngleRange (smallest and largest
        corner angle over all triangles, zero-area ones included), and Summary, a
        human-readable text of all this. Point data: Valence, IsRegular
        (valence 6 inside, 4 on the boundary), IsBoundary, IsNonManifold (more
        than one fan of triangles, or on an edge with more than two),
        ComponentId. Triangle cell data: IsObtuse, IsWellCentered (all angles
        below 90 degrees), MinimumAngle, MaximumAngle (degrees), Area,
        ComponentId. Per-edge field arrays (one tuple per edge, DECEdges
        order; show them with DEC Edge Mesh): EdgeIsBoundary,
        EdgeIsNonManifold, EdgeIsOrientationConflict, CotanWeight ((cot a +
        cot b) / 2, the circumcentric Hodge star *1), CotanWeightSign (-1, 0,
        +1) and EdgeIsLocallyDelaunay (opposite angles summing to at most 180
        degrees, at most 90 on the boundary). Zero-area triangles are
        analysed, with a warning; their edges get cotan weight 0.
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The triangle mesh to analyse (vtkPolyData whose polys are
          triangles; use Triangulate first). Vertices and lines are ignored;
          points used by no triangle are counted as isolated.
        </Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="MaximumRankWork"
                            command="SetMaximumRankWork"
                            number_of_elements="1"
                            default_values="100000000"
                            panel_visibility="advanced">
        <Documentation>
          Budget of elementary operations for the exact rank computation that
          the Betti numbers need where triangles meet at non-manifold edges
          (surfaces need none). When it is exceeded, b1 and b2 are reported as
          -1 with a warning. Default 100000000 (about a second).
        </Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="DECEdgeMesh"
                 class="vtkDECEdgeMesh"
                 label="DEC Edge Mesh">
      <Documentation long_help="Turn the edges of a triangle mesh into line cells carrying every per-edge field array (1-forms) as cell data."
                     short_help="Edges as lines, colored by 1-forms.">
        The DEC Edge Mesh filter makes the edges of a triangle mesh visible:
        cell e of the output is edge e of the "DECEdges" table, the line
        (i, j) with i &lt; j, so every field array with one tuple per edge (a
        primal or dual 1-form, or the edge arrays of DEC Topology) becomes
        cell data of the lines and can be used for coloring. The points and
        point data are the input's; the cell array EdgeKind is 0 on primal
        edges and 1 on dual edges, EdgeId gives the edge of each cell. With
        Include Dual Edges, the dual edges are appended (see that property).
        The input must consist of triangles; use Triangulate first.
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The triangle mesh whose edges, and the field arrays with one tuple
          per edge, are shown.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="IncludeDualEdges"
                         command="SetIncludeDualEdges"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the dual edges, after the E primal ones: cell E + e is
          the dual edge of edge e, the polyline from the dual vertex of one
          triangle of e through the midpoint of e to the dual vertex of the
          other (one half at a boundary edge), as DEC Dual Mesh draws it. The
          per-edge arrays are repeated on the dual copy, so a dual 1-form can
          be shown on its dual edges (select with EdgeKind, e.g. Threshold).
          An edge with more than two triangles adds one segment per further
          triangle at the end. The points are then the input points, the
          dual vertices and the edge midpoints, with point data averaged from
          the triangle's or edge's vertices. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Incentric" />
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="IncludeDualEdges"
                                   value="1" />
        </Hints>
        <Documentation>
          Where the dual vertex of each triangle sits, for the dual edges:
          Circumcentric (default, the dual of the classical DEC Hodge star;
          needs triangles of positive area), Barycentric or Incentric.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
