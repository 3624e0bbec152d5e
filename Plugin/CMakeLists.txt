paraview_add_plugin(DECPlugin
  VERSION "0.1"
  MODULES DEC::Filters
  SERVER_MANAGER_XML DECFilters.xml)
