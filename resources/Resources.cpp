// Makes sure the compiled-in resources of this static library are registered before use.
#include <QtCore/QtGlobal>

// Q_INIT_RESOURCE declares the initializer in the enclosing namespace: call it from the global one.
static void initIsolabResources() { Q_INIT_RESOURCE(isolab_resources); }

namespace isolab {
void initResources() { initIsolabResources(); }
} // namespace isolab
