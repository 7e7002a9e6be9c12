# SPDX-License-Identifier: GPL-3.0-or-later
# CPack: a Debian package with telltale (GUI, when built) and telltale-cli, the
# desktop entry and the icon. Build it with `cpack -G DEB` in the build directory.
if(TELLTALE_BUILD_GUI)
  install(FILES telltale.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/telltale.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/telltale.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
endif()
# Debian policy: /usr/share/doc/<package>/copyright (CMAKE_INSTALL_DOCDIR would say "Telltale").
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/telltale RENAME copyright)

set(CPACK_PACKAGE_NAME telltale)
set(CPACK_PACKAGE_VENDOR "Telltale contributors")
set(CPACK_PACKAGE_CONTACT "Telltale contributors <maintainers@telltale.invalid>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "Telltale predicts upwind sail forces and the flying shape of sails \
with a time-stepping panel method coupled to a tension-only cord model (Maskew & DeBord 2009).")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo binaries: 120 MB with debug info
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # telltale_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Runtime dependencies from the binaries' shared libraries (needs dpkg-shlibdeps,
# from dpkg-dev), plus the GL driver, which is loaded at run time and so not seen.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(TELLTALE_BUILD_GUI)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri")
endif()
include(CPack)
