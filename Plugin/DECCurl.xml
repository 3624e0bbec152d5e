<ServerManagerConfiguration>
  <!-- DECCurl (vtkDECCurl). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECCurl"
                 class="vtkDECCurl"
                 label="DEC Curl">
      <Documentation long_help="Curl (vorticity) of a tangent vector field, per vertex or per triangle."
                     short_help="Curl of a vector field.">
        The DEC Curl filter computes the scalar curl (vorticity) of a tangent
        vector field X: counter-clockwise circulation about the triangles'
        normals is positive, so X = (-y, x, 0) on a flat mesh facing +z has
        curl 2. Per vertex (default): curl X = M^-1 d0^T *1 flat(J X), J the
        rotation by +90 degrees about the normal (the circulation of X around
        the dual cell over its area). Per triangle: *2 d1 flat(X), the
        circulation around the triangle over its area (a dual 0-form). With
        Weak the circulation itself. The sign follows the triangles'
        orientation.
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
      <IntVectorProperty name="Location"
                         command="SetLocation"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Triangles" />
          <Entry value="1" text="Vertices" />
        </EnumerationDomain>
        <Documentation>
          Vertices (default): a point array, the circulation around each dual
          cell over its area (a 0-form; with Weak a dual 2-form). Triangles: a
          cell array, the circulation around each triangle over its area (a
          dual 0-form; with Weak a primal 2-form).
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
          The lumped mass M (area of each vertex's dual cell) the circulation (Location Vertices) is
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
          Output the circulation, not divided by the area (dual or triangle).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Curl">
        <Documentation>
          Name of the output array (default "Curl").
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
