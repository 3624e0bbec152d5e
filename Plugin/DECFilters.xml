<ServerManagerConfiguration>
  <!--
    Discrete Exterior Calculus (DEC) filters. Every proxy appears in the
    Filters > DEC menu.

    Form storage (the contract of vtkDECComplex, shared by all filters):
      primal 0-form  point data                      dual 2-form  point data
      primal 1-form  field data, E tuples (DECEdges) dual 1-form  field data, E tuples
      primal 2-form  cell data of the triangles      dual 0-form  cell data
    "DECEdges" is the 2-component field array listing each edge (i, j), i < j,
    in lexicographic order; row e of a 1-form belongs to edge e of that table.

    Input arrays are chosen through SetInputArrayToProcess(0, 0, 0, assoc, name).
    ParaView's association numbers are vtkDataObject::AttributeTypes, which
    coincide with vtkDataObject::FieldAssociations for points (0), cells (1) and
    field data (2 = FIELD_ASSOCIATION_NONE), so the value the ArrayListDomain
    writes into element 3 is exactly what the filters read. Field-data arrays
    are only listed when the InputArrayDomain's attribute_type includes them
    ("any" or "field"); the default "any-except-field" hides them
    (Remoting/ServerManager/vtkSMInputArrayDomain.cxx, vtkSMArrayListDomain.cxx).
  -->
  <ProxyGroup name="filters">

    <!-- ================================================================== -->
    <SourceProxy name="DECDualMesh"
                 class="vtkDECDualMesh"
                 label="DEC Dual Mesh">
      <Documentation long_help="Build the dual cell complex of a triangle mesh: one polygon per primal vertex."
                     short_help="Dual cells of a triangle mesh.">
        The DEC Dual Mesh filter turns the dual complex that the DEC operators
        use into geometry. Output cell i is the dual cell of input point i (so
        the output has one polygon per input point and cell ids are primal
        vertex ids): the cycle edge midpoint, triangle center, edge midpoint,
        ... around the vertex, closed through the vertex itself at a boundary.
        The triangle centers are the dual vertices of the chosen Dual Type.
        The cell array "DualArea" holds each cell's area, the diagonal of the
        Hodge star *0 (signed for the circumcentric dual, where the polygon
        folds over an obtuse triangle). Point data of the input becomes cell
        data of the dual cells, so a primal 0-form is shown as the dual
        2-form it is; triangle cell data (a 2-form or a dual 0-form) becomes
        point data on the triangle centers; field data, "DECEdges" and the
        1-forms included, is passed. With Output Dual Edges the cells are the
        dual edges instead (see that property). The input must consist of
        triangles; use Triangulate first.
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
        <Documentation>
          The triangle mesh (vtkPolyData whose polys are triangles) whose dual
          complex is built. Vertices and lines are ignored.
        </Documentation>
      </InputProperty>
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
          Where the dual vertex of each triangle sits. Circumcentric (default)
          gives the Voronoi dual of the classical DEC (orthogonal to the primal
          edges; on obtuse triangles the circumcenter lies outside and areas
          become signed). Barycentric always lies inside (each vertex gets one
          third of each adjacent triangle). Incentric also always lies inside.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputDualEdges"
                         command="SetOutputDualEdges"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the dual edges instead of the dual cells: polyline e (in
          DECEdges order) runs from the center of one triangle of edge e
          through its midpoint to the center of the other (one half at a
          boundary edge), turned by +90 degrees from e about the normal. Every
          field array with one tuple per edge (a primal or dual 1-form) becomes
          cell data of the lines, and the cell array "DualLength" holds the
          dual edge lengths (signed for Circumcentric). Default off: one
          polygon per primal vertex.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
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
          <DataType value="vtkPolyData" />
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
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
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
          <DataType value="vtkPolyData" />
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
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="DECLaplacian"
                 class="vtkDECLaplacian"
                 label="DEC Laplacian">
      <Documentation long_help="Compute the Laplace-Beltrami operator (cotan Laplacian) of a point array."
                     short_help="Laplace-Beltrami of a point array.">
        The DEC Laplacian filter computes the Laplace-Beltrami operator of a
        point array u on a triangle mesh, Delta u = -M^-1 d0^T *1 d0 u, with the
        analyst's sign: for u = z on the unit sphere the result tends to -2 z.
        The default is the cotan Laplacian (weights (cot a + cot b) / 2) with
        the mixed Voronoi mass of Meyer et al. (2003). With Weak on, the
        result is not divided by the mass: it is the integral of Delta u over
        each dual cell (a dual 2-form, in units of u times area / length^2).
        Each component of a multi-component array is treated on its own. The
        output point array becomes the active scalars; points used by no
        triangle get 0.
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
                          attribute_type="point" />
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
          The point array u (a primal 0-form, one value per vertex). Defaults
          to the active point scalars.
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
          The lumped mass M (area of each vertex's dual cell) the stiffness is
          divided by. Barycentric: one third of each adjacent triangle.
          Circumcentric: signed Voronoi area (can be zero or negative near
          obtuse triangles; such vertices get 0 and a warning). Mixed
          (default): Voronoi area, clamped on obtuse triangles (Meyer et al.
          2003); always positive. Unused when Weak is on.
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
          Which Hodge star *1 builds the stiffness d0^T *1 d0. Cotan (default):
          the circumcentric star, weights (cot a + cot b) / 2, kept as they are
          on obtuse triangles. Barycentric DEC: *1 from barycentric dual edge
          lengths.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Weak"
                         command="SetWeak"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the weak (integrated) Laplacian -d0^T *1 d0 u without dividing
          by the mass; the result is a dual 2-form (point data). Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IntrinsicDelaunay"
                         command="SetIntrinsicDelaunay"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Build the cotan weights and the mass on the intrinsic Delaunay
          triangulation (edge flips on the edge lengths; same surface, same
          metric), so that no cotan weight is negative on meshes with obtuse
          triangles. Off by default: it changes the result wherever the mesh is
          not Delaunay, and the plain cotan operator is the one of the DEC
          identities. Identical result on a Delaunay mesh. When on, the field
          data array IntrinsicDelaunayFlips counts the flips done. Cotan
          formulation only.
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
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="DECHeatSolve"
                 class="vtkDECHeatSolve"
                 label="DEC Heat Solve">
      <Documentation long_help="Diffuse a point array with the heat equation du/dt = c Delta u on a triangle mesh."
                     short_help="Heat diffusion of a point array.">
        The DEC Heat Solve filter integrates the heat equation
        M du/dt = -c K u, K = d0^T *1 d0 the cotan stiffness and M the lumped
        mass chosen by Mass (so du/dt = c Delta u with the analyst's sign; on
        the unit sphere u = z decays like exp(-2 c t) z), from the selected
        point array at time 0 to time Time, in Number Of Steps equal steps
        dt = Time / Number Of Steps of the chosen scheme. One sparse Cholesky
        factorization (CHOLMOD when available, Eigen otherwise; the field
        array "DECSolver" names it) serves every step, and is kept between
        updates while the mesh, Mass, Scheme, Boundary Condition and c dt are
        unchanged. With Neumann boundaries (and on closed surfaces) the
        mass-weighted sum of u is conserved; with Dirichlet boundaries the
        boundary vertices keep their initial values. The result u(Time) is a
        point array (a primal 0-form). With Report Time Steps the filter
        offers the times 0, dt, ..., Time to the animation controls.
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
                          attribute_type="point" />
        <Documentation>
          The triangle mesh with the initial condition as a point array.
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
          The initial temperature u(0), a point array (primal 0-form). Each
          component diffuses on its own.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Time"
                            command="SetTime"
                            number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range"
                           min="1e-12" />
        <Documentation>
          Final time t of the diffusion (default 0.01, must be positive), in
          the time unit of Diffusion Coefficient: c t is an area in mesh units
          squared, and heat spreads over a distance of about sqrt(4 c t).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSteps"
                         command="SetNumberOfSteps"
                         number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range"
                        min="1" />
        <Documentation>
          Number of equal time steps from 0 to Time (default 10, at least 1).
          Forward Euler is only stable for c dt lambda_max(M^-1 K) &lt;= 2 (the
          filter estimates lambda_max and warns); the implicit schemes are
          stable for any step.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DiffusionCoefficient"
                            command="SetDiffusionCoefficient"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range"
                           min="1e-12" />
        <Documentation>
          Diffusivity c in du/dt = c Delta u (default 1.0, must be positive),
          in length^2 per unit time.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Backward Euler" />
          <Entry value="1" text="Forward Euler" />
          <Entry value="2" text="Crank-Nicolson" />
        </EnumerationDomain>
        <Documentation>
          Time integrator. Backward Euler (default): implicit, first order,
          unconditionally stable and monotone. Forward Euler: explicit, first
          order, needs small steps. Crank-Nicolson: implicit, second order,
          may oscillate for large steps.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryCondition"
                         command="SetBoundaryCondition"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Neumann" />
          <Entry value="1" text="Dirichlet" />
        </EnumerationDomain>
        <Documentation>
          Condition on boundary vertices of open surfaces. Neumann (default):
          no flux through the boundary (heat is conserved). Dirichlet: the
          boundary values keep their initial value. On a closed surface there
          is no boundary: Dirichlet acts like Neumann (with a warning).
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
          The lumped mass matrix M of M du/dt = -c d0^T *1 d0 u, as in DEC
          Laplacian: Barycentric, Circumcentric (signed Voronoi areas) or Mixed
          (default; Voronoi areas clamped on obtuse triangles, always
          positive).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IntrinsicDelaunay"
                         command="SetIntrinsicDelaunay"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Build the cotan weights and the mass on the intrinsic Delaunay
          triangulation (edge flips on the edge lengths; same surface, same
          metric), so that no cotan weight is negative on meshes with obtuse
          triangles. Off by default: it changes the result wherever the mesh is
          not Delaunay, and the plain cotan operator is the one of the DEC
          identities. Identical result on a Delaunay mesh. When on, the field
          data array IntrinsicDelaunayFlips counts the flips done. Heat stays
          non-negative with it on; changing it refactors.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Heat">
        <Documentation>
          Name of the output point array holding u(Time) (default "Heat").
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReportTimeSteps"
                         command="SetReportTimeSteps"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Offer the times t_k = k dt, k = 0 .. Number Of Steps, to the
          pipeline, so that the animation controls (Time toolbar, VCR buttons)
          play the heat flow: at animation time t the output is the state
          after round(t / dt) steps, and stepping forward continues from the
          last computed state. Default off: the output is u(Time) whatever the
          animation time.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1">
        <TimeStepsInformationHelper />
        <Documentation>
          The time steps the filter reports (empty unless Report Time Steps is
          on). Read-only.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="DECAngleDefect"
                 class="vtkDECAngleDefect"
                 label="DEC Angle Defect">
      <Documentation long_help="Compute the angle defect (discrete Gaussian curvature) at each vertex, and the Euler characteristic."
                     short_help="Angle defect and Gaussian curvature.">
        The DEC Angle Defect filter computes, at every vertex, the angle
        defect, in radians: 2 pi minus the sum of the corner angles of the
        triangles around an interior vertex, pi minus that sum at a boundary
        vertex (with a correction at non-manifold edges). It is the integrated
        Gaussian curvature of the vertex's dual cell (a dual 2-form);
        "GaussianCurvature" divides it by the dual cell area of the chosen
        Dual Type (0, with a warning, where that area is not positive). The
        defects sum exactly to 2 pi times the Euler characteristic (4 pi on a
        sphere), whatever the geometry (discrete Gauss-Bonnet theorem). Point
        arrays: "AngleDefect", "GaussianCurvature",
        "IsBoundary" (1 on vertices of boundary edges). Field arrays, one tuple
        each: "EulerCharacteristic" (V - E + F, V counting the points used by
        a triangle), "BoundaryLoops" (connected pieces of the boundary) and
        "TotalAngleDefect".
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
        <Documentation>
          The triangle mesh. No input array is needed.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="DualType"
                         command="SetDualType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="2" text="Incentric" />
        </EnumerationDomain>
        <Documentation>
          Dual cell areas used to turn the angle defect into the pointwise
          "GaussianCurvature" (1 / length^2). Barycentric (default): one third
          of each adjacent triangle, always positive. Circumcentric: signed
          Voronoi area. The "AngleDefect" array does not depend on it.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="DEC" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
