# Bundled examples and icons, compiled in as Qt resources (":/examples/NAME.isolab").
file(GLOB ISOLAB_EXAMPLES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.isolab)
file(GLOB ISOLAB_ICONS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/icons/*.svg ${CMAKE_CURRENT_SOURCE_DIR}/icons/*.png)
add_library(isolab_resources STATIC Resources.cpp)
qt_add_resources(isolab_resources isolab_resources PREFIX / FILES ${ISOLAB_EXAMPLES} ${ISOLAB_ICONS})
target_link_libraries(isolab_resources PUBLIC Qt6::Core)
# The user manual (embedded and installed): manual/Manual.cmake.
include(manual/Manual.cmake)

# Installed files of the desktop program (the packages are made from these by CPack,
# installer/CMakeLists.txt). Paths are relative to the prefix (/usr in the .deb).
include(GNUInstallDirs)
set(ISOLAB_APPSTREAM_ID invalid.example.isolab)
install(FILES desktop/isolab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/isolab-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME isolab.xml)
install(FILES desktop/${ISOLAB_APPSTREAM_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES icons/isolab.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# The PNGs are rendered from icons/isolab.svg by installer/render-icons.sh and committed.
foreach(size 16 24 32 48 64 128 256)
  install(FILES icons/hicolor/${size}x${size}/apps/isolab.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${ISOLAB_EXAMPLES} DESTINATION ${CMAKE_INSTALL_DATADIR}/isolab/examples)
# Debian policy wants the licence at /usr/share/doc/PACKAGE/copyright (lower-case name).
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/isolab RENAME copyright)
