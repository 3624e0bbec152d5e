<ServerManagerConfiguration>
  <!-- DECHeatSolve (vtkDECHeatSolve). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECHeatSolve"
                 class="vtkDECHeatSolve"
                 label="DEC Heat Solve">
      <Documentation long_help="Diffuse a point array with the heat equation du/dt = c Delta u on a triangle mesh."
                     short_help="Heat diffusion of a point array.">
        The DEC Heat Solve filter integrates the heat equation
        M du/dt = -c K u, K = d0^T *1 d0 the cotan stiffness and M the lumped
        mass chosen by Mass (so du/dt = c Delta u with the analyst's sign; on
        the unit sphere u = z decays like exp(-2 c t) z), from the selected
        point array at time 0 to time Time, in Number Of Steps equal steps
        dt = Time / Number Of Steps of the chosen scheme. One sparse Cholesky
        factorization (CHOLMOD when available, Eigen otherwise; the field
        array "DECSolver" names it) serves every step, and is kept between
        updates while the mesh, Mass, Formulation, Scheme, Boundary Condition and c dt are
        unchanged. With Neumann boundaries (and on closed surfaces) the
        mass-weighted sum of u is conserved; with Dirichlet boundaries the
        boundary vertices keep their initial values. The result u(Time) is a
        point array (a primal 0-form). With Report Time Steps the filter
        offers the times 0, dt, ..., Time to the animation controls.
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
          The triangle mesh with the initial condition as a point array.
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
          The initial temperature u(0), a point array (primal 0-form). Each
          component diffuses on its own.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Time"
                            command="SetTime"
                            number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range"
                           min="1e-12" />
        <Documentation>
          Final time of the diffusion (default 0.01, must be positive), in the
          units Time Scale says. With Surface Area (the default) the flow runs
          to t = Time x the mesh's total area A, so the default shows the same
          visible smoothing on a model of any size: heat spreads over about
          sqrt(4 c t) = 0.2 sqrt(A) at Time 0.01. With Absolute, t = Time in
          the time unit of Diffusion Coefficient (c t an area in mesh units
          squared). The field array HeatTime holds the t reached.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TimeScale"
                         command="SetTimeScale"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Surface Area" />
          <Entry value="0" text="Absolute" />
        </EnumerationDomain>
        <Documentation>
          How Time is measured. Surface Area (default): in units of the mesh's
          total area, so a Time means the same on a 1-unit and a 200-unit
          model. Absolute: in the mesh's own units (length squared over the
          Diffusion Coefficient), as in the analytic solutions.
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
          unconditionally stable and monotone. Forward Euler: explicit, first
          order, needs small steps. Crank-Nicolson: implicit, second order,
          may oscillate for large steps.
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
          Condition on boundary vertices of open surfaces. Neumann (default):
          no flux through the boundary (heat is conserved). Dirichlet: the
          boundary values keep their initial value. On a closed surface there
          is no boundary: Dirichlet acts like Neumann (with a warning).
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
          The lumped mass matrix M of M du/dt = -c d0^T *1 d0 u, as in DEC
          Laplacian: Barycentric, Circumcentric (signed Voronoi areas) or Mixed
          (default; Voronoi areas clamped on obtuse triangles, always
          positive).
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
          Which Hodge star *1 builds the stiffness d0^T *1 d0, as in DEC
          Laplacian. Cotan (default): the circumcentric star, weights
          (cot a + cot b) / 2. Barycentric DEC: *1 from barycentric dual edge
          lengths. Part of the factorization's key.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IntrinsicDelaunay"
                         command="SetIntrinsicDelaunay"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Build the cotan weights and the mass on the intrinsic Delaunay
          triangulation (edge flips on the edge lengths; same surface, same
          metric), so that no cotan weight is negative on meshes with obtuse
          triangles. Off by default: it changes the result wherever the mesh is
          not Delaunay, and the plain cotan operator is the one of the DEC
          identities. Identical result on a Delaunay mesh. When on, the field
          data array IntrinsicDelaunayFlips counts the flips done. Heat stays
          non-negative with it on; changing it refactors.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Heat">
        <Documentation>
          Name of the output point array holding u(Time) (default "Heat").
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReportTimeSteps"
                         command="SetReportTimeSteps"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Offer the times t_k = k dt, k = 0 .. Number Of Steps, to the
          pipeline, so that the animation controls (Time toolbar, VCR buttons)
          play the heat flow: at animation time t the output is the state
          after round(t / dt) steps, and stepping forward continues from the
          last computed state. Default off: the output is u(Time) whatever the
          animation time.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1">
        <TimeStepsInformationHelper />
        <Documentation>
          The time steps the filter reports (empty unless Report Time Steps is
          on). Read-only.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LinearSolver"
                         command="SetLinearSolver"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Direct" />
          <Entry value="2" text="Iterative" />
        </EnumerationDomain>
        <Documentation>
          How the implicit steps solve their system. Automatic (default):
          conjugate gradients preconditioned by the diagonal when the step is
          short enough for them to be cheaper than a factorization over all the
          steps, the sparse Cholesky factorization otherwise. Direct: always
          factor (fastest when the same matrix is solved again and again: the
          factor is kept). Iterative: conjugate gradients whenever the system
          is diagonally dominant. The field data string DECSolver names the
          solver that ran.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepFactorizations"
                         command="SetKeepFactorizations"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the sparse factorizations between updates (default on), so that
          a new initial condition or number of steps is solved without refactoring. They take memory of the
          order of the mesh's own several times over on large meshes (about
          0.9 GB for the geodesic filter at 1.3M triangles); off releases them
          when the update ends, and the next update factors again.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
