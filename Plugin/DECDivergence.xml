<ServerManagerConfiguration>
  <!-- DECDivergence (vtkDECDivergence). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECDivergence"
                 class="vtkDECDivergence"
                 label="DEC Divergence">
      <Documentation long_help="Divergence of a tangent vector field as a point array (0-form)."
                     short_help="Divergence of a vector field.">
        The DEC Divergence filter computes div X = -M^-1 d0^T *1 flat(X) at each
        vertex: the flux of X out of the vertex's dual cell divided by its
        area (flat as in DEC Flat). X = (x, y, 0) on a flat mesh has
        divergence 2 at interior vertices; the divergence of the DEC Gradient
        of u (cell vectors) is the DEC Laplacian of u with the same Mass and
        Formulation. With Weak the flux itself (a dual 2-form) is output.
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
                          attribute_type="any-except-field"
                          number_of_components="3" />
        <Documentation>
          The triangle mesh with the vector field.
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
          The vector field X (3 components): point vectors (linear along each
          edge) or cell vectors (constant on each triangle, e.g. the output of
          DEC Sharp or DEC Gradient). Defaults to the active point vectors.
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
          The lumped mass M (area of each vertex's dual cell) the flux is
          divided by, as in DEC Laplacian. Barycentric: one third of each
          adjacent triangle. Circumcentric: signed Voronoi area (vertices where
          it is not positive get 0 and a warning). Mixed (default): Voronoi
          area clamped on obtuse triangles (Meyer et al. 2003). Unused with Weak.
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
          Which Hodge star *1 weighs the edges. Cotan (default): the
          circumcentric star, (cot a + cot b) / 2. Barycentric DEC: *1 from
          barycentric dual edge lengths.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Weak"
                         command="SetWeak"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the flux out of each dual cell (a dual 2-form), not divided by the mass.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Divergence">
        <Documentation>
          Name of the output point array (default "Divergence").
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
