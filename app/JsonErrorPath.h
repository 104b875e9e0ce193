#pragma once
// Where a JSON parse error is, as a JSON path (payload.mass, added[2]): the message of a
// malformed file names the place the user has to look, not only a byte offset.
#include <QByteArray>
#include <QString>

namespace isolab::json {

/// The JSON path at a byte offset of (possibly malformed) JSON text.
QString pathAtOffset(const QByteArray& text, qsizetype offset);

} // namespace isolab::json
