<ServerManagerConfiguration>
  <!-- DECDualMesh (vtkDECDualMesh). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECDualMesh"
                 class="vtkDECDualMesh"
                 label="DEC Dual Mesh">
      <Documentation long_help="Build the dual cell complex of a triangle mesh: one polygon per primal vertex."
                     short_help="Dual cells of a triangle mesh.">
        The DEC Dual Mesh filter turns the dual complex that the DEC operators
        use into geometry. Output cell i is the dual cell of input point i (so
        the output has one polygon per input point and cell ids are primal
        vertex ids): the cycle edge midpoint, triangle center, edge midpoint,
        ... around the vertex, closed through the vertex itself at a boundary.
        The triangle centers are the dual vertices of the chosen Dual Type.
        The cell array "DualArea" holds each cell's area, the diagonal of the
        Hodge star *0 (signed for the circumcentric dual, where the polygon
        folds over an obtuse triangle). Point data of the input becomes cell
        data of the dual cells, so a primal 0-form is shown as the dual
        2-form it is; triangle cell data (a 2-form or a dual 0-form) becomes
        point data on the triangle centers; field data, "DECEdges" and the
        1-forms included, is passed. With Output Dual Edges the cells are the
        dual edges instead (see that property). The input must consist of
        triangles; use Triangulate first.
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
          The triangle mesh (vtkPolyData whose polys are triangles) whose dual
          complex is built. Vertices and lines are ignored.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Incentric" />
        </EnumerationDomain>
        <Documentation>
          Where the dual vertex of each triangle sits. Barycentric (default)
          always lies inside its triangle (each vertex gets one third of each
          adjacent triangle), so every dual area is positive and no cell folds,
          on any mesh. Circumcentric gives the Voronoi dual of the classical DEC
          (orthogonal to the primal edges, the dual of the default Hodge star);
          on obtuse triangles, common on real meshes, the circumcenter lies
          outside and areas become signed, with folded cells. Incentric also
          always lies inside.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputDualEdges"
                         command="SetOutputDualEdges"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the dual edges instead of the dual cells: polyline e (in
          DECEdges order) runs from the center of one triangle of edge e
          through its midpoint to the center of the other (one half at a
          boundary edge), turned by +90 degrees from e about the normal. Every
          field array with one tuple per edge (a primal or dual 1-form) becomes
          cell data of the lines, and the cell array "DualLength" holds the
          dual edge lengths (signed for Circumcentric). Default off: one
          polygon per primal vertex.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
