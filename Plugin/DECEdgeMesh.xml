<ServerManagerConfiguration>
  <!-- DECEdgeMesh (vtkDECEdgeMesh). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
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
          <DataType value="vtkDataSet" />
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
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
