<!--
  Filters > DEC in the ParaView GUI, in the order of the usual workflow: prepare
  and look at the mesh, forms and operators, vector calculus, solvers.
  ParaView 5.11 reads the ParaViewFilters element of a plugin's XML as a menu
  configuration (pqAutoLoadPluginXMLBehavior); preserve_order="1" keeps this
  order instead of sorting the entries by label. The proxies' own hints are a
  plain <ShowInMenu /> (Filters > Alphabetical): a category there would fill
  the menu first, in the order ParaView stores the definitions (by proxy name),
  and that order would be the one kept. A new filter is added here.
  Testing/ParaView/test_gui_menu.py checks the menu against this list, by
  position, and Testing/ParaView/test_pvpython_pipeline.py that it lists every
  filter of the plugin once.
-->
<ParaViewFilters>
  <Category name="DEC" menu_label="DEC" preserve_order="1">
    <!-- The mesh: repair it, then look at it -->
    <Proxy group="filters" name="DECPrepareMesh" />
    <Proxy group="filters" name="DECTopology" />
    <Proxy group="filters" name="DECAngleDefect" />
    <Proxy group="filters" name="DECCurvature" />
    <Proxy group="filters" name="DECDualMesh" />
    <Proxy group="filters" name="DECEdgeMesh" />
    <!-- Forms and operators -->
    <Proxy group="filters" name="DECDeRham" />
    <Proxy group="filters" name="DECExteriorDerivative" />
    <Proxy group="filters" name="DECHodgeStar" />
    <Proxy group="filters" name="DECLaplacian" />
    <!-- Vector calculus -->
    <Proxy group="filters" name="DECGradient" />
    <Proxy group="filters" name="DECDivergence" />
    <Proxy group="filters" name="DECCurl" />
    <Proxy group="filters" name="DECSharp" />
    <Proxy group="filters" name="DECFlat" />
    <!-- Solvers -->
    <Proxy group="filters" name="DECHeatSolve" />
    <Proxy group="filters" name="DECPoissonSolve" />
    <Proxy group="filters" name="DECGeodesicDistance" />
    <Proxy group="filters" name="DECHodgeDecomposition" />
    <!-- Volumes: grids of tetrahedra -->
    <Proxy group="filters" name="DECVolumeTopology" />
    <Proxy group="filters" name="DECVolumeDualMesh" />
    <Proxy group="filters" name="DECVolumeDeRham" />
    <Proxy group="filters" name="DECVolumeExteriorDerivative" />
    <Proxy group="filters" name="DECVolumeHodgeStar" />
    <Proxy group="filters" name="DECVolumeLaplacian" />
    <Proxy group="filters" name="DECVolumeSharp" />
    <Proxy group="filters" name="DECVolumeFlat" />
    <Proxy group="filters" name="DECVolumeHeatSolve" />
    <Proxy group="filters" name="DECVolumePoissonSolve" />
    <Proxy group="filters" name="DECVolumeHodgeDecomposition" />
  </Category>
</ParaViewFilters>
