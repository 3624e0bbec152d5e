<ServerManagerConfiguration>
  <!-- DECHodgeDecomposition (vtkDECHodgeDecomposition). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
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
          per edge (DECEdges order). Point and cell arrays, and dual 1-forms,
          are refused. Every component is decomposed on its own.
        </Documentation>
      </StringVectorProperty>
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
          The dual of the Hodge star *1 that defines the inner product.
          Barycentric (default): always positive, so the decomposition runs as
          asked on every mesh. Circumcentric: the cotan weights of the DEC
          identities; when some are not positive (non-Delaunay edges, common
          on real meshes) the filter warns and uses the Barycentric *1. The
          field array HodgeStarDualType names the one used.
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
      <IntVectorProperty name="KeepFactorizations"
                         command="SetKeepFactorizations"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the sparse factorizations between updates (default on), so that
          a new 1-form is solved without refactoring. They take memory of the
          order of the mesh's own several times over on large meshes (about
          0.9 GB for the geodesic filter at 1.3M triangles); off releases them
          when the update ends, and the next update factors again.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Output" index="0" />
      <OutputPort name="Edges" index="1">
        <Documentation>
          The mesh as its edges (one line per edge, in DECEdges order) with
          every 1-form of the output as cell data: color by a 1-form here.
        </Documentation>
      </OutputPort>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
