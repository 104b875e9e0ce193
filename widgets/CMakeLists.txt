# isolab_widgets: reusable Qt widgets (potential editor, plots). Knows core, not app.
file(GLOB ISOLAB_WIDGETS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(isolab_widgets STATIC ${ISOLAB_WIDGETS_SOURCES})
set_target_properties(isolab_widgets PROPERTIES AUTOMOC ON)
isolab_pch(isolab_widgets ${ISOLAB_PCH_QT})
target_include_directories(isolab_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isolab_widgets PUBLIC isolab_core Qt6::Widgets Qt6::PrintSupport Qt6::Svg
                      QCustomPlotQt6::QCustomPlotQt6 PRIVATE isolab_warnings)
