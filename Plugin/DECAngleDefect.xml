<ServerManagerConfiguration>
  <!-- DECAngleDefect (vtkDECAngleDefect). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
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
          <DataType value="vtkDataSet" />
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
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
