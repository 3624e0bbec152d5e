<ServerManagerConfiguration>
  <!-- DECVolumeHodgeDecomposition (vtkDECVolumeHodgeDecomposition). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeHodgeDecomposition"
                 class="vtkDECVolumeHodgeDecomposition"
                 label="DEC Volume Hodge Decomposition">
      <Documentation long_help="Split a primal 1-form on a grid of tetrahedra into its exact, co-exact and harmonic parts (Hodge-Helmholtz decomposition), with absolute (tangential) or relative (normal) boundary conditions, and show each part as vectors."
                     short_help="Hodge decomposition of a 1-form in a volume.">
        The DEC Volume Hodge Decomposition filter writes a primal 1-form omega
        on a grid of tetrahedra (a field array with one tuple per edge,
        DECEdges order, e.g. the flat of a velocity field from DEC Volume
        Flat) as omega = d alpha + delta beta + h, three parts orthogonal in
        the *1 inner product. Absolute (default): alpha is free, the exact
        part solves d0^T *1 d0 alpha = d0^T *1 omega, the co-exact part
        *1^-1 d1^T *2 beta solves (*2 d1 *1^-1 d1^T *2 + d2^T *3 d2) beta =
        *2 d1 omega, and the harmonic part h (the rest) is closed, co-closed
        and tangent to the boundary; its space has dimension b1 (1 for a
        box with a tunnel). Relative: the potentials vanish on the boundary,
        the values of omega on the boundary edges belong to the co-exact
        part, h is zero on the boundary edges and normal to the boundary; its
        space has dimension b2 (1 for a box with a cavity). Outputs: field
        arrays Exact, Coexact, Harmonic (1-forms), CoexactPotential (the
        2-form beta, one tuple per triangle), point data ExactPotential
        (alpha); cell and point vectors ExactVectors, CoexactVectors,
        HarmonicVectors (the Whitney sharp of the first component, per
        tetrahedron and averaged at the points: show them with Glyph); the
        norms ExactNorm, CoexactNorm, HarmonicNorm; HarmonicDimension (b1 or
        b2), CoexactResidual (the relative residual of the co-exact solve),
        HodgeStarDualType and DECSolver.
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
        <InputArrayDomain name="input_array"
                          attribute_type="any" />
        <Documentation>
          The grid of tetrahedra carrying the 1-form as a field array with one
          tuple per edge.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list"
                         key_locations="vtkAbstractArray vtkDECComplex"
                         key_names="GUI_HIDE BOOKKEEPING"
                         key_strategies="reject_key reject_key"
                         input_domain_name="input_array"
                         data_type="VTK_DOUBLE VTK_FLOAT VTK_CHAR VTK_SIGNED_CHAR VTK_UNSIGNED_CHAR VTK_SHORT VTK_UNSIGNED_SHORT VTK_INT VTK_UNSIGNED_INT VTK_LONG VTK_LONG_LONG VTK_UNSIGNED_LONG_LONG">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The primal 1-form omega to decompose: a field array with one tuple
          per edge (DECEdges order). Point and cell arrays, 2-forms and dual
          forms are refused. Every component is decomposed on its own.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
        </EnumerationDomain>
        <Documentation>
          The dual of the Hodge stars *1 and *2. Barycentric (default): always
          positive, so the decomposition runs as asked on every grid.
          Circumcentric: the signed dual of the P1 stiffness; where *1 or *2
          has a non-positive entry (non-Delaunay grids) the filter warns and
          uses the Barycentric stars. The field array HodgeStarDualType names
          the one used.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryCondition"
                         command="SetBoundaryCondition"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Absolute" />
          <Entry value="1" text="Relative" />
        </EnumerationDomain>
        <Documentation>
          Absolute (default, tangential): free potentials; the harmonic part
          has no flux through the boundary and its space has dimension b1.
          Relative (normal): the potentials vanish on the boundary vertices
          and edges, the values of omega on the boundary edges go to the
          co-exact part, and the harmonic part is zero on the boundary edges;
          its space has dimension b2.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepFactorizations"
                         command="SetKeepFactorizations"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the two sparse factorizations between updates (default on) while the grid,
          the dual type and the boundary condition are unchanged, so that a new 1-form is
          decomposed without refactoring. Off releases them when the update ends.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Output" index="0" />
      <OutputPort name="Edges" index="1">
        <Documentation>
          The grid's edges (one line per edge, DECEdges order) with every
          1-form as cell data.
        </Documentation>
      </OutputPort>
      <OutputPort name="Triangles" index="2">
        <Documentation>
          The grid's triangles (DECTriangles order) with every 2-form
          (CoexactPotential) as cell data.
        </Documentation>
      </OutputPort>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
