// The tile's local frame computed with PROJ: transverse Mercator on WGS84
// centred on (lat0, lon0). The host's reference for the onboard projection.
#pragma once

#include "base/transverse_mercator.hpp"

struct PJconsts;
struct pj_ctx;

namespace glidepath {

inline constexpr double kWgs84SemiMajorAxisM = 6378137.0;
inline constexpr double kWgs84InverseFlattening = 298.257223563;

class ProjTransverseMercator {
public:
    // Creates "+proj=tmerc +lat_0 +lon_0 +k=1 +ellps=WGS84"; throws on failure.
    ProjTransverseMercator(double lat0_deg, double lon0_deg);
    ~ProjTransverseMercator();
    ProjTransverseMercator(const ProjTransverseMercator&) = delete;
    ProjTransverseMercator& operator=(const ProjTransverseMercator&) = delete;

    // Geographic degrees to plane metres.
    void forward(double lat_deg, double lon_deg, double& x_m, double& y_m) const;
    // Plane metres to geographic degrees.
    void inverse(double x_m, double y_m, double& lat_deg, double& lon_deg) const;
    // East and north unit vectors in the plane at a point, by PROJ (the
    // host's reference for TransverseMercator::east_north_basis).
    EastNorthBasis east_north_basis(double lat_deg, double lon_deg) const;
    // The PROJ string used (for reports).
    const char* definition() const { return definition_; }

private:
    pj_ctx* context_ = nullptr;
    PJconsts* transform_ = nullptr;
    char definition_[256] = {};
};

}  // namespace glidepath
