<ServerManagerConfiguration>
  <!-- DECVolumeTopology (vtkDECVolumeTopology). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeTopology"
                 class="vtkDECVolumeTopology"
                 label="DEC Volume Topology">
      <Documentation long_help="Analyse a grid of tetrahedra: counts, Euler characteristic, components, boundary components and Betti numbers b0..b3."
                     short_help="Topology report of a grid of tetrahedra.">
        The DEC Volume Topology filter tells what a grid of tetrahedra is
        before a DEC volume operator is trusted on it. The output is the input
        with arrays added. Field data, one value each, listed in the
        Information panel: EulerCharacteristic (V - E + F - T), BettiNumbers
        (b0, b1, b2, b3 over the rationals, exact: components, tunnels,
        cavities, closed components; b0 - b1 + b2 - b3 equals the Euler
        characteristic), NumberOfComponents (connected through edges),
        BoundaryComponents (pieces of the boundary surface, the triangles of
        one tetrahedron), NumberOfVertices (used by a tetrahedron),
        NumberOfIsolatedVertices, NumberOfEdges, NumberOfTriangles,
        NumberOfTetrahedra and NumberOfBoundaryTriangles. Point data:
        IsBoundaryVertex (1 on a corner of a boundary triangle) and
        ComponentId (-1 for points no tetrahedron uses). A ball gives Betti
        numbers 1 0 0 0, a cube with a tunnel 1 1 0 0, a cube with a cavity
        1 0 1 0. No metric is needed: zero-volume tetrahedra are counted.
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
          The grid to analyse; every cell must be a tetrahedron (use
          Tetrahedralize first). Points used by no tetrahedron are counted as
          isolated.
        </Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="MaximumRankWork"
                            command="SetMaximumRankWork"
                            number_of_elements="1"
                            default_values="100000000"
                            panel_visibility="advanced">
        <Documentation>
          Budget of elementary operations for the exact rank computation of
          the Betti numbers on what is left after the elementary collapses.
          When it is exceeded, the Betti numbers it could not finish are
          reported as -1 with a warning. Default 100000000 (about a second).
        </Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
