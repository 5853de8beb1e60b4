#include "ocean/dive_residual_field.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace glidepath {

namespace {

constexpr int kMax = static_cast<int>(kMaxHistoryDives);
constexpr double kReachLengths = 4.0;  // beyond 4 L of every dive its weight is under exp(-4)
using Covariance = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;
using Residuals = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMax, 2>;

double distance_m(PlanePoint a, PlanePoint b) {
    const double dx = a.x_m - b.x_m, dy = a.y_m - b.y_m;
    return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

void DiveResidualField::build(const DiveResidual* residuals, std::size_t count, const ResidualFieldScales& scales,
                              double now_utc_s) {
    empty_ = true;
    bound_m_s_ = 0.0;
    if (count == 0 || count > kMaxHistoryDives || !(scales.length_m > 0.0) || !(scales.time_s > 0.0) ||
        !(scales.signal_m_s > 0.0) || !(scales.noise_m_s > 0.0)) {
        return;
    }
    const int n = static_cast<int>(count);
    const double s2 = scales.signal_m_s * scales.signal_m_s;
    Covariance k(n, n);
    Residuals r(n, 2);
    double x_min = residuals[0].at.x_m, x_max = x_min, y_min = residuals[0].at.y_m, y_max = y_min;
    for (int i = 0; i < n; ++i) {
        const DiveResidual& a = residuals[i];
        r(i, 0) = a.x_m_s;
        r(i, 1) = a.y_m_s;
        x_min = a.at.x_m < x_min ? a.at.x_m : x_min;
        x_max = a.at.x_m > x_max ? a.at.x_m : x_max;
        y_min = a.at.y_m < y_min ? a.at.y_m : y_min;
        y_max = a.at.y_m > y_max ? a.at.y_m : y_max;
        for (int j = 0; j < n; ++j) {
            const DiveResidual& b = residuals[j];
            k(i, j) = s2 * std::exp(-distance_m(a.at, b.at) / scales.length_m - std::fabs(a.utc_s - b.utc_s) / scales.time_s);
        }
        k(i, i) += scales.noise_m_s * scales.noise_m_s;
    }
    const Eigen::LDLT<Covariance> solver(k);
    if (solver.info() != Eigen::Success) return;
    const Residuals weights = solver.solve(r);
    // The grid: square, over the dives and 4 L around them.
    const double reach_m = kReachLengths * scales.length_m;
    x0_m_ = x_min - reach_m;
    y0_m_ = y_min - reach_m;
    const double side_m = std::fmax(x_max - x_min, y_max - y_min) + 2.0 * reach_m;
    spacing_m_ = side_m / (kGridNodes - 1);
    now_utc_s_ = now_utc_s;
    time_s_ = scales.time_s;
    signal_m_s_ = scales.signal_m_s;
    Column at_node(n);
    for (int iy = 0; iy < kGridNodes; ++iy) {
        for (int ix = 0; ix < kGridNodes; ++ix) {
            const PlanePoint node{x0_m_ + ix * spacing_m_, y0_m_ + iy * spacing_m_};
            for (int i = 0; i < n; ++i) {
                const double age_s = now_utc_s - residuals[i].utc_s;
                at_node(i) = s2 * std::exp(-distance_m(node, residuals[i].at) / scales.length_m -
                                           (age_s > 0.0 ? age_s : -age_s) / scales.time_s);
            }
            const double u = at_node.dot(weights.col(0)), v = at_node.dot(weights.col(1));
            u_m_s_[iy][ix] = static_cast<float>(u);
            v_m_s_[iy][ix] = static_cast<float>(v);
            const double explained = at_node.dot(solver.solve(at_node));
            spread_m_s_[iy][ix] = static_cast<float>(std::sqrt(s2 - explained > 0.0 ? s2 - explained : 0.0));
            const double speed = std::sqrt(u * u + v * v);
            bound_m_s_ = speed > bound_m_s_ ? speed : bound_m_s_;
        }
    }
    bound_m_s_ += 1e-6;  // above the floats' rounding
    empty_ = false;
}

bool DiveResidualField::locate(double x_m, double y_m, int& ix, int& iy, double& fx, double& fy) const {
    const double gx = (x_m - x0_m_) / spacing_m_, gy = (y_m - y0_m_) / spacing_m_;
    if (!(gx >= 0.0 && gy >= 0.0 && gx <= kGridNodes - 1 && gy <= kGridNodes - 1)) return false;
    ix = static_cast<int>(gx);
    iy = static_cast<int>(gy);
    if (ix > kGridNodes - 2) ix = kGridNodes - 2;
    if (iy > kGridNodes - 2) iy = kGridNodes - 2;
    fx = gx - ix;
    fy = gy - iy;
    return true;
}

void DiveResidualField::add_to(double x_m, double y_m, double t_utc_s, double& u_m_s, double& v_m_s) const {
    int ix = 0, iy = 0;
    double fx = 0.0, fy = 0.0;
    if (empty_ || !locate(x_m, y_m, ix, iy, fx, fy)) return;
    const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
    const double fade = t_utc_s > now_utc_s_ ? std::exp(-(t_utc_s - now_utc_s_) / time_s_) : 1.0;
    u_m_s += fade * (w00 * u_m_s_[iy][ix] + w10 * u_m_s_[iy][ix + 1] + w01 * u_m_s_[iy + 1][ix] + w11 * u_m_s_[iy + 1][ix + 1]);
    v_m_s += fade * (w00 * v_m_s_[iy][ix] + w10 * v_m_s_[iy][ix + 1] + w01 * v_m_s_[iy + 1][ix] + w11 * v_m_s_[iy + 1][ix + 1]);
}

double DiveResidualField::spread_m_s(double x_m, double y_m) const {
    int ix = 0, iy = 0;
    double fx = 0.0, fy = 0.0;
    if (empty_ || !locate(x_m, y_m, ix, iy, fx, fy)) return signal_m_s_;
    return (1 - fx) * (1 - fy) * spread_m_s_[iy][ix] + fx * (1 - fy) * spread_m_s_[iy][ix + 1] +
           (1 - fx) * fy * spread_m_s_[iy + 1][ix] + fx * fy * spread_m_s_[iy + 1][ix + 1];
}

}  // namespace glidepath
