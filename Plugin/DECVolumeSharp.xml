<ServerManagerConfiguration>
  <!-- DECVolumeSharp (vtkDECVolumeSharp). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeSharp"
                 class="vtkDECVolumeSharp"
                 label="DEC Volume Sharp">
      <Documentation long_help="Turn a primal 1-form on a grid of tetrahedra into a vector field (Whitney interpolation)."
                     short_help="Vector field of a 1-form in a volume.">
        The DEC Volume Sharp filter turns a primal 1-form w on a grid of
        tetrahedra (a field data array with one value per edge, in the order of
        the "DECEdges" field array) into a vector field by Whitney
        interpolation, evaluated at each tetrahedron's centroid:
        X_t = sum over the six edges (i, j), i &lt; j, of
        w_ij (grad l_j - grad l_i) / 4, l the barycentric coordinates. For
        w = d u it is the gradient of the linear interpolant of u, so constant
        vector fields come back exactly. Per vertex, the volume-weighted
        average of the tetrahedron vectors. The output vectors carry no form
        marks.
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
                          attribute_type="field"
                          number_of_components="1" />
        <Documentation>
          The grid of tetrahedra with the 1-form (field data array) to sharpen.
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
          The primal 1-form w: a field data array with one component and one
          tuple per edge (e.g. the output of DEC Volume Exterior Derivative of a
          point array, or of DEC Volume Flat).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Location"
                         command="SetLocation"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tetrahedra" />
          <Entry value="1" text="Vertices" />
          <Entry value="2" text="Both" />
        </EnumerationDomain>
        <Documentation>
          Where the sharp vectors go: Tetrahedra (default) gives a cell array,
          one vector per tetrahedron (at its centroid); Vertices a point array,
          the volume-weighted average of the vectors of each vertex's
          tetrahedra; Both gives both (same name, in cell data and point data).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Sharp">
        <Documentation>
          Name of the output vector array(s) (default "Sharp").
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
