# Precompiled headers: a Qt source here parses ~300 000 lines of Qt, QCustomPlot and the
# standard library before its own code (a test: 11 s, 5 s with the headers precompiled). CI
# builds everything twice (normal and ASan) on two cores, so this is minutes of every run.
#
#   -DISOLAB_PCH=OFF   plain includes (e.g. to check that each file includes what it uses)
#
# One precompiled header per kind of target: the Qt libraries compile their own, and every test
# of a kind (linking isolab_app or only isolab_core) reuses the first one's, since they share
# compile flags and definitions. Four headers per build tree, 300–420 MB each. ccache caches
# such builds only with `sloppiness = pch_defines,time_macros` in its configuration.
option(ISOLAB_PCH "Precompile the Qt, QCustomPlot, Eigen and standard headers" ON)

set(ISOLAB_PCH_STD <algorithm> <array> <cmath> <functional> <map> <memory> <optional> <set>
    <string> <string_view> <vector>)
set(ISOLAB_PCH_QT <QtWidgets> <qcustomplot.h> ${ISOLAB_PCH_STD})

# isolab_pch(TARGET HEADERS...): TARGET precompiles HEADERS.
function(isolab_pch target)
  if(ISOLAB_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# isolab_test_pch(TARGET KIND HEADERS...): the first test of KIND precompiles HEADERS, the others
# reuse its precompiled header.
function(isolab_test_pch target kind)
  if(NOT ISOLAB_PCH)
    return()
  endif()
  get_property(owner GLOBAL PROPERTY ISOLAB_PCH_OWNER_${kind})
  if(owner)
    target_precompile_headers(${target} REUSE_FROM ${owner})
  else()
    target_precompile_headers(${target} PRIVATE ${ARGN})
    set_property(GLOBAL PROPERTY ISOLAB_PCH_OWNER_${kind} ${target})
  endif()
endfunction()
