#pragma once
// QCOMPARE(result.status, Status::Ok) prints the status by name when it fails: QTest finds this
// toString by argument-dependent lookup (without it an enum prints as its number).
#include "analysis/Status.hpp"

#include <QByteArray>

namespace isolab {
inline char* toString(Status s) { return qstrdup(statusText(s)); }
} // namespace isolab
