<ServerManagerConfiguration>
  <!--
    Elliptic solvers: DEC Poisson Solve (Delta u = f with Dirichlet or Neumann
    conditions, compatibility and gauge on closed surfaces) and DEC Hodge
    Decomposition (a 1-form split into exact, co-exact and harmonic parts,
    with a basis of the harmonic 1-forms). Both in the Filters > DEC menu.
    Optional input arrays use none_string="None": the filters read the name
    "None" (or an empty name) as "no array".
  -->
  <ProxyGroup name="filters">

    <!-- ================================================================== -->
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
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point" />
        <Documentation>
          The triangle mesh with the source f (and optionally the held values
          and a fixed-point mask) as point arrays.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            command="SetInputArrayToProcess"
                            default_values="0"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list"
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
        <ArrayListDomain name="array_list"
                         input_domain_name="input_array"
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
                         input_domain_name="input_array"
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
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Mixed" />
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
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cotan" />
          <Entry value="1" text="Barycentric DEC" />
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
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="DECHodgeDecomposition"
                 class="vtkDECHodgeDecomposition"
                 label="DEC Hodge Decomposition">
      <Documentation long_help="Split a primal 1-form into its exact, co-exact and harmonic parts (Hodge-Helmholtz decomposition), optionally with a basis of the harmonic 1-forms."
                     short_help="Hodge decomposition of a 1-form.">
        The DEC Hodge Decomposition filter writes a primal 1-form omega (a
        field array with one tuple per edge, DECEdges order, e.g. from DEC
        Exterior Derivative or DEC de Rham) as omega = d alpha + delta beta +
        h: the exact part d alpha solves d0^T *1 d0 alpha = d0^T *1 omega, the
        co-exact part delta beta = *1^-1 d1^T *2 beta solves
        d1 *1^-1 d1^T (*2 beta) = d1 omega, and the harmonic part h is the
        rest, closed and co-closed. The three parts are orthogonal in the *1
        inner product. Outputs: field arrays Exact, Coexact, Harmonic
        (1-forms; show them with DEC Edge Mesh), the potentials ExactPotential
        (point data, alpha, mean zero) and CoexactPotential (triangle cell
        data, the 2-form beta), the norms ExactNorm, CoexactNorm and
        HarmonicNorm, and HarmonicBasisSize, the dimension of the harmonic
        space (the first Betti number: 2g on a closed genus-g surface,
        2g + b - 1 with b boundary loops). With Compute Harmonic Basis that
        many harmonic 1-forms HarmonicBasis0, HarmonicBasis1, ... are added
        (one per tree-cotree generator, not orthonormalized). The mesh must
        be a consistently oriented manifold (see DEC Prepare Mesh).
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="any" />
        <Documentation>
          The triangle mesh carrying the 1-form as a field array with one
          tuple per edge.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list"
                         input_domain_name="input_array"
                         data_type="VTK_DOUBLE VTK_FLOAT VTK_CHAR VTK_SIGNED_CHAR VTK_UNSIGNED_CHAR VTK_SHORT VTK_UNSIGNED_SHORT VTK_INT VTK_UNSIGNED_INT VTK_LONG VTK_LONG_LONG VTK_UNSIGNED_LONG_LONG">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The primal 1-form omega to decompose: a field array with one tuple
          per edge (DECEdges order). Point and cell arrays, and dual 1-forms,
          are refused. Every component is decomposed on its own.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Incentric" />
        </EnumerationDomain>
        <Documentation>
          The dual of the Hodge star *1 that defines the inner product.
          Circumcentric (default): the cotan weights; when some are not
          positive (non-Delaunay edges) the filter warns and uses the
          Barycentric *1, which is always positive. The field array
          HodgeStarDualType names the one used.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeHarmonicBasis"
                         command="SetComputeHarmonicBasis"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output a basis of the harmonic 1-forms, HarmonicBasisSize field
          arrays HarmonicBasis0, HarmonicBasis1, ... (off by default).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
