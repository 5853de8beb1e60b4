// Constants and unit conversions both sides use: pi, degrees and radians,
// seconds per hour and day. The one home for each; nothing else spells them.
#pragma once

namespace glidepath {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kSecondsPerHour = 3600.0;
inline constexpr double kSecondsPerDay = 86400.0;

}  // namespace glidepath
