<ServerManagerConfiguration>
  <!-- DECVolumePoissonSolve (vtkDECVolumePoissonSolve). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumePoissonSolve"
                 class="vtkDECVolumePoissonSolve"
                 label="DEC Volume Poisson Solve">
      <Documentation long_help="Solve the Poisson equation Delta u = f for a point array f on a grid of tetrahedra, with Dirichlet or Neumann boundary conditions."
                     short_help="Poisson equation Delta u = f in a volume.">
        The DEC Volume Poisson Solve filter solves Delta u = f on a grid of
        tetrahedra, Delta = -M^-1 K the Laplacian with the analyst's sign
        (K = d0^T *1 d0 the stiffness, M the lumped mass *0), in its weak form
        K u = -M f: f = 6 gives u = x^2 + y^2 + z^2 with those boundary values.
        With the default Cotan formulation K is the P1 finite-element
        stiffness, and with the default Barycentric mass M is the lumped P1
        mass, so the solution converges at second order in L2. The source f is
        a point array (every component is solved on its own). With the
        Dirichlet boundary condition (default) u is held on the fixed points,
        by default the boundary vertices (the corners of the boundary
        triangles), at the values of the Dirichlet Values array (0 when None).
        A Dirichlet Selection (the active selection when the filter is
        created) and a Fixed Points mask (non-zero means fixed; Extract
        Selection with Preserve Topology on gives vtkInsidedness) replace the
        fixed set with the union of their points; boundary points not in it
        then get the zero-flux condition. With
        Neumann nothing is held: the mass-weighted mean of f is removed on
        every connected part (field array CompatibilityCorrection, with a
        warning when it is not negligible) and the solution has mass-weighted
        mean zero. The sparse Cholesky factor (field array DECSolver names the
        backend) is kept between updates while the grid, Formulation, Boundary
        Condition and the fixed set are unchanged, so a new source, new held
        values or a new Mass only cost two triangular solves. Output: the point
        array Output Array Name (a primal 0-form) and the field arrays
        DECSolver, CompatibilityCorrection and NumberOfFixedPoints.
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
                          attribute_type="point" />
        <Documentation>
          The grid of tetrahedra with the source f (and optionally the held
          values and a fixed-point mask) as point arrays.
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
          Optional selection of held points (Dirichlet only). Select points of
          the grid in the render view (Select Points On, Select Points
          Through, or any other selection tool) before creating the filter:
          the active selection is copied here, as Extract Selection does; Copy
          Active Selection replaces it by the current one. Its points join the
          Fixed Points mask in replacing the default fixed set (the boundary
          vertices); a selection of cells holds the points of those
          tetrahedra. In Python: DirichletSelection.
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
        <!-- attribute_type EdgeFlag: an attribute no grid here has, so the default is
             None, never the active scalars. -->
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
          Point mask of the fixed points (Dirichlet only): the points where it
          is non-zero are held, the others free, boundary points included.
          None (default): the boundary vertices are held.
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
          vertices, or the Fixed Points mask). Neumann: nothing is held, zero
          normal flux on the boundary; the mean of f is removed and the
          solution has mass-weighted mean zero.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Mass"
                         command="SetMass"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
        </EnumerationDomain>
        <Documentation>
          The lumped mass M = *0 in K u = -M f: Barycentric (default, a quarter
          of each tetrahedron's volume at each corner, the lumped P1 mass) or
          Circumcentric (signed circumcentric dual cell volumes, may fail on
          poorly shaped grids). The surfaces' Mixed mass has no volume
          counterpart.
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
          The stiffness K = d0^T *1 d0: Cotan (default, the circumcentric *1:
          K is the P1 finite-element stiffness) or Barycentric DEC (*1 from
          the barycentric dual faces, positive but less accurate).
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
          Keep the sparse factorization between updates (default on), so that
          a new right-hand side is solved without refactoring; off releases it
          when the update ends.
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
