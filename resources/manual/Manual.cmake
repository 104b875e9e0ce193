# The user manual (Markdown, resources/manual/): compiled into the program for Help ▸ User
# Manual (":/manual/index.md") and installed under share/doc/isolab/manual. Included from
# resources/CMakeLists.txt so that the resources join the isolab_resources target.
#
# The element pages (elements/*.md) are generated from the element catalogue at build time by
# isolab_manualgen into the build tree; those are the ones embedded and installed. The copies
# committed in resources/manual/elements/ are for reading the manual in the repository; the
# test manual_pages_current fails when they differ from a regeneration, and
#   cmake --build build --target manual_pages
# rewrites them.
set(ISOLAB_MANUAL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/manual)

add_executable(isolab_manualgen ${ISOLAB_MANUAL_DIR}/generator/ElementPages.cpp)
target_link_libraries(isolab_manualgen PRIVATE isolab_core isolab_warnings)

# Hand-written pages and pictures.
file(GLOB ISOLAB_MANUAL_STATIC CONFIGURE_DEPENDS RELATIVE ${ISOLAB_MANUAL_DIR}
     ${ISOLAB_MANUAL_DIR}/*.md ${ISOLAB_MANUAL_DIR}/images/*.png ${ISOLAB_MANUAL_DIR}/images/*.svg
     ${ISOLAB_MANUAL_DIR}/images/elements/*.svg)
# The generated pages' names are those committed (a type added to the catalogue without
# regenerating fails manual_pages_current, which names the missing page).
file(GLOB ISOLAB_MANUAL_ELEMENT_PAGES CONFIGURE_DEPENDS RELATIVE ${ISOLAB_MANUAL_DIR}
     ${ISOLAB_MANUAL_DIR}/elements/*.md)
set(ISOLAB_MANUAL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/manual)
set(ISOLAB_MANUAL_GENERATED)
foreach(p ${ISOLAB_MANUAL_ELEMENT_PAGES})
  list(APPEND ISOLAB_MANUAL_GENERATED ${ISOLAB_MANUAL_GEN_DIR}/${p})
endforeach()
if(ISOLAB_MANUAL_GENERATED)
  add_custom_command(OUTPUT ${ISOLAB_MANUAL_GENERATED}
                     COMMAND isolab_manualgen ${ISOLAB_MANUAL_GEN_DIR}/elements
                     DEPENDS isolab_manualgen
                     COMMENT "Generating the manual's element pages from the catalogue")
endif()
add_custom_target(manual_pages
                  COMMAND isolab_manualgen ${ISOLAB_MANUAL_DIR}/elements
                  COMMENT "Rewriting resources/manual/elements/ from the element catalogue")

list(TRANSFORM ISOLAB_MANUAL_STATIC PREPEND ${ISOLAB_MANUAL_DIR}/ OUTPUT_VARIABLE ISOLAB_MANUAL_STATIC_FILES)
qt_add_resources(isolab_resources isolab_manual PREFIX /manual BASE ${ISOLAB_MANUAL_DIR}
                 FILES ${ISOLAB_MANUAL_STATIC_FILES})
qt_add_resources(isolab_resources isolab_manual_elements PREFIX /manual
                 BASE ${ISOLAB_MANUAL_GEN_DIR} FILES ${ISOLAB_MANUAL_GENERATED})

include(GNUInstallDirs)
set(ISOLAB_MANUAL_INSTALL ${CMAKE_INSTALL_DATAROOTDIR}/doc/isolab/manual)
foreach(f ${ISOLAB_MANUAL_STATIC})
  get_filename_component(d ${f} DIRECTORY)
  install(FILES ${ISOLAB_MANUAL_DIR}/${f} DESTINATION ${ISOLAB_MANUAL_INSTALL}/${d})
endforeach()
install(FILES ${ISOLAB_MANUAL_GENERATED} DESTINATION ${ISOLAB_MANUAL_INSTALL}/elements)
