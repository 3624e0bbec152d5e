<ServerManagerConfiguration>
  <!-- DECLaplacian (vtkDECLaplacian). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECLaplacian"
                 class="vtkDECLaplacian"
                 label="DEC Laplacian">
      <Documentation long_help="Compute the Laplace-Beltrami operator (cotan Laplacian) of a point array."
                     short_help="Laplace-Beltrami of a point array.">
        The DEC Laplacian filter computes the Laplace-Beltrami operator of a
        point array u on a triangle mesh, Delta u = -M^-1 d0^T *1 d0 u, with the
        analyst's sign: for u = z on the unit sphere the result tends to -2 z.
        The default is the cotan Laplacian (weights (cot a + cot b) / 2) with
        the mixed Voronoi mass of Meyer et al. (2003). With Weak on, the
        result is not divided by the mass: it is the integral of Delta u over
        each dual cell (a dual 2-form, in units of u times area / length^2).
        Each component of a multi-component array is treated on its own. The
        output point array becomes the active scalars; points used by no
        triangle get 0.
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
          The triangle mesh with the point array (0-form) to differentiate.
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
          The point array u (a primal 0-form, one value per vertex). Defaults
          to the active point scalars.
        </Documentation>
      </StringVectorProperty>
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
          The lumped mass M (area of each vertex's dual cell) the stiffness is
          divided by. Barycentric: one third of each adjacent triangle.
          Circumcentric: signed Voronoi area (can be zero or negative near
          obtuse triangles; such vertices get 0 and a warning). Mixed
          (default): Voronoi area, clamped on obtuse triangles (Meyer et al.
          2003); always positive. Unused when Weak is on.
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
          Which Hodge star *1 builds the stiffness d0^T *1 d0. Cotan (default):
          the circumcentric star, weights (cot a + cot b) / 2, kept as they are
          on obtuse triangles. Barycentric DEC: *1 from barycentric dual edge
          lengths.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Weak"
                         command="SetWeak"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the weak (integrated) Laplacian -d0^T *1 d0 u without dividing
          by the mass; the result is a dual 2-form (point data). Default off.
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
          data array IntrinsicDelaunayFlips counts the flips done. Cotan
          formulation only.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Laplacian">
        <Documentation>
          Name of the output point array (default "Laplacian").
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
