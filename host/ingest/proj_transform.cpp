#include "ingest/proj_transform.hpp"

#include <cmath>

#include <proj.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace glidepath {

ProjTransverseMercator::ProjTransverseMercator(double lat0_deg, double lon0_deg) {
    std::snprintf(definition_, sizeof definition_,
                  "+proj=tmerc +lat_0=%.12g +lon_0=%.12g +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m", lat0_deg, lon0_deg);
    const std::string pipeline = std::string("+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad +step ") +
                                 definition_;
    context_ = proj_context_create();
    transform_ = proj_create(context_, pipeline.c_str());
    if (transform_ == nullptr) {
        const std::string message = proj_context_errno_string(context_, proj_context_errno(context_));
        proj_context_destroy(context_);
        throw std::runtime_error(std::string("PROJ cannot create '") + definition_ + "': " + message);
    }
}

ProjTransverseMercator::~ProjTransverseMercator() {
    proj_destroy(transform_);
    proj_context_destroy(context_);
}

void ProjTransverseMercator::forward(double lat_deg, double lon_deg, double& x_m, double& y_m) const {
    const PJ_COORD out = proj_trans(transform_, PJ_FWD, proj_coord(lon_deg, lat_deg, 0.0, 0.0));
    x_m = out.xy.x;
    y_m = out.xy.y;
}

void ProjTransverseMercator::inverse(double x_m, double y_m, double& lat_deg, double& lon_deg) const {
    const PJ_COORD out = proj_trans(transform_, PJ_INV, proj_coord(x_m, y_m, 0.0, 0.0));
    lon_deg = out.xy.x;
    lat_deg = out.xy.y;
}

EastNorthBasis ProjTransverseMercator::east_north_basis(double lat_deg, double lon_deg) const {
    constexpr double kStepDeg = 1e-5;
    double x0, y0, xe, ye, xn, yn;
    forward(lat_deg, lon_deg, x0, y0);
    forward(lat_deg, lon_deg + kStepDeg, xe, ye);
    forward(lat_deg + kStepDeg, lon_deg, xn, yn);
    const double east_length = std::hypot(xe - x0, ye - y0), north_length = std::hypot(xn - x0, yn - y0);
    EastNorthBasis basis;
    basis.east_x = (xe - x0) / east_length;
    basis.east_y = (ye - y0) / east_length;
    basis.north_x = (xn - x0) / north_length;
    basis.north_y = (yn - y0) / north_length;
    return basis;
}

}  // namespace glidepath
