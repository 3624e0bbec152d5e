# SPDX-License-Identifier: BSD-3-Clause
# Run by cpack on the .deb it made (CPACK_POST_BUILD_SCRIPTS). CPack gives every
# package with libraries under /usr/lib a postrm that runs ldconfig, and dpkg keeps
# a package that has a postrm in its database after `apt-get remove` (state
# config-files, until purged), though no file of it is left. The package refreshes
# the loader's cache with the ldconfig trigger instead (Packaging/debian/triggers,
# what debhelper does), so the postrm goes and removing the package forgets it.
foreach (deb IN LISTS CPACK_PACKAGE_FILES)
  if (NOT deb MATCHES "\\.deb$")
    continue ()
  endif ()
  set(tree "${deb}.tree")
  file(REMOVE_RECURSE "${tree}")
  execute_process(COMMAND dpkg-deb --raw-extract "${deb}" "${tree}"
    RESULT_VARIABLE status)
  if (status)
    message(FATAL_ERROR "dpkg-deb --raw-extract ${deb} failed (${status})")
  endif ()
  file(READ "${tree}/DEBIAN/postrm" postrm)
  if (NOT postrm MATCHES "^#!/bin/sh\n\nset -e\n\nif \\[ \"\\$1\" = \"remove\" \\]; then\n\tldconfig\nfi\n$")
    message(FATAL_ERROR "the postrm CPack wrote is not its ldconfig call:\n${postrm}")
  endif ()
  file(REMOVE "${tree}/DEBIAN/postrm")
  execute_process(COMMAND dpkg-deb --root-owner-group --build "${tree}" "${deb}"
    RESULT_VARIABLE status OUTPUT_QUIET)
  if (status)
    message(FATAL_ERROR "dpkg-deb --build ${tree} failed (${status})")
  endif ()
  file(REMOVE_RECURSE "${tree}")
endforeach ()
