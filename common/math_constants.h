#pragma once
// Mathematical constants shared by every layer (std::numbers arrives with C++20; this is C++17).

namespace ldt {

/// pi to double precision.
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace ldt
