<ServerManagerConfiguration>
  <!-- DECVolumeDeRham (vtkDECVolumeDeRham). Plugin layout and shared notes: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECVolumeDeRham"
                 class="vtkDECVolumeDeRham"
                 label="DEC Volume de Rham">
      <Documentation long_help="Discretise a continuous field on a grid of tetrahedra into a DEC form: values at vertices, line integrals along edges, fluxes through triangles or integrals over tetrahedra."
                     short_help="de Rham map of a field in a volume (0-, 1-, 2- or 3-form).">
        The DEC Volume de Rham filter turns a continuous field into the
        discrete form of discrete exterior calculus on a grid of tetrahedra by
        integrating it over the elements. Degree 0 samples a scalar function
        at the vertices (point data). Degree 1 integrates a vector field F
        along every edge, the line integral of F . dr from vertex i to vertex
        j (i &lt; j), stored as a field data array with one tuple per edge in
        the order of the "DECEdges" table. Degree 2 integrates the flux of F
        through every triangle (i, j, k), i &lt; j &lt; k, along the normal
        (p_j - p_i) x (p_k - p_i) normalised, stored as a field data array
        with one tuple per triangle in the order of the "DECTriangles" table.
        Degree 3 integrates a scalar function over every tetrahedron, signed
        by its vertex order (cell data). The field is an Expression in x, y
        and z with the syntax of the Calculator's classic function parser
        (iHat, jHat, kHat, "." for the dot product, cross, mag, norm, sin,
        exp, ^, ...; the point is also available as the vector coords and as
        coordsX, coordsY, coordsZ), or a point array interpolated linearly.
        Expressions are integrated by Gauss quadrature; an n-point rule is
        exact for polynomial fields of degree up to 2n - 1. With these
        orientations Stokes' theorem holds discretely: DEC Volume Exterior
        Derivative of the 1-form of a field equals the 2-form of its curl,
        and that of the 2-form of a field the 3-form of its divergence, up to
        quadrature error. An expression that does not parse, gives a scalar
        where a vector is needed (or the reverse), or fails or gives NaN on
        some element is an error naming it.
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
                          attribute_type="point"
                          number_of_components="1,3"
                          optional="1" />
        <Documentation>
          The grid of tetrahedra on which the form is built. It needs no
          arrays unless Use Input Array is on.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Degree"
                         command="SetDegree"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="0-form (point values)" />
          <Entry value="1" text="1-form (edge integrals)" />
          <Entry value="2" text="2-form (triangle fluxes)" />
          <Entry value="3" text="3-form (tetrahedron integrals)" />
        </EnumerationDomain>
        <Documentation>
          Degree of the discrete form. 0-form: the scalar field's value at
          every vertex (point data). 1-form (default): the line integral of
          the vector field along every edge, oriented from the lower to the
          higher point id (field data, DECEdges order). 2-form: the flux of
          the vector field through every triangle along the normal of its
          sorted vertex order (field data, DECTriangles order). 3-form: the
          integral of the scalar field over every tetrahedron, signed by its
          vertex order (cell data).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseInputArray"
                         command="SetUseInputArray"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Integrate the point array chosen in Select Input Array, interpolated
          linearly over each element (the integrals of the interpolant are
          exact), instead of the Expression. The array needs 1 component for
          Degrees 0 and 3 and 3 for Degrees 1 and 2. Default off.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Expression"
                            command="SetExpression"
                            number_of_elements="1"
                            default_values="-y*iHat + x*jHat">
        <Documentation>
          The field as an expression in x, y, z (classic vtkFunctionParser
          syntax, as in the Calculator: iHat, jHat, kHat, "." dot product,
          cross, mag, norm, abs, sqrt, exp, ln, sin, cos, ^, if, ...; coords,
          coordsX, coordsY, coordsZ name the point too). Degrees 0 and 3 need
          a scalar expression such as "x*y + z", Degrees 1 and 2 a vector one
          such as the default "-y*iHat + x*jHat" (a rotation about the z axis,
          with curl 2 kHat and divergence 0).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="UseInputArray"
                                   value="0" />
        </Hints>
      </StringVectorProperty>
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
          The point array integrated when Use Input Array is on: a scalar
          (1 component) for Degrees 0 and 3, a vector (3 components) for
          Degrees 1 and 2.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="UseInputArray"
                                   value="1" />
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="QuadraturePoints"
                         command="SetQuadraturePoints"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="1" max="6" />
        <Documentation>
          Number n of Gauss points per direction used for expressions (1 to 6,
          default 4). Edges use the n-point Gauss-Legendre rule, triangles a
          collapsed (Duffy) n x n rule, tetrahedra a collapsed n x n x n rule
          of Gauss-Jacobi and Gauss-Legendre points; all are exact for
          polynomial fields of degree up to 2n - 1 (n = 1: the edge midpoint,
          the triangle and the tetrahedron centroids). Not used for Degree 0
          or point arrays.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="DeRham">
        <Documentation>
          Name of the output array (default "DeRham"). It is stored where its
          form lives (point data, field data with one tuple per edge or per
          triangle, or cell data) and carries the vtkDECComplex FORM_DEGREE
          and FORM_IS_DUAL information keys; the "DECEdges" and
          "DECTriangles" tables are added to the field data.
        </Documentation>
      </StringVectorProperty>
      <OutputPort name="Output" index="0" />
      <OutputPort name="Edges" index="1">
        <Documentation>
          The grid's edges (one line per edge, DECEdges order) with every
          1-form as cell data: color by a 1-form here.
        </Documentation>
      </OutputPort>
      <OutputPort name="Triangles" index="2">
        <Documentation>
          The grid's triangles (DECTriangles order) with every 2-form as cell
          data: color by a 2-form here.
        </Documentation>
      </OutputPort>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
