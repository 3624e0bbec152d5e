<ServerManagerConfiguration>
  <!-- DECVolumeHeatSolve (vtkDECVolumeHeatSolve). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeHeatSolve"
                 class="vtkDECVolumeHeatSolve"
                 label="DEC Volume Heat Solve">
      <Documentation long_help="Diffuse a point array with the heat equation du/dt = c Delta u on a grid of tetrahedra."
                     short_help="Heat diffusion of a point array in a volume.">
        The DEC Volume Heat Solve filter integrates the heat equation
        M du/dt = -c K u on a grid of tetrahedra, K = d0^T *1 d0 the stiffness
        (with the Cotan formulation the P1 finite-element stiffness) and M the
        lumped mass *0 chosen by Mass (so du/dt = c Delta u with the analyst's
        sign; in the unit cube with Neumann boundaries u = cos(pi x) decays
        like exp(-pi^2 c t)), from the selected point array at time 0 to time
        Time, in Number Of Steps equal steps of the chosen scheme. One sparse
        Cholesky factorization (CHOLMOD when available, Eigen otherwise; the
        field array DECSolver names it) serves every step, and is kept between
        updates while the grid, Mass, Formulation, Scheme, Boundary Condition
        and c dt are unchanged. With Neumann boundaries the mass-weighted sum
        of u is conserved; with Dirichlet boundaries the boundary vertices keep
        their initial values. The result is a point array (a primal 0-form);
        the field array HeatTime holds the time reached.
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
          The grid of tetrahedra with the initial temperature as a point array.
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
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The initial condition u(0), a point array (primal 0-form).
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Time"
                            command="SetTime"
                            number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range"
                           min="0" />
        <Documentation>
          Final time of the diffusion (default 0.01; 0 returns the initial
          values), in the units Time Scale says. With Volume (the default) the
          flow runs to t = Time x V^(2/3), V the grid's total volume, so the
          default shows the same smoothing on a grid of any size: heat spreads
          over about sqrt(6 c t) = 0.24 V^(1/3) at Time 0.01. With Absolute,
          t = Time in the time unit of Diffusion Coefficient. The field array
          HeatTime holds the t reached.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TimeScale"
                         command="SetTimeScale"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Volume" />
          <Entry value="0" text="Absolute" />
        </EnumerationDomain>
        <Documentation>
          How Time is measured. Volume (default): in units of (total volume)^(2/3),
          a squared length as the surfaces' Surface Area, so a Time means the
          same at any size. Absolute: in the grid's own units (length squared
          over the Diffusion Coefficient).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSteps"
                         command="SetNumberOfSteps"
                         number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range"
                        min="1" />
        <Documentation>
          Number of equal time steps from 0 to Time (default 10, at least 1).
          Forward Euler is only stable for c dt lambda_max(M^-1 K) &lt;= 2 (the
          filter estimates lambda_max and warns); the implicit schemes are
          stable for any step.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DiffusionCoefficient"
                            command="SetDiffusionCoefficient"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range"
                           min="1e-12" />
        <Documentation>
          Diffusivity c in du/dt = c Delta u (default 1.0, must be positive),
          in length^2 per unit time.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Backward Euler" />
          <Entry value="1" text="Forward Euler" />
          <Entry value="2" text="Crank-Nicolson" />
        </EnumerationDomain>
        <Documentation>
          Time integrator. Backward Euler (default): implicit, first order,
          unconditionally stable. Forward Euler: explicit, first order, needs
          small steps. Crank-Nicolson: implicit, second order, may oscillate
          for large steps.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryCondition"
                         command="SetBoundaryCondition"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Neumann" />
          <Entry value="1" text="Dirichlet" />
        </EnumerationDomain>
        <Documentation>
          Neumann (default): no flux through the boundary, the mass-weighted
          sum of u is conserved. Dirichlet: the boundary vertices (corners of
          the boundary triangles) keep their initial values.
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
          The lumped mass M = *0: Barycentric (default, a quarter of each
          tetrahedron's volume at each corner) or Circumcentric (signed
          circumcentric dual cell volumes, may fail on poorly shaped grids).
          The surfaces' Mixed mass has no volume counterpart.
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
          The stiffness K = d0^T *1 d0: Cotan (default, the circumcentric *1,
          the P1 finite-element stiffness) or Barycentric DEC (*1 from the
          barycentric dual faces).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Heat">
        <Documentation>
          Name of the output point array (default "Heat").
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
          a new initial condition is solved without refactoring; off releases
          it when the update ends.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
