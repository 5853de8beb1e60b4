#include "common/interpolation_methods.hpp"

#include "common/input_error.hpp"

namespace glidepath {

ResampleMethod parse_resample_method(const std::string& text, const std::string& field) {
    if (text == "nearest") return ResampleMethod::nearest;
    if (text == "bilinear") return ResampleMethod::bilinear;
    if (text == "bicubic") return ResampleMethod::bicubic;
    throw InputError(field + ": '" + text + "' is not one of nearest, bilinear, bicubic");
}

const char* resample_method_name(ResampleMethod method) {
    switch (method) {
        case ResampleMethod::nearest: return "nearest";
        case ResampleMethod::bilinear: return "bilinear";
        case ResampleMethod::bicubic: return "bicubic";
    }
    return "unknown";
}

AxisMethod parse_axis_method(const std::string& text, const std::string& field) {
    if (text == "nearest") return AxisMethod::nearest;
    if (text == "linear") return AxisMethod::linear;
    if (text == "cubic") return AxisMethod::cubic;
    if (text == "akima") return AxisMethod::akima;
    throw InputError(field + ": '" + text + "' is not one of nearest, linear, cubic, akima");
}

const char* axis_method_name(AxisMethod method) {
    switch (method) {
        case AxisMethod::nearest: return "nearest";
        case AxisMethod::linear: return "linear";
        case AxisMethod::cubic: return "cubic";
        case AxisMethod::akima: return "akima";
    }
    return "unknown";
}

}  // namespace glidepath
