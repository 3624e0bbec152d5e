<ServerManagerConfiguration>
  <!-- Vector calculus on triangle meshes: sharp, flat, gradient, divergence, curl. -->
  <ProxyGroup name="filters">

    <!-- ================================================================== -->
    <SourceProxy name="DECSharp"
                 class="vtkDECSharp"
                 label="DEC Sharp">
      <Documentation long_help="Turn a primal 1-form into a tangent vector field (Whitney interpolation)."
                     short_help="Vector field of a 1-form.">
        The DEC Sharp filter turns a primal 1-form w (a field data array with
        one value per edge, in the order of the "DECEdges" field array) into a
        vector field by Whitney interpolation, evaluated at each triangle's
        barycenter: X_t = sum over the edges (i, j), i &lt; j, of
        w_ij (grad l_j - grad l_i) / 3, l the barycentric coordinates. X_t lies
        in the plane of the triangle. For w = d u it is the gradient of the
        linear interpolant of u, so constant vector fields come back exactly.
        Per vertex, the area-weighted average of the triangle vectors. The
        output vectors carry no form marks.
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="field"
                          number_of_components="1" />
        <Documentation>
          The triangle mesh with the 1-form (field data array) to sharpen.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The primal 1-form w: a field data array with one component and one
          tuple per edge (e.g. the output of DEC Exterior Derivative or DEC Flat).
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
          Where the sharp vectors go: Triangles (default) gives a cell array,
          one vector per triangle; Vertices a point array, the area-weighted
          average of the vectors of each vertex's triangles; Both gives both
          (same name, in cell data and point data).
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
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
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
          <DataType value="vtkPolyData" />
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
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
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
          <DataType value="vtkPolyData" />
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
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="DECDivergence"
                 class="vtkDECDivergence"
                 label="DEC Divergence">
      <Documentation long_help="Divergence of a tangent vector field as a point array (0-form)."
                     short_help="Divergence of a vector field.">
        The DEC Divergence filter computes div X = -M^-1 d0^T *1 flat(X) at each
        vertex: the flux of X out of the vertex's dual cell divided by its
        area (flat as in DEC Flat). X = (x, y, 0) on a flat mesh has
        divergence 2 at interior vertices; the divergence of the DEC Gradient
        of u (cell vectors) is the DEC Laplacian of u with the same Mass and
        Formulation. With Weak the flux itself (a dual 2-form) is output.
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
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
      <IntVectorProperty name="Mass"
                         command="SetMass"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Mixed" />
        </EnumerationDomain>
        <Documentation>
          The lumped mass M (area of each vertex's dual cell) the flux is
          divided by, as in DEC Laplacian. Barycentric: one third of each
          adjacent triangle. Circumcentric: signed Voronoi area (vertices where
          it is not positive get 0 and a warning). Mixed (default): Voronoi
          area clamped on obtuse triangles (Meyer et al. 2003). Unused with Weak.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Formulation"
                         command="SetFormulation"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cotan" />
          <Entry value="1" text="Barycentric DEC" />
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
          Output the flux out of each dual cell (a dual 2-form), not divided by the mass.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Divergence">
        <Documentation>
          Name of the output point array (default "Divergence").
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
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
          <DataType value="vtkPolyData" />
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
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Mixed" />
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
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cotan" />
          <Entry value="1" text="Barycentric DEC" />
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
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
