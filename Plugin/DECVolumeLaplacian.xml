<ServerManagerConfiguration>
  <!-- DECVolumeLaplacian (vtkDECVolumeLaplacian). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeLaplacian"
                 class="vtkDECVolumeLaplacian"
                 label="DEC Volume Laplacian">
      <Documentation long_help="Compute the DEC Laplacian of a point array on a grid of tetrahedra (the P1 finite-element stiffness with the cotan formulation)."
                     short_help="Laplacian of a point array in a volume.">
        The DEC Volume Laplacian filter computes Delta u = -M^-1 d0^T *1 d0 u
        for the selected point array u on a grid of tetrahedra, with the
        analyst's sign (Delta of x^2 + y^2 + z^2 is 6). With the Cotan
        formulation (default, the circumcentric *1) d0^T *1 d0 is exactly the
        P1 finite-element stiffness matrix, so linear functions have zero
        Laplacian at interior vertices. M is the lumped mass of the chosen
        dual (the dual cell volumes). Weak gives the integrated Laplacian
        -d0^T *1 d0 u without dividing by the mass. Every component is
        processed on its own; the output is a point array. The grid must have
        no zero-volume tetrahedron.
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
                          attribute_type="point" />
        <Documentation>
          The grid of tetrahedra carrying the point array.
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
          The point array u (a primal 0-form, one value per vertex). Defaults
          to the active point scalars.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Formulation"
                         command="SetFormulation"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Cotan" />
          <Entry value="0" text="Barycentric DEC" />
        </EnumerationDomain>
        <Documentation>
          Which Hodge star *1 builds the stiffness d0^T *1 d0. Cotan (default)
          is the circumcentric *1, (1/6) sum l cot theta over the opposite
          edges and dihedral angles: the P1 finite-element stiffness, exact on
          linear functions. Barycentric DEC uses the barycentric dual faces.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Mass"
                         command="SetMass"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
        </EnumerationDomain>
        <Documentation>
          Lumped mass M (dual cell volumes) that turns the integrated
          Laplacian into a pointwise one: Barycentric (default, a quarter of
          each tetrahedron, always positive) or Circumcentric (signed Voronoi
          volumes; vertices where it is not positive get 0 with a warning).
          The Mixed mass of the surface filter is defined on surfaces only.
          Not used with Weak.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Weak"
                         command="SetWeak"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the integrated (weak) Laplacian -d0^T *1 d0 u, a dual 3-form,
          without dividing by the mass. Default off.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Laplacian">
        <Documentation>
          Name of the output point array (default "Laplacian").
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
