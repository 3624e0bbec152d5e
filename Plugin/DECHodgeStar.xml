<ServerManagerConfiguration>
  <!-- DECHodgeStar (vtkDECHodgeStar). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECHodgeStar"
                 class="vtkDECHodgeStar"
                 label="DEC Hodge Star">
      <Documentation long_help="Apply the diagonal DEC Hodge star, mapping primal k-forms to dual (2-k)-forms."
                     short_help="Hodge star of a discrete form.">
        The DEC Hodge Star filter applies the diagonal Hodge star of discrete
        exterior calculus, which maps a primal k-form to a dual (2-k)-form.
        Since a dual form is stored on the primal element it is dual to, the
        result lives where the input does: *0 multiplies a point array by the
        dual cell areas (the result is a dual 2-form, an integrated quantity,
        in area units), *1 multiplies a field array with one tuple per edge
        (DECEdges order) by the ratio of dual to primal edge length ((cot a +
        cot b) / 2 for the circumcentric dual), and *2 divides a cell array by
        the triangle areas (the result is a dual 0-form). Inverse applies the
        inverse star, mapping dual forms back to primal ones; where a
        circumcentric star is zero (an edge whose opposite angles sum to pi)
        the inverse writes 0 and warns. The dual geometry follows Dual Type;
        the mesh must have no zero-area triangle.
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
          The triangle mesh carrying the form as a point, cell or field-data
          array.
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
          The form to transform. Point data is a primal 0-form (or, with
          Inverse, a dual 2-form), field data with one tuple per edge (DECEdges
          order) a primal or dual 1-form, cell data on the triangles a primal
          2-form (or, with Inverse, a dual 0-form). Every component is
          transformed on its own. vtkIdType arrays (the DECEdges table itself)
          are not listed.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Inverse"
                         command="SetInverse"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Apply the inverse Hodge star (dual (2-k)-form to primal k-form):
          divide by the dual areas, the length ratios, or multiply by the
          triangle areas. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Incentric" />
        </EnumerationDomain>
        <Documentation>
          Dual geometry used for the dual areas and dual edge lengths.
          Circumcentric (default) is the classical DEC star (cotan weights on
          edges; negative on obtuse triangles). Barycentric and Incentric duals
          are always positive. *2 does not depend on it.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="HodgeStar">
        <Documentation>
          Name of the output array (default "HodgeStar"), stored with the same
          association as the input array and marked with the vtkDECComplex
          FORM_DEGREE and FORM_IS_DUAL information keys.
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
