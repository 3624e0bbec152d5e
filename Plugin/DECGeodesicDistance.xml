<ServerManagerConfiguration>
  <!-- DECGeodesicDistance (vtkDECGeodesicDistance). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECGeodesicDistance"
                 class="vtkDECGeodesicDistance"
                 label="DEC Geodesic Distance">
      <Documentation long_help="Geodesic distance from source points by the heat method (Crane, Weischedel, Wardetzky 2013), without underflow on large meshes."
                     short_help="Geodesic distance by the heat method.">
        The DEC Geodesic Distance filter computes the distance along the
        surface to the nearest source point: one backward Euler step of heat
        flow (M + t K) u = M u0 from the sources, with t = Time Factor * h^2
        (h the mean edge length), then the unit field X = -grad u / |grad u|
        and the Poisson equation K phi = -div X. All sources are diffused at
        once (the same heat per unit of angle at each), so several sources
        give the distance to the nearest one. The result is a distance: 0 at
        every source (with several sources in a component the Poisson
        equation holds them all at 0) and never negative. The operators are
        built on the intrinsic Delaunay triangulation by default. The heat
        decays exponentially away from the sources and, on large meshes,
        falls below the smallest double (about 1e-308) far from them; with
        Avoid Underflow the heat is computed in exactly rescaled pieces (each
        piece continues the previous one from the cut where it reached 1e-8 of
        its maximum), so that the result is the heat method's at every size.
        Sources: the point ids of Source Point Ids, the points where the
        selected point array is non-zero, and the points (or cell points) of
        an id selection given as Selection. The sparse factorizations are
        kept between updates when only the sources change (several sources
        in a component need one more, kept while they stay the same).
        Output: point array GeodesicDistance (NaN on components without a
        source); field data GeodesicClampedPoints counts the points whose
        value was negative and set to 0.
        Progress is reported at every stage (assembly, ordering and
        factorization of each system, every solve or step) and an abort is
        honoured at the next stage; the sparse Cholesky factorization itself
        is one library call that cannot be interrupted (about 1 s per 300,000
        triangles on 2 cores), so an abort during it takes effect when it ends.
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
                          attribute_type="point"
                          optional="1" />
        <Documentation>
          The triangle mesh.
        </Documentation>
      </InputProperty>
      <InputProperty name="Selection"
                     command="SetSelectionConnection"
                     panel_visibility="default">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkSelection" />
        </DataTypeDomain>
        <Documentation>
          Optional selection of source points. Select points on the mesh in
          the render view (Select Points On, or any other selection tool)
          before creating the filter: the active selection is copied here,
          as Extract Selection does; Copy Active Selection replaces it by the
          current one. Every kind of selection is understood (ids, the frustum
          of Select Points Through, values, thresholds, the add, subtract and
          toggle modifiers, Invert Selection); a selection of cells makes the
          points of those cells sources.
        </Documentation>
        <Hints>
          <SelectionInput />
        </Hints>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <!-- attribute_type EdgeFlag: an attribute no mesh here has, so the default is
             None, never the active scalars (a mask or values the user did not pick). -->
        <ArrayListDomain name="array_list"
                         key_locations="vtkAbstractArray vtkDECComplex"
                         key_names="GUI_HIDE BOOKKEEPING"
                         key_strategies="reject_key reject_key"
                         input_domain_name="input_array"
                         attribute_type="EdgeFlag"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Optional point array marking sources: every point where it is
          non-zero is a source. None: no array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SourcePointIds"
                         command="AddSourcePointId"
                         clean_command="ClearSourcePointIds"
                         repeat_command="1"
                         number_of_elements_per_command="1"
                         use_index="0"
                         number_of_elements="0"
                         panel_visibility="default">
        <IntRangeDomain name="range"
                        min="0" />
        <Documentation>
          Point ids of source points, in addition to the selection and the
          array: a list edited with its + and - buttons (the id of a point is
          shown by Hover Points On, or in the spreadsheet view).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeFactor"
                            command="SetTimeFactor"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range"
                           min="0.01" />
        <Documentation>
          m in the heat time t = m h^2, h the mean edge length. Default 1 (the
          paper's choice). Larger values smooth the distance. Values that are
          not positive are refused; below 0.01 the filter warns: the heat then
          falls by a factor of about m per ring of triangles, its gradient
          follows the mesh's edge paths rather than the surface, and the
          distance is several times less accurate.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryCondition"
                         command="SetBoundaryCondition"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Neumann" />
          <Entry value="1" text="Dirichlet" />
          <Entry value="2" text="Average" />
        </EnumerationDomain>
        <Documentation>
          Boundary condition of the heat step on meshes with a boundary:
          Neumann, Dirichlet (u = 0 on the boundary), or the Average of the two
          heat solutions (default; the paper's recommendation, closest to the
          exact distance near the boundary). No effect on closed meshes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IntrinsicDelaunay"
                         command="SetIntrinsicDelaunay"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Build all operators on the intrinsic Delaunay triangulation (edge
          flips on the edge lengths; same surface and metric), so that cotan
          weights are non-negative and the heat positive on meshes with
          obtuse triangles. On by default (unlike the other DEC filters): the
          distance is a property of the surface, not of its triangulation, and
          on meshes with slivers the plain cotan operator is far off (koala:
          14.5 % mean error against exact geodesics, 0.67 % with this option).
          Identical result on Delaunay meshes. Off, a mesh with negative
          cotan weights gets a warning. The field data array
          IntrinsicDelaunayFlips counts the flips.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AvoidUnderflow"
                         command="SetAvoidUnderflow"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Compute the heat in exactly rescaled pieces so that it never
          underflows far from the sources (default on). Off: one solve, the
          plain heat method, wrong far from the sources on very large or very
          fine meshes.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="GeodesicDistance">
        <Documentation>
          Name of the output point array. Default GeodesicDistance.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="KeepFactorizations"
                         command="SetKeepFactorizations"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the sparse factorizations between updates (default on), so that
          a new source is solved without refactoring. They take memory of the
          order of the mesh's own several times over on large meshes (about
          0.9 GB for the geodesic filter at 1.3M triangles); off releases them
          when the update ends, and the next update factors again.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu />
        <!-- Copies the input's active selection into Selection when the filter is created. -->
        <InitializationHelper class="vtkSMExtractSelectionProxyInitializationHelper" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
