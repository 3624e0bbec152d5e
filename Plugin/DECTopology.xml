<ServerManagerConfiguration>
  <!-- DECTopology (vtkDECTopology). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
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
          <DataType value="vtkDataSet" />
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
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Summary" index="1">
        <Documentation>
          A table, one row per quantity (Euler characteristic, components,
          boundary loops, genus, Betti numbers b0 b1 b2, counts of defects,
          angle range...): ParaView shows it in a spreadsheet view.
        </Documentation>
      </OutputPort>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
