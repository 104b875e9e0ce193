// Makes sure the compiled-in resources of this static library are registered before use.
#include <QtCore/QtGlobal>
#include <QtCore/QDir>

namespace isolab {
void initResources() { Q_INIT_RESOURCE(isolab_resources); }
} // namespace isolab
