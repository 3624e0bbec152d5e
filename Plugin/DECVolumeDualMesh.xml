<ServerManagerConfiguration>
  <!-- DECVolumeDualMesh (vtkDECVolumeDualMesh). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeDualMesh"
                 class="vtkDECVolumeDualMesh"
                 label="DEC Volume Dual Mesh">
      <Documentation long_help="Build the dual graph of a grid of tetrahedra: a point per tetrahedron (and per boundary triangle), a line per triangle."
                     short_help="Dual vertices and dual edges of a volume.">
        The DEC Volume Dual Mesh filter draws the dual graph that the volume
        Hodge star *2 measures: one point per tetrahedron (its centroid or
        circumcenter, point id = tetrahedron id), one point per boundary
        triangle (its center), and one line per triangle (DECTriangles order)
        joining the dual vertices of its two tetrahedra, or its tetrahedron's
        to its own center on the boundary. Each line runs from the
        tetrahedron where the triangle has sign -1 in the boundary to the one
        where it has sign +1. Cell data: DualEdgeLength (*2 times the
        triangle's area, signed for the circumcentric dual; for the
        barycentric dual the bent length through the triangle's centroid),
        TriangleId, and every field array with one tuple per triangle. Point
        data: TetrahedronId (-1 at the boundary centers) and every cell array
        of the input (0 at the boundary centers). A triangle of more than two
        tetrahedra gets the line of its first two, with a warning. The grid
        must have no zero-volume tetrahedron.
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          The grid of tetrahedra whose dual graph is built.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
        </EnumerationDomain>
        <Documentation>
          Where the dual vertices sit. Barycentric (default): the centroids,
          always inside their tetrahedra, every length positive. Circumcentric:
          the circumcenters, the dual of the DEC identities; each line is then
          exactly the dual edge, normal to its triangle, and its signed length
          is negative where a circumcenter lies beyond the triangle. The
          incentric dual of the surface filter is defined on surfaces only.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
