<ServerManagerConfiguration>
  <!-- DECGradient (vtkDECGradient). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECGradient"
                 class="vtkDECGradient"
                 label="DEC Gradient">
      <Documentation long_help="Gradient of a point array (0-form) as a tangent vector per triangle."
                     short_help="Gradient of a 0-form.">
        The DEC Gradient filter computes the gradient of the linear interpolant
        of a point array u on each triangle, sum over the corners of
        u_k grad l_k (l the barycentric coordinates), a vector in the
        triangle's plane, exact for linear u on flat meshes. It is the sharp
        of d u, and DEC Divergence of it (cell vectors) equals the DEC
        Laplacian of u. Per vertex, the area-weighted average of the triangle
        gradients. The output vectors carry no form marks.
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
                          attribute_type="point"
                          number_of_components="1" />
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
          The point array u (one component). Defaults to the active point scalars.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Location"
                         command="SetLocation"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Triangles" />
          <Entry value="1" text="Vertices" />
          <Entry value="2" text="Both" />
        </EnumerationDomain>
        <Documentation>
          Where the gradient vectors go: Triangles (default) gives a cell array,
          one vector per triangle; Vertices a point array, the area-weighted
          average of the vectors of each vertex's triangles; Both gives both
          (same name, in cell data and point data).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Gradient">
        <Documentation>
          Name of the output vector array(s) (default "Gradient").
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
