<ServerManagerConfiguration>
  <!-- DECFlat (vtkDECFlat). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECFlat"
                 class="vtkDECFlat"
                 label="DEC Flat">
      <Documentation long_help="Turn a vector field into a primal 1-form on the edges."
                     short_help="1-form of a vector field.">
        The DEC Flat filter turns a vector field X into the primal 1-form
        w = flat(X), a field data array with one value per edge (i, j),
        i &lt; j, in the order of the "DECEdges" field array. For point vectors
        w_ij = (X_i + X_j) / 2 . (p_j - p_i), the exact line integral of the
        linear interpolant of X along the edge. For cell vectors (one vector
        per triangle) w_ij is the mean over the triangles of the edge of
        X_t . (p_j - p_i) (the flat of a dual vector field); the flat of the
        per-triangle gradient of u is exactly d u.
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
          The triangle mesh with the vector field to flatten.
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
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Flat">
        <Documentation>
          Name of the output 1-form, a field data array (default "Flat").
        </Documentation>
      </StringVectorProperty>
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
