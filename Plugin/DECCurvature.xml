<ServerManagerConfiguration>
  <!-- DECCurvature (vtkDECCurvature). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="filters">
    <SourceProxy name="DECCurvature"
                 class="vtkDECCurvature"
                 label="DEC Curvature">
      <Documentation long_help="Mean, Gaussian and principal curvatures of a triangle mesh (cotan Laplacian of the coordinates and angle defect)."
                     short_help="Discrete curvatures of a triangle mesh.">
        The DEC Curvature filter adds point arrays with discrete curvatures.
        MeanCurvatureNormal = -(1/2) Delta x, the cotan Laplacian of the
        coordinates divided by the chosen mass (Delta x = -2 H n on a smooth
        surface). MeanCurvature H is its component along the area-weighted
        vertex normal given by the triangles' vertex order: an outward
        oriented sphere of radius r has H = +1/r, an inward oriented one
        H = -1/r. H is the mean (not the sum) of the principal curvatures.
        GaussianCurvature K is the angle defect (2 pi minus the angles at the
        vertex; pi minus the angles at a boundary vertex) divided by the same
        mass; it does not depend on the orientation, and the sum of K times
        the mass is 2 pi times the Euler characteristic. PrincipalCurvature1
        and PrincipalCurvature2 are H plus and minus sqrt(H^2 - K), with
        H^2 - K clamped to 0 where it is negative (umbilic points such as a
        sphere); field data NumberOfClampedVertices and MaximumClampedAmount
        report the clamping. IsBoundary marks boundary vertices, where the
        dual cell is cut and the computed values are not curvatures of the
        surface (see Boundary Handling). MeanCurvature becomes the active
        scalars. Meshes with a zero-area triangle are refused.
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
          The triangle mesh (its points and triangles; no array is needed).
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Mass"
                         command="SetMass"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Barycentric" />
          <Entry value="1" text="Circumcentric" />
          <Entry value="3" text="Mixed" />
        </EnumerationDomain>
        <Documentation>
          The area of each vertex's dual cell, dividing both the Laplacian of
          the coordinates and the angle defect. Barycentric: one third of each
          adjacent triangle. Circumcentric: signed Voronoi area (can be zero or
          negative near obtuse triangles; such vertices get 0 and a warning).
          Mixed (default): Voronoi area, clamped on obtuse triangles (Meyer et
          al. 2003); always positive.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryHandling"
                         command="SetBoundaryHandling"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Interior Average" />
          <Entry value="1" text="Compute" />
          <Entry value="2" text="Zero" />
          <Entry value="3" text="NaN" />
        </EnumerationDomain>
        <Documentation>
          What boundary vertices get in the curvature arrays and
          MeanCurvatureNormal. Interior Average (default): the average of the
          values at the interior vertices sharing an edge with the vertex (0
          when there are none). Compute: the values of the formulas, which
          there measure the boundary's geodesic curvature rather than the
          surface's curvature. Zero: 0. NaN: not a number, with a warning.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ClampWarningTolerance"
                            command="SetClampWarningTolerance"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A warning is given when H^2 - K has to be clamped to 0 by more than
          this fraction of max(H^2, |K|) at an interior vertex. Default 1: never.
          The clamp is a routine part of the estimator (H^2 - K is noise of
          both signs wherever the two principal curvatures are close, and the
          fraction is large wherever both are small, as on the flat parts of a
          real model); the field data NumberOfClampedVertices and
          MaximumClampedAmount always report it. Lower it (e.g. 0.1) to be
          warned.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
