#include "ingest/proj_transform.hpp"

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

}  // namespace glidepath
