<ServerManagerConfiguration>
  <!-- DECVolumeHodgeStar (vtkDECVolumeHodgeStar). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeHodgeStar"
                 class="vtkDECVolumeHodgeStar"
                 label="DEC Volume Hodge Star">
      <Documentation long_help="Apply the diagonal DEC Hodge star on a grid of tetrahedra, mapping primal k-forms to dual (3-k)-forms."
                     short_help="Hodge star of a discrete form in a volume.">
        The DEC Volume Hodge Star filter applies the diagonal Hodge star of
        discrete exterior calculus on a grid of tetrahedra, which maps a primal
        k-form to a dual (3-k)-form. Since a dual form is stored on the primal
        element it is dual to, the result lives where the input does: *0
        multiplies a point array by the dual cell volumes (a dual 3-form), *1
        multiplies a field array with one tuple per edge (DECEdges order) by the
        dual face area over the edge length, *2 multiplies a field array with
        one tuple per triangle (DECTriangles order) by the dual edge length over
        the triangle area, and *3 divides a cell array by the tetrahedron
        volumes (a dual 0-form). Inverse applies the inverse star, mapping dual
        forms back to primal ones; where a circumcentric star is zero the
        inverse writes 0 and warns. The dual geometry follows Dual Type; the
        grid must have no zero-volume tetrahedron.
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
          The form to transform; its association and tuple count say the
          element it lives on: point data the vertices, field data with E
          tuples the edges, with F tuples the triangles, cell data the
          tetrahedra. It is a primal form, or with Inverse the dual form
          stored there. Every component is transformed on its own.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Inverse"
                         command="SetInverse"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Apply the inverse Hodge star (dual (3-k)-form to primal k-form):
          divide by the diagonal the star multiplies by. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
        </EnumerationDomain>
        <Documentation>
          Dual geometry used for the dual volumes, areas and lengths.
          Circumcentric (default) is the classical DEC star, signed (its *1
          gives the P1 finite-element stiffness); Barycentric is always
          positive. The incentric dual of the surface filter is defined on
          surfaces only. *3 does not depend on it.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="HodgeStar">
        <Documentation>
          Name of the output array (default "HodgeStar"), stored where the
          input array is and marked with the vtkDECComplex FORM_DEGREE and
          FORM_IS_DUAL information keys.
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
