# SPDX-License-Identifier: BSD-3-Clause
# The Debian package, made by `cpack -G DEB` from the build folder: the install tree
# of `cmake --install` under /usr, and paraview.conf. The layout is in docs/install.md.

# ParaView's executables read the plugins they offer from <their folder>/paraview.conf,
# and Debian's ParaView 5.11 ships none: Tools > Manage Plugins then lists no plugin
# that is not loaded, and --plugins=NAME or LoadDistributedPlugin("NAME") find none. The
# package installs that file (ParaView's own mechanism, paraview_plugin_write_conf's
# format: one plugins XML a line, relative to the executables' folder) listing
# ParaView's plugins XML and ours, so both are listed, none loaded (auto_load="0").
# Only the package installs it: a prefix install has no ParaView beside it, and must
# not replace the conf of a ParaView installed in the same prefix.
if (VTKDEC_BUILD_PLUGIN)
  set(vtkdec_conf_lines)
  if (TARGET ParaView::paraview_plugins)
    get_property(vtkdec_paraview_plugins_xml
      TARGET ParaView::paraview_plugins PROPERTY INTERFACE_paraview_plugin_plugins_file)
    if (vtkdec_paraview_plugins_xml)
      list(APPEND vtkdec_conf_lines "${vtkdec_paraview_plugins_xml}")
    endif ()
  endif ()
  file(RELATIVE_PATH vtkdec_conf_xml "/prefix/${CMAKE_INSTALL_BINDIR}"
    "/prefix/${CMAKE_INSTALL_LIBDIR}/${vtkdec_plugin_subdirectory}/vtkdec.plugins.xml")
  list(APPEND vtkdec_conf_lines "${vtkdec_conf_xml}")
  list(JOIN vtkdec_conf_lines "\n" vtkdec_conf_content)
  file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/CMakeFiles/paraview.conf"
    CONTENT "${vtkdec_conf_content}\n")
  install(
    FILES       "${CMAKE_BINARY_DIR}/CMakeFiles/paraview.conf"
    DESTINATION "${CMAKE_INSTALL_BINDIR}"
    COMPONENT   debian
    EXCLUDE_FROM_ALL)
endif ()

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "vtkdec")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "vtkDEC developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Discrete Exterior Calculus filters for VTK and ParaView")
set(CPACK_PACKAGE_DESCRIPTION
  "vtkDEC turns a triangle mesh into a small calculus: exterior derivative, Hodge stars,\
 Laplacian, heat, Poisson, geodesic distance, Hodge decomposition and curvature as VTK\
 filters. The package holds the VTK modules, the vtkdec Python package (for\
 /usr/bin/python3 and pvpython), the ParaView plugin DECPlugin (listed in Tools >\
 Manage Plugins, filters under Filters > DEC), headers and the CMake package.")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
# The shared libraries the binaries link come from dpkg-shlibdeps: libc6, libstdc++6,
# libgcc-s1, libgomp1, libcholmod3, and paraview, exactly the upstream version built
# against (Debian's shlibs for its VTK say so). The rest is what is loaded, not
# linked: ParaView's Python modules (python3-paraview, pvpython), numpy and scipy
# for the Python layer, the Python version the extensions were built for.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(vtkdec_depends)
if (VTKDEC_WRAP_PYTHON)
  math(EXPR vtkdec_pv_next_minor "${ParaView_VERSION_MINOR} + 1")
  math(EXPR vtkdec_py_next_minor "${Python3_VERSION_MINOR} + 1")
  list(APPEND vtkdec_depends
    "python3-paraview (>= ${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR})"
    "python3-paraview (<< ${ParaView_VERSION_MAJOR}.${vtkdec_pv_next_minor})"
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})"
    "python3 (<< ${Python3_VERSION_MAJOR}.${vtkdec_py_next_minor})"
    "python3-numpy"
    "python3-scipy")
endif ()
list(JOIN vtkdec_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
# C++ users build against ParaView's CMake package.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview-dev")
# postinst byte-compiles the Python package, prerm removes the byte-code (also what
# Python wrote itself), so that removing leaves nothing behind: what dh_python3 adds
# to a Debian package. The ldconfig trigger refreshes the loader's cache; the postrm
# CPack adds for that is dropped (CMake/vtkDECDebianPostBuild.cmake says why).
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
  "${CMAKE_SOURCE_DIR}/Packaging/debian/postinst"
  "${CMAKE_SOURCE_DIR}/Packaging/debian/prerm"
  "${CMAKE_SOURCE_DIR}/Packaging/debian/triggers")
set(CPACK_POST_BUILD_SCRIPTS "${CMAKE_CURRENT_LIST_DIR}/vtkDECDebianPostBuild.cmake")
# One package of every install component, paraview.conf's among them.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
get_cmake_property(CPACK_COMPONENTS_ALL COMPONENTS)
set(CPACK_PACKAGE_DIRECTORY "${CMAKE_BINARY_DIR}/package")
include(CPack)
