#pragma once
/// @file Format.hpp
/// Numbers in messages and generated text: the shortest form with `digits` significant digits
/// ("0.0602", "1e+05", "9128"), as std::ostream prints them. One function so that an error
/// message, the manual and `isolab elements` write a value the same way.

#include <sstream>
#include <string>

namespace isolab {

/// `v` with at most `digits` significant digits (trailing zeros dropped).
inline std::string formatNumber(double v, int digits = 10) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    return s.str();
}

} // namespace isolab
