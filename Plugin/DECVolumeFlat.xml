<ServerManagerConfiguration>
  <!-- DECVolumeFlat (vtkDECVolumeFlat). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeFlat"
                 class="vtkDECVolumeFlat"
                 label="DEC Volume Flat">
      <Documentation long_help="Turn a vector field on a grid of tetrahedra into a primal 1-form on the edges."
                     short_help="1-form of a vector field in a volume.">
        The DEC Volume Flat filter turns a vector field X on a grid of
        tetrahedra into the primal 1-form w = flat(X), a field data array with
        one value per edge (i, j), i &lt; j, in the order of the "DECEdges"
        field array. For point vectors w_ij = (X_i + X_j) / 2 . (p_j - p_i)
        (the trapezoid rule), the exact line integral along the edge of every
        linear field. For cell vectors (one vector per tetrahedron, e.g. the
        output of DEC Volume Sharp) w_ij is the mean over the tetrahedra of the
        edge of X_t . (p_j - p_i), weighted by their volumes; the flat of the
        per-tetrahedron gradient of u is exactly d u. The output adds the
        DECEdges and DECTriangles tables to the field data.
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
                          attribute_type="any-except-field"
                          number_of_components="3" />
        <Documentation>
          The grid of tetrahedra with the vector field to flatten.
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
          edge) or cell vectors (constant on each tetrahedron, e.g. the output
          of DEC Volume Sharp). Defaults to the active point vectors.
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
          The grid's edges (one line per edge, DECEdges order) with every
          1-form as cell data: color by the flat here.
        </Documentation>
      </OutputPort>
      <OutputPort name="Triangles" index="2">
        <Documentation>
          The grid's triangles (DECTriangles order) with every 2-form as cell data.
        </Documentation>
      </OutputPort>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
