#pragma once
// The bundled examples (":/examples/NAME.isolab"), compiled in as a Qt resource. The public
// face is ProjectFile::exampleNames / exampleTitle / read("example:NAME").
#include <QByteArray>
#include <QString>

namespace isolab::Examples {

/// The example's bytes, empty when there is no such example.
QByteArray data(const QString& name);

} // namespace isolab::Examples
