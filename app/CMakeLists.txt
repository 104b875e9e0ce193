# isolab_app: main window, docks, commands, project I/O, CLI, report. Tests link it.
file(GLOB_RECURSE ISOLAB_APP_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM ISOLAB_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(isolab_app STATIC ${ISOLAB_APP_SOURCES})
set_target_properties(isolab_app PROPERTIES AUTOMOC ON)
isolab_pch(isolab_app ${ISOLAB_PCH_QT} <QtConcurrent>)
target_include_directories(isolab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(isolab_app PUBLIC ISOLAB_VERSION="${ISOLAB_VERSION}")
target_link_libraries(isolab_app PUBLIC isolab_core isolab_widgets isolab_resources
                      Qt6::Widgets Qt6::PrintSupport Qt6::Svg Qt6::Concurrent
                      PRIVATE isolab_warnings)

add_executable(isolab main.cpp)
target_link_libraries(isolab PRIVATE isolab_app isolab_warnings)
install(TARGETS isolab RUNTIME DESTINATION bin)
