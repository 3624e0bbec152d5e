<ServerManagerConfiguration>
  <!-- DECVolumeExteriorDerivative (vtkDECVolumeExteriorDerivative). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeExteriorDerivative"
                 class="vtkDECVolumeExteriorDerivative"
                 label="DEC Volume Exterior Derivative">
      <Documentation long_help="Apply the discrete exterior derivative d to a primal or dual form on a grid of tetrahedra."
                     short_help="Exterior derivative of a discrete form in a volume.">
        The DEC Volume Exterior Derivative filter applies d on a grid of
        tetrahedra: a point array (0-form) gives d0 u on the edges (field data,
        DECEdges order), a field array of one tuple per edge (1-form) gives
        d1 w on the triangles (field data, DECTriangles order), one of one
        tuple per triangle (2-form) gives d2 on the tetrahedra (cell data).
        With Dual on, a cell array (dual 0-form) gives d2^T u, a triangle array
        (dual 1-form) -d1^T u and an edge array (dual 2-form) d0^T u. d d = 0
        exactly. A 3-form has no derivative: selecting one is an error. The
        output adds the DECEdges and DECTriangles tables to the field data.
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
                          attribute_type="any" />
        <Documentation>
          The grid of tetrahedra carrying the form as a point, cell or field array.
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
          The form to differentiate; its association and tuple count say its
          degree: point data 0, field data with E tuples 1, with F tuples 2,
          cell data 3.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Dual"
                         command="SetDual"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Treat the input as a dual form (stored on the primal element it is
          dual to) and apply the dual exterior derivative. Default off.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="ExteriorDerivative">
        <Documentation>
          Name of the output array (default "ExteriorDerivative"), stored where
          its form lives and marked with its degree.
        </Documentation>
      </StringVectorProperty>
      <OutputPort name="Output" index="0" />
      <OutputPort name="Edges" index="1">
        <Documentation>
          The grid's edges (one line per edge, DECEdges order) with every
          1-form as cell data.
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
