<ServerManagerConfiguration>
  <!-- DECExteriorDerivative (vtkDECExteriorDerivative). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECExteriorDerivative"
                 class="vtkDECExteriorDerivative"
                 label="DEC Exterior Derivative">
      <Documentation long_help="Apply the discrete exterior derivative d to a primal or dual form."
                     short_help="Exterior derivative of a discrete form.">
        The DEC Exterior Derivative filter applies the discrete exterior
        derivative d, which is purely topological (connectivity and
        orientation only, no lengths or areas). The degree of the input form
        follows from where it is stored. Primal forms: a point array (0-form
        u) gives d0 u, a field array with one tuple per edge in the order of
        the "DECEdges" field array, u[j] - u[i] on edge (i, j), i &lt; j; a
        field array with one tuple per edge (1-form w) gives d1 w, cell data,
        the sum of w around each triangle (a, b, c) along [a,b] + [b,c] +
        [c,a], with the sign +1 where the edge's i &lt; j direction agrees. Dual
        forms (Dual on): a cell array (dual 0-form) gives d1^T u, a dual
        1-form in field data; a field array (dual 1-form) gives -d0^T u, a
        dual 2-form in point data; at a boundary the missing dual pieces are
        ignored (natural boundary condition). d d = 0 exactly. A 2-form has no
        derivative on a surface: selecting one is an error. The output keeps
        the input arrays and adds "DECEdges" to its field data.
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
          The triangle mesh carrying the form to differentiate as a point,
          cell or field-data array.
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
          The form to differentiate. Its association says which form it is:
          point data is a primal 0-form (with Dual: a dual 2-form, an error),
          field data with one tuple per edge (DECEdges order) a primal or dual
          1-form, cell data on the triangles a dual 0-form (without Dual: a
          primal 2-form, an error).
          Field arrays such as those written by this filter or by DEC Hodge
          Star can be selected here. Every component is differentiated on its
          own. vtkIdType arrays (the DECEdges table itself) are not listed.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Dual"
                         command="SetDual"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Treat the input as a dual form (stored on the primal element it is
          dual to) and apply the dual exterior derivative. Default off: the
          input is a primal form.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="ExteriorDerivative">
        <Documentation>
          Name of the output array (default "ExteriorDerivative"). It is stored
          where its form lives (field data for 1-forms, cell data for primal
          2-forms, point data for dual 2-forms) and carries the
          vtkDECComplex FORM_DEGREE and FORM_IS_DUAL information keys.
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
