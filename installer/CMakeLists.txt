# Packaging (CPack DEB and TGZ) from the install() rules of app/ (the isolab binary) and
# resources/ (desktop entry, icons, MIME type, AppStream metainfo, examples, licence).
#   cmake --build build --target package     (or: cd build && cpack)
# gives build/isolab_<version>_amd64.deb and build/isolab-<version>-Linux.tar.gz.
# Debian wants man pages and the changelog gzip-compressed (gzip -n: no time stamp, so the
# package is reproducible); they are made at build time beside the isolab program.
include(GNUInstallDirs)
find_program(ISOLAB_GZIP gzip REQUIRED)
set(ISOLAB_MAN_GZ ${CMAKE_CURRENT_BINARY_DIR}/isolab.1.gz)
set(ISOLAB_CHANGELOG_GZ ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${ISOLAB_MAN_GZ}
                   COMMAND ${ISOLAB_GZIP} -9n -c ${PROJECT_SOURCE_DIR}/resources/man/isolab.1 > ${ISOLAB_MAN_GZ}
                   DEPENDS ${PROJECT_SOURCE_DIR}/resources/man/isolab.1 VERBATIM)
add_custom_command(OUTPUT ${ISOLAB_CHANGELOG_GZ}
                   COMMAND ${ISOLAB_GZIP} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${ISOLAB_CHANGELOG_GZ}
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog VERBATIM)
add_custom_target(isolab_package_docs ALL DEPENDS ${ISOLAB_MAN_GZ} ${ISOLAB_CHANGELOG_GZ})
add_dependencies(isolab isolab_package_docs) # cpack after building only isolab still works
install(FILES ${ISOLAB_MAN_GZ} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${ISOLAB_CHANGELOG_GZ} DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/isolab)

set(CPACK_PACKAGE_NAME "isolab")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "Isolab developers")
set(CPACK_PACKAGE_CONTACT "Isolab developers <isolab@example.invalid>")
set(CPACK_PACKAGE_HOMEPAGE_URL "${PROJECT_HOMEPAGE_URL}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Debian wraps the long description at 80 columns: keep its lines shorter.
set(CPACK_PACKAGE_DESCRIPTION
    "Isolab is a desktop design workbench for passive vibration isolators with a
very low natural frequency, built on the potential method: add an unstable
system (inverted pendulum, oblique springs, magnets, buckled beams) to a
stable one until the total potential is nearly flat, and watch stability,
natural frequency and transmissibility change as you drag. A headless
command line runs the same analyses from scripts.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/resources/LICENSE")
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_STRIP_FILES ON)
# Installed directories are 0755 whatever the builder's umask.
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# Debian: isolab_0.1.0_amd64.deb
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_NAME "isolab")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
# Libraries (Qt 6, libqcustomplot2.1-qt6, muparser, ...) come from dpkg-shlibdeps on the binary.
# The Qt platform plugins (xcb, wayland, offscreen) are loaded at run time, so shlibdeps cannot
# see them, and libqt6gui6 only recommends them: without them the GUI cannot start.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The MIME database, desktop database and icon cache are refreshed by dpkg triggers of
# shared-mime-info, desktop-file-utils and the icon theme: no maintainer scripts.

# Archive: isolab-0.1.0-Linux.tar.gz with bin/ and share/ under isolab-0.1.0-Linux/.
set(CPACK_ARCHIVE_FILE_NAME "isolab-${PROJECT_VERSION}-Linux")
include(CPack)
