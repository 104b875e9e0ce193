# Bundled examples and icons, compiled in as Qt resources (":/examples/NAME.isolab").
file(GLOB ISOLAB_EXAMPLES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.isolab)
file(GLOB ISOLAB_ICONS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/icons/*.svg ${CMAKE_CURRENT_SOURCE_DIR}/icons/*.png)
add_library(isolab_resources STATIC Resources.cpp)
qt_add_resources(isolab_resources isolab_resources PREFIX / FILES ${ISOLAB_EXAMPLES} ${ISOLAB_ICONS})
target_link_libraries(isolab_resources PUBLIC Qt6::Core)
