#include "base/transverse_mercator.hpp"

#include <cmath>

#include "glidepath/units.hpp"

namespace glidepath {

namespace {


// Wraps an angle in degrees to [-180, 180).
double wrap_degrees(double angle_deg) {
    double wrapped = std::fmod(angle_deg + 180.0, 360.0);
    if (wrapped < 0.0) wrapped += 360.0;
    return wrapped - 180.0;
}

// tan(conformal latitude) from tan(geodetic latitude) tau (Karney eq. 7-9).
double conformal_tan(double tau, double e) {
    const double tau1 = std::hypot(1.0, tau);
    const double sigma = std::sinh(e * std::atanh(e * tau / tau1));
    return tau * std::hypot(1.0, sigma) - sigma * tau1;
}

// Inverse of conformal_tan by Newton's method (Karney eq. 19-21).
double geodetic_tan(double tau_prime, double e) {
    const double one_minus_e2 = 1.0 - e * e;
    double tau = tau_prime;
    for (int iteration = 0; iteration < 10; ++iteration) {
        const double tau_i = conformal_tan(tau, e);
        const double step = (tau_prime - tau_i) / std::hypot(1.0, tau_i) * (1.0 + one_minus_e2 * tau * tau) /
                            (one_minus_e2 * std::hypot(1.0, tau));
        tau += step;
        if (std::fabs(step) < 1e-14 * std::fmax(1.0, std::fabs(tau))) break;
    }
    return tau;
}

}  // namespace

TransverseMercator::TransverseMercator(double lat0_deg, double lon0_deg, double a_m, double inv_f, double k0)
    : lat0_deg_(lat0_deg), lon0_deg_(wrap_degrees(lon0_deg)) {
    const double f = 1.0 / inv_f;
    e_ = std::sqrt(f * (2.0 - f));
    const double n = f / (2.0 - f);
    const double n2 = n * n, n3 = n2 * n, n4 = n3 * n, n5 = n4 * n, n6 = n5 * n;
    const double rectifying_radius = a_m / (1.0 + n) * (1.0 + n2 / 4.0 + n4 / 64.0 + n6 / 256.0);
    k0_a_rect_ = k0 * rectifying_radius;

    alpha_[0] = n / 2 - 2 * n2 / 3 + 5 * n3 / 16 + 41 * n4 / 180 - 127 * n5 / 288 + 7891 * n6 / 37800;
    alpha_[1] = 13 * n2 / 48 - 3 * n3 / 5 + 557 * n4 / 1440 + 281 * n5 / 630 - 1983433 * n6 / 1935360;
    alpha_[2] = 61 * n3 / 240 - 103 * n4 / 140 + 15061 * n5 / 26880 + 167603 * n6 / 181440;
    alpha_[3] = 49561 * n4 / 161280 - 179 * n5 / 168 + 6601661 * n6 / 7257600;
    alpha_[4] = 34729 * n5 / 80640 - 3418889 * n6 / 1995840;
    alpha_[5] = 212378941 * n6 / 319334400;

    beta_[0] = n / 2 - 2 * n2 / 3 + 37 * n3 / 96 - n4 / 360 - 81 * n5 / 512 + 96199 * n6 / 604800;
    beta_[1] = n2 / 48 + n3 / 15 - 437 * n4 / 1440 + 46 * n5 / 105 - 1118711 * n6 / 3870720;
    beta_[2] = 17 * n3 / 480 - 37 * n4 / 840 - 209 * n5 / 4480 + 5569 * n6 / 90720;
    beta_[3] = 4397 * n4 / 161280 - 11 * n5 / 504 - 830251 * n6 / 7257600;
    beta_[4] = 4583 * n5 / 161280 - 108847 * n6 / 3991680;
    beta_[5] = 20648693 * n6 / 638668800;

    y0_m_ = 0.0;
    y0_m_ = forward(GeoPoint{lat0_deg, lon0_deg_}).y_m;
}

PlanePoint TransverseMercator::forward(GeoPoint point) const {
    const double lambda = wrap_degrees(point.lon_deg - lon0_deg_) * kDegToRad;
    const double phi = point.lat_deg * kDegToRad;
    const double tau_prime = conformal_tan(std::tan(phi), e_);
    const double xi_prime = std::atan2(tau_prime, std::cos(lambda));
    const double eta_prime = std::asinh(std::sin(lambda) / std::hypot(tau_prime, std::cos(lambda)));
    double xi = xi_prime, eta = eta_prime;
    for (int j = 1; j <= 6; ++j) {
        xi += alpha_[j - 1] * std::sin(2 * j * xi_prime) * std::cosh(2 * j * eta_prime);
        eta += alpha_[j - 1] * std::cos(2 * j * xi_prime) * std::sinh(2 * j * eta_prime);
    }
    return PlanePoint{k0_a_rect_ * eta, k0_a_rect_ * xi - y0_m_};
}

GeoPoint TransverseMercator::inverse(PlanePoint point) const {
    const double xi = (point.y_m + y0_m_) / k0_a_rect_;
    const double eta = point.x_m / k0_a_rect_;
    double xi_prime = xi, eta_prime = eta;
    for (int j = 1; j <= 6; ++j) {
        xi_prime -= beta_[j - 1] * std::sin(2 * j * xi) * std::cosh(2 * j * eta);
        eta_prime -= beta_[j - 1] * std::cos(2 * j * xi) * std::sinh(2 * j * eta);
    }
    const double sinh_eta = std::sinh(eta_prime);
    const double cos_xi = std::cos(xi_prime);
    const double tau_prime = std::sin(xi_prime) / std::hypot(sinh_eta, cos_xi);
    const double lambda = std::atan2(sinh_eta, cos_xi);
    const double tau = geodetic_tan(tau_prime, e_);
    return GeoPoint{std::atan(tau) / kDegToRad, wrap_degrees(lon0_deg_ + lambda / kDegToRad)};
}

EastNorthBasis TransverseMercator::east_north_basis(GeoPoint point) const {
    constexpr double kStepDeg = 1e-5;
    const PlanePoint p = forward(point);
    const PlanePoint pe = forward(GeoPoint{point.lat_deg, point.lon_deg + kStepDeg});
    const PlanePoint pn = forward(GeoPoint{point.lat_deg + kStepDeg, point.lon_deg});
    const double le = std::hypot(pe.x_m - p.x_m, pe.y_m - p.y_m), ln = std::hypot(pn.x_m - p.x_m, pn.y_m - p.y_m);
    EastNorthBasis basis;
    basis.east_x = (pe.x_m - p.x_m) / le;
    basis.east_y = (pe.y_m - p.y_m) / le;
    basis.north_x = (pn.x_m - p.x_m) / ln;
    basis.north_y = (pn.y_m - p.y_m) / ln;
    return basis;
}

}  // namespace glidepath
