// The interpolation methods a user can name: x/y resampling of a forecast
// (tiles and host planning) and 1-D interpolation along depth and time.
#pragma once

#include <string>

namespace glidepath {

enum class ResampleMethod { nearest, bilinear, bicubic };

// Parses "nearest", "bilinear" or "bicubic"; throws InputError naming `field`.
ResampleMethod parse_resample_method(const std::string& text, const std::string& field);
const char* resample_method_name(ResampleMethod method);

enum class AxisMethod { nearest, linear, cubic, akima };

// Parses "nearest", "linear", "cubic" or "akima"; throws InputError naming `field`.
AxisMethod parse_axis_method(const std::string& text, const std::string& field);
const char* axis_method_name(AxisMethod method);

}  // namespace glidepath
