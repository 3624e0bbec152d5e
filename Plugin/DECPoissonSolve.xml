<ServerManagerConfiguration>
  <!-- DECPoissonSolve (vtkDECPoissonSolve). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECPoissonSolve"
                 class="vtkDECPoissonSolve"
                 label="DEC Poisson Solve">
      <Documentation long_help="Solve the Poisson equation Delta u = f for a point array f on a triangle mesh, with Dirichlet or Neumann boundary conditions."
                     short_help="Poisson equation Delta u = f on a triangle mesh.">
        The DEC Poisson Solve filter solves Delta u = f, Delta = -M^-1 K the
        Laplace-Beltrami operator with the analyst's sign (K = d0^T *1 d0 the
        cotan stiffness, M the lumped mass), in its weak form K u = -M f: on
        the unit sphere f = -2 z gives u = z. The source f is a point array
        (every component is solved on its own). With the Dirichlet boundary
        condition (default) u is held on the fixed points, by default the
        boundary vertices, at the values of the Dirichlet Values array (0
        when None). A point selection can replace the fixed set: apply
        Extract Selection with Preserve Topology on (advanced property) to
        the mesh, then select its point array vtkInsidedness as Fixed Points
        (any point array works: non-zero means fixed); boundary points not
        selected then get the zero-flux condition. With Neumann nothing is
        held (zero normal flux). On closed surfaces, or with Neumann, a
        solution exists only when the integral of f is zero: the filter
        subtracts the mass-weighted mean of f (field array
        CompatibilityCorrection, with a warning when it is not negligible)
        and returns the solution with mass-weighted mean zero. The sparse
        Cholesky factor (field array DECSolver names the backend) is kept
        between updates while the mesh, Mass, Formulation, Intrinsic
        Delaunay, Boundary Condition and the fixed set are unchanged, so a
        new source or new held values only cost two triangular solves.
        Output: the point array Output Array Name (a primal 0-form) and the
        field arrays DECSolver, CompatibilityCorrection, NumberOfFixedPoints
        and, with Intrinsic Delaunay, IntrinsicDelaunayFlips.
        Progress is reported at every stage (assembly, ordering and
        factorization of each system, every solve or step) and an abort is
        honoured at the next stage; the sparse Cholesky factorization itself
        is one library call that cannot be interrupted (about 1 s per 300,000
        triangles on 2 cores), so an abort during it takes effect when it ends.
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
        <InputArrayDomain name="input_array"
                          attribute_type="point" />
        <Documentation>
          The triangle mesh with the source f (and optionally the held values
          and a fixed-point mask) as point arrays.
        </Documentation>
      </InputProperty>
      <InputProperty name="Selection"
                     label="Dirichlet Selection"
                     command="SetSelectionConnection"
                     panel_visibility="default">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkSelection" />
        </DataTypeDomain>
        <Documentation>
          Optional selection of held points (Dirichlet only). Select points on
          the mesh in the render view (Select Points On, or any other
          selection tool) before creating the filter: the active selection is
          copied here, as Extract Selection does; Copy Active Selection
          replaces it by the current one. Its points join the Fixed Points
          mask in replacing the default fixed set (the boundary vertices);
          a selection of cells holds the points of those cells. In Python:
          DirichletSelection.
        </Documentation>
        <Hints>
          <SelectionInput />
        </Hints>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            command="SetInputArrayToProcess"
                            default_values="0"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list"
                         key_locations="vtkAbstractArray vtkDECComplex"
                         key_names="GUI_HIDE BOOKKEEPING"
                         key_strategies="reject_key reject_key"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The source f of Delta u = f, a point array (primal 0-form).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="DirichletValues"
                            command="SetInputArrayToProcess"
                            default_values="1"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <!-- attribute_type EdgeFlag: an attribute no mesh here has, so the default is
             None, never the active scalars (a mask or values the user did not pick). -->
        <ArrayListDomain name="array_list"
                         key_locations="vtkAbstractArray vtkDECComplex"
                         key_names="GUI_HIDE BOOKKEEPING"
                         key_strategies="reject_key reject_key"
                         input_domain_name="input_array"
                         attribute_type="EdgeFlag"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array holding the values of u on the fixed points (Dirichlet
          only; its values elsewhere are not used; as many components as the
          source). None (default): u = 0 on the fixed points.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FixedPoints"
                            command="SetInputArrayToProcess"
                            default_values="2"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <!-- attribute_type EdgeFlag: an attribute no mesh here has, so the default is
             None, never the active scalars (a mask or values the user did not pick). -->
        <ArrayListDomain name="array_list"
                         key_locations="vtkAbstractArray vtkDECComplex"
                         key_names="GUI_HIDE BOOKKEEPING"
                         key_strategies="reject_key reject_key"
                         input_domain_name="input_array"
                         attribute_type="EdgeFlag"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point mask of the fixed points (Dirichlet only): the points where
          it is non-zero are held, the others free, boundary points included.
          Extract Selection with Preserve Topology on turns a point selection
          into such a mask (vtkInsidedness). None (default): the boundary
          vertices are held.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="BoundaryCondition"
                         command="SetBoundaryCondition"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Neumann" />
          <Entry value="1" text="Dirichlet" />
        </EnumerationDomain>
        <Documentation>
          Dirichlet (default): u is held on the fixed points (the boundary
          vertices, or the Fixed Points mask). On a closed surface without a
          mask nothing is held, and the problem is the closed one
          (compatibility correction, mean-zero solution). Neumann: nothing is
          held, zero normal flux on the boundary; the mean of f is removed
          and the solution has mass-weighted mean zero.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Mass"
                         command="SetMass"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="3" text="Mixed" />
        </EnumerationDomain>
        <Documentation>
          The lumped mass M in K u = -M f, as in DEC Laplacian: Barycentric,
          Circumcentric (signed Voronoi areas, may fail on obtuse meshes) or
          Mixed (default; always positive).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Formulation"
                         command="SetFormulation"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Cotan" />
          <Entry value="0" text="Barycentric DEC" />
        </EnumerationDomain>
        <Documentation>
          The stiffness K = d0^T *1 d0, as in DEC Laplacian: Cotan (default,
          circumcentric *1) or Barycentric DEC (*1 from the barycentric dual,
          always positive but less accurate).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IntrinsicDelaunay"
                         command="SetIntrinsicDelaunay"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Build K from the cotan weights of the intrinsic Delaunay
          triangulation (off by default): non-negative weights, hence a
          maximum principle and a positive definite K on meshes with obtuse
          triangles. The number of intrinsic flips is the field array
          IntrinsicDelaunayFlips.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Solution">
        <Documentation>
          Name of the output point array holding u (default "Solution").
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="KeepFactorizations"
                         command="SetKeepFactorizations"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the sparse factorizations between updates (default on), so that
          a new right-hand side is solved without refactoring. They take memory of the
          order of the mesh's own several times over on large meshes (about
          0.9 GB for the geodesic filter at 1.3M triangles); off releases them
          when the update ends, and the next update factors again.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu />
        <!-- Copies the input's active selection into Selection when the filter is created. -->
        <InitializationHelper class="vtkSMExtractSelectionProxyInitializationHelper" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
