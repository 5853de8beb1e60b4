#include "ocean/forecast_error_estimate.hpp"

// Fixed-size matrices only: any heap allocation inside Eigen is an error.
#define EIGEN_NO_MALLOC
#include <Eigen/Dense>

#include <cmath>

#include "base/cycle_cosine.hpp"

namespace glidepath {

namespace {

using Parameters = Eigen::Matrix<double, kErrorParameters, 1>;
using Information = Eigen::Matrix<double, kErrorParameters, kErrorParameters>;
using Jacobian = Eigen::Matrix<double, 2, kErrorParameters>;

// Prior standard deviations: bias (m/s), amplitude, lag (h), shift (m);
// each tide's four amplitudes take EstimateSettings::tide_sigma_m_s.
constexpr double kPriorSigma[kFirstTideParameter] = {0.10, 0.10, 0.5, 3.0, 10000.0, 10000.0};
// A constituent is fitted once the dives used span this share of its period.
constexpr double kTideSpanOfPeriod = 0.5;
// A residual or a tide under this (m/s) is not applied: it changes no route, and costs every sample.
constexpr double kCorrectionFloorMS = 0.005;
// The residual is spread this many length and time scales at most (its weight there: 1.2e-4).
constexpr double kResidualCutoff = 9.0;
constexpr int kDiveTimes = 6, kDiveDepths = 4;  // samples along a dive and through its yo
constexpr double kTimeStepS = 1800.0;           // dF/dt by central differences over +-this
constexpr double kSpaceStepM = 2000.0;          // dF/dx, dF/dy likewise
constexpr int kIterations = 10;
constexpr double kMaxShiftStepM = 10000.0, kMaxShiftM = 50000.0;
constexpr double kMaxLagStepH = 1.5, kMaxLagH = 6.2;  // within half an M2 period

Parameters prior_mean() {
    Parameters theta = Parameters::Zero();
    theta(2) = 1.0;
    return theta;
}

// One dive in the forecast's plane, with its measured DAC (plane x/y).
struct Dive {
    PlanePoint start, end;
    double t0 = 0.0, t1 = 0.0, top_m = 0.0, bottom_m = 0.0;
    Eigen::Vector2d dac;
    double weight = 0.0;  // 1 / noise^2, fading with age
};

Dive plane_dive(const DiveRecord& d, const TransverseMercator& frame, const EstimateSettings& settings, double now_utc_s) {
    Dive dive;
    dive.start = frame.forward(GeoPoint{d.start_lat_deg, d.start_lon_deg});
    dive.end = frame.forward(GeoPoint{d.end_lat_deg, d.end_lon_deg});
    dive.t0 = d.start_utc_s;
    dive.t1 = d.end_utc_s;
    dive.top_m = d.climb_to_m;
    dive.bottom_m = d.dive_to_m;
    const PlanePoint dac = frame.east_north_basis(GeoPoint{d.end_lat_deg, d.end_lon_deg}).to_plane(d.dac_east_m_s, d.dac_north_m_s);
    dive.dac = Eigen::Vector2d(dac.x_m, dac.y_m);
    const double age_s = now_utc_s - d.end_utc_s;
    dive.weight = std::exp(-(age_s > 0 ? age_s : 0.0) / settings.dac_memory_s) / (settings.dac_noise_m_s * settings.dac_noise_m_s);
    return dive;
}

Eigen::Vector2d at(const CurrentField& field, double x, double y, double z, double t, bool& valid) {
    const CurrentSample c = field.sample(x, y, z, t);
    valid = has_current(c.status);
    return Eigen::Vector2d(c.u_m_s, c.v_m_s);
}

// Which tidal constituents are fitted (the dives used span half their period).
struct TideTerms {
    bool fitted[kTideConstituents] = {};
};

TideTerms tides_spanned(const Dive* dives, const bool* use, std::size_t count) {
    TideTerms terms;
    double first = 0.0, last = 0.0;
    bool any = false;
    for (std::size_t i = 0; i < count; ++i) {
        if (!use[i]) continue;
        first = any && first < dives[i].t0 ? first : dives[i].t0;
        last = any && last > dives[i].t1 ? last : dives[i].t1;
        any = true;
    }
    for (int k = 0; k < kTideConstituents; ++k) {
        terms.fitted[k] = any && last - first >= kTideSpanOfPeriod * kTidePeriodS[k];
    }
    return terms;
}

// The model's dive average h(theta) and its Jacobian; false if no sample
// along the dive has water. theta = (b_x, b_y, A, lag in hours, s_x, s_y,
// tides): the model is b + T(t) + A F(x - s, t - lag), T's unfitted
// constituents left out.
bool dive_model(const CurrentField& forecast, const Dive& dive, const Parameters& theta, double altitude_margin_m,
                const TideTerms& tides, Eigen::Vector2d& h, Jacobian& jacobian) {
    h.setZero();
    jacobian.setZero();
    int count = 0;
    const double amplitude = theta(2), lag_s = theta(3) * 3600.0;
    for (int k = 0; k < kDiveTimes; ++k) {
        const double f = (k + 0.5) / kDiveTimes;
        const double t_true = dive.t0 + f * (dive.t1 - dive.t0);
        const double t = t_true - lag_s;
        const double x = dive.start.x_m + f * (dive.end.x_m - dive.start.x_m);
        const double y = dive.start.y_m + f * (dive.end.y_m - dive.start.y_m);
        const double seabed = forecast.seabed_depth_m(x, y);
        if (seabed < 0.0) continue;
        double bottom = dive.bottom_m < seabed - altitude_margin_m ? dive.bottom_m : seabed - altitude_margin_m;
        if (bottom < dive.top_m) bottom = dive.top_m;
        // The tide's terms at this time (the same at every depth).
        Eigen::Vector2d tide = Eigen::Vector2d::Zero();
        double tide_cos[kTideConstituents] = {}, tide_sin[kTideConstituents] = {};
        for (int c = 0; c < kTideConstituents; ++c) {
            if (!tides.fitted[c]) continue;
            const int p = kFirstTideParameter + 4 * c;
            const CosineSine phase = cycle_cosine_sine(t_true / kTidePeriodS[c]);
            tide_cos[c] = phase.cos;
            tide_sin[c] = phase.sin;
            tide += tide_cos[c] * Eigen::Vector2d(theta(p), theta(p + 1)) + tide_sin[c] * Eigen::Vector2d(theta(p + 2), theta(p + 3));
        }
        for (int j = 0; j < kDiveDepths; ++j) {
            const double z = dive.top_m + (j + 0.5) / kDiveDepths * (bottom - dive.top_m);
            double sx = x - theta(4), sy = y - theta(5);
            bool valid = false;
            Eigen::Vector2d value = at(forecast, sx, sy, z, t, valid);
            if (!valid) {
                sx = x, sy = y;
                value = at(forecast, sx, sy, z, t, valid);
                if (!valid) continue;
            }
            bool later_ok = false, earlier_ok = false;
            const Eigen::Vector2d later = at(forecast, sx, sy, z, t + kTimeStepS, later_ok);
            const Eigen::Vector2d earlier = at(forecast, sx, sy, z, t - kTimeStepS, earlier_ok);
            const Eigen::Vector2d d_dt = later_ok && earlier_ok ? Eigen::Vector2d((later - earlier) / (2.0 * kTimeStepS))
                                                                 : Eigen::Vector2d::Zero();
            bool east_ok = false, west_ok = false, north_ok = false, south_ok = false;
            const Eigen::Vector2d east = at(forecast, sx + kSpaceStepM, sy, z, t, east_ok);
            const Eigen::Vector2d west = at(forecast, sx - kSpaceStepM, sy, z, t, west_ok);
            const Eigen::Vector2d north = at(forecast, sx, sy + kSpaceStepM, z, t, north_ok);
            const Eigen::Vector2d south = at(forecast, sx, sy - kSpaceStepM, z, t, south_ok);
            const Eigen::Vector2d d_dx = east_ok && west_ok ? Eigen::Vector2d((east - west) / (2.0 * kSpaceStepM)) : Eigen::Vector2d::Zero();
            const Eigen::Vector2d d_dy = north_ok && south_ok ? Eigen::Vector2d((north - south) / (2.0 * kSpaceStepM)) : Eigen::Vector2d::Zero();
            h += Eigen::Vector2d(theta(0), theta(1)) + tide + amplitude * value;
            jacobian(0, 0) += 1.0;
            jacobian(1, 1) += 1.0;
            for (int c = 0; c < kTideConstituents; ++c) {
                const int p = kFirstTideParameter + 4 * c;
                jacobian(0, p) += tide_cos[c];
                jacobian(1, p + 1) += tide_cos[c];
                jacobian(0, p + 2) += tide_sin[c];
                jacobian(1, p + 3) += tide_sin[c];
            }
            jacobian.col(2) += value;
            jacobian.col(3) -= amplitude * 3600.0 * d_dt;  // d F(t - lag) / d lag_h
            jacobian.col(4) -= amplitude * d_dx;           // d F(x - s) / d s_x = -dF/dx
            jacobian.col(5) -= amplitude * d_dy;
            ++count;
        }
    }
    if (count == 0) return false;
    h /= count;
    jacobian /= count;
    return true;
}

Information prior_information(double tide_sigma_m_s) {
    Information a = Information::Zero();
    for (int k = 0; k < kErrorParameters; ++k) {
        const double sigma = k < kFirstTideParameter ? kPriorSigma[k] : tide_sigma_m_s;
        a(k, k) = 1.0 / (sigma * sigma);
    }
    return a;
}

// The maximum a posteriori fit over dives[0, count) (rejected ones left
// out), from `theta`; `information` receives the posterior information.
void fit(const CurrentField& forecast, const Dive* dives, const bool* use, std::size_t count, double altitude_margin_m,
         const TideTerms& tides, double tide_sigma_m_s, Parameters& theta, Information& information, std::size_t& used) {
    const Information prior = prior_information(tide_sigma_m_s);
    const Parameters mean = prior_mean();
    for (int iteration = 0; iteration < kIterations; ++iteration) {
        information = prior;
        Parameters gradient = prior * (mean - theta);
        used = 0;
        for (std::size_t i = 0; i < count; ++i) {
            if (!use[i]) continue;
            Eigen::Vector2d h;
            Jacobian jacobian;
            if (!dive_model(forecast, dives[i], theta, altitude_margin_m, tides, h, jacobian)) continue;
            information += dives[i].weight * jacobian.transpose() * jacobian;
            gradient += dives[i].weight * jacobian.transpose() * (dives[i].dac - h);
            ++used;
        }
        Parameters step = information.ldlt().solve(gradient);
        const double shift_step = std::hypot(step(4), step(5));
        if (shift_step > kMaxShiftStepM) step.tail<2>() *= kMaxShiftStepM / shift_step;
        if (std::fabs(step(3)) > kMaxLagStepH) step(3) = step(3) > 0 ? kMaxLagStepH : -kMaxLagStepH;
        theta += step;
        const double shift = std::hypot(theta(4), theta(5));
        if (shift > kMaxShiftM) theta.tail<2>() *= kMaxShiftM / shift;
        if (std::fabs(theta(3)) > kMaxLagH) theta(3) = theta(3) > 0 ? kMaxLagH : -kMaxLagH;
        if (theta(2) < 0.0) theta(2) = 0.0;
        const bool settled = std::fabs(step(0)) + std::fabs(step(1)) < 1e-4 && std::fabs(step(2)) < 1e-3 &&
                             std::fabs(step(3)) < 0.01 && shift_step < 10.0 &&
                             step.segment<4 * kTideConstituents>(kFirstTideParameter).cwiseAbs().maxCoeff() < 1e-4;
        if (settled) break;
    }
}

}  // namespace


ForecastErrorEstimate estimate_forecast_error(const CurrentField& forecast, const TransverseMercator& frame,
                                              DacHistory& history, const EstimateSettings& settings, double now_utc_s) {
    ForecastErrorEstimate estimate;
    estimate.made_utc_s = now_utc_s;
    if (history.count == 0) return estimate;
    Dive dives[kMaxHistoryDives];
    bool use[kMaxHistoryDives];
    const std::size_t n = history.count;
    for (std::size_t i = 0; i < n; ++i) {
        dives[i] = plane_dive(history.dives[i], frame, settings, now_utc_s);
        use[i] = !history.dives[i].rejected;
    }
    DiveRecord& newest = history.newest();
    estimate.newest_track_known = newest.track_known;
    estimate.newest_profile_known = newest.profile_known;
    const Dive& last = dives[n - 1];
    Eigen::Vector2d h;
    Jacobian jacobian;
    const Parameters mean = prior_mean();
    const TideTerms no_tides;
    if (!dive_model(forecast, last, mean, settings.altitude_margin_m, no_tides, h, jacobian)) {
        newest.rejected = true;  // no water along it in the forecast: nothing to compare
        estimate.newest_rejected = true;
    } else {
        estimate.innovation_x_m_s = last.dac(0) - h(0);
        estimate.innovation_y_m_s = last.dac(1) - h(1);
    }
    if (!settings.dac_correction) return estimate;

    // The others' fit, and the newest dive's innovation against it.
    Parameters theta = mean;
    Information information;
    std::size_t used = 0;
    use[n - 1] = false;
    TideTerms tides = tides_spanned(dives, use, n - 1);
    fit(forecast, dives, use, n - 1, settings.altitude_margin_m, tides, settings.tide_sigma_m_s, theta, information, used);
    if (!estimate.newest_rejected && dive_model(forecast, last, theta, settings.altitude_margin_m, tides, h, jacobian)) {
        const Eigen::Vector2d innovation = last.dac - h;
        const Eigen::Matrix2d spread = jacobian * information.ldlt().solve(jacobian.transpose()) +
                                       settings.dac_noise_m_s * settings.dac_noise_m_s * Eigen::Matrix2d::Identity();
        const double distance2 = innovation.dot(spread.ldlt().solve(innovation));
        const bool previous_rejected = n >= 2 && history.dives[n - 2].rejected;
        newest.rejected = false;
        if (distance2 > settings.dac_gate * settings.dac_gate) {
            if (previous_rejected) {
                history.dives[n - 2].rejected = false;  // two in a row: the ocean changed
                use[n - 2] = true;
            } else {
                newest.rejected = true;
            }
        }
        estimate.newest_rejected = newest.rejected;
    }
    use[n - 1] = !newest.rejected;
    if (!newest.rejected) {
        tides = tides_spanned(dives, use, n);
        fit(forecast, dives, use, n, settings.altitude_margin_m, tides, settings.tide_sigma_m_s, theta, information, used);
    }

    estimate.bias_x_m_s = theta(0), estimate.bias_y_m_s = theta(1);
    estimate.amplitude = theta(2), estimate.lag_s = theta(3) * 3600.0;
    estimate.shift_x_m = theta(4), estimate.shift_y_m = theta(5);
    for (int c = 0; c < kTideConstituents; ++c) {
        const int p = kFirstTideParameter + 4 * c;
        TideHarmonic& tide = estimate.tides[c];
        tide.fitted = tides.fitted[c];
        if (!tide.fitted) continue;
        tide.cos_x_m_s = theta(p), tide.cos_y_m_s = theta(p + 1);
        tide.sin_x_m_s = theta(p + 2), tide.sin_y_m_s = theta(p + 3);
        if (tide.amplitude_bound_m_s() < kCorrectionFloorMS) tide.cos_x_m_s = tide.cos_y_m_s = tide.sin_x_m_s = tide.sin_y_m_s = 0.0;
    }
    const Information covariance = information.ldlt().solve(Information::Identity());
    for (int k = 0; k < kErrorParameters; ++k) estimate.sigma[k] = std::sqrt(covariance(k, k) > 0 ? covariance(k, k) : 0.0);
    estimate.dives_used = used;
    for (std::size_t i = 0; i < n; ++i) estimate.dives_rejected += history.dives[i].rejected ? 1u : 0u;
    // A displacement component within twice its own uncertainty (or under 500 m, below
    // a tile's resolution) is not applied: it is no information, and costs a sample each.
    if (std::fabs(estimate.shift_x_m) < 2.0 * estimate.sigma[4]) estimate.shift_x_m = 0.0;
    if (std::fabs(estimate.shift_y_m) < 2.0 * estimate.sigma[5]) estimate.shift_y_m = 0.0;
    if (std::hypot(estimate.shift_x_m, estimate.shift_y_m) < 500.0) estimate.shift_x_m = estimate.shift_y_m = 0.0;
    // Every accepted dive's residual, for the correction field.
    for (std::size_t i = 0; i < n && settings.dive_residuals; ++i) {
        if (!use[i] || !dive_model(forecast, dives[i], theta, settings.altitude_margin_m, tides, h, jacobian)) continue;
        DiveResidual& r = estimate.dive_residuals[estimate.dive_residual_count++];
        r.at = PlanePoint{0.5 * (dives[i].start.x_m + dives[i].end.x_m), 0.5 * (dives[i].start.y_m + dives[i].end.y_m)};
        r.utc_s = 0.5 * (dives[i].t0 + dives[i].t1);
        r.x_m_s = dives[i].dac(0) - h(0);
        r.y_m_s = dives[i].dac(1) - h(1);
    }
    if (!newest.rejected && dive_model(forecast, last, theta, settings.altitude_margin_m, tides, h, jacobian)) {
        const Eigen::Vector2d residual = last.dac - h;
        if (residual.norm() > kCorrectionFloorMS) {
            estimate.residual_x_m_s = residual(0);
            estimate.residual_y_m_s = residual(1);
            estimate.residual_at = last.end;
            estimate.residual_utc_s = now_utc_s;
        }
    }
    return estimate;
}

void estimated_tide(const ForecastErrorEstimate& estimate, double t_utc_s, double& u_m_s, double& v_m_s) {
    u_m_s = v_m_s = 0.0;
    for (int c = 0; c < kTideConstituents; ++c) {
        const TideHarmonic& tide = estimate.tides[c];
        if (!tide.fitted) continue;
        const CosineSine phase = cycle_cosine_sine(t_utc_s / kTidePeriodS[c]);
        u_m_s += tide.cos_x_m_s * phase.cos + tide.sin_x_m_s * phase.sin;
        v_m_s += tide.cos_y_m_s * phase.cos + tide.sin_y_m_s * phase.sin;
    }
}

EstimatedField::EstimatedField(const CurrentField& forecast, const ForecastErrorEstimate& estimate, double length_scale_m,
                               double time_scale_s, double hold_until_utc_s, const DiveResidualField* residual_field)
    : forecast_(forecast),
      estimate_(estimate),
      amplitude_(estimate.amplitude),
      lag_s_(estimate.lag_s),
      added_m_s_(estimate.bias_m_s() + estimate.residual_m_s() + estimate.tide_bound_m_s()),
      shifted_(estimate.shift_x_m != 0.0 || estimate.shift_y_m != 0.0),
      tide_(estimate.has_tide()),
      length_scale_m_(length_scale_m > 0 ? length_scale_m : 1.0),
      time_scale_s_(time_scale_s > 0 ? time_scale_s : 1.0),
      hold_until_utc_s_(hold_until_utc_s),
      newest_residual_(estimate.residual_x_m_s != 0.0 || estimate.residual_y_m_s != 0.0),
      residual_field_(residual_field != nullptr && !residual_field->empty() ? residual_field : nullptr) {
    if (residual_field_ == nullptr) return;
    newest_residual_ = false;
    added_m_s_ = estimate.bias_m_s() + residual_field_->bound_m_s() + estimate.tide_bound_m_s();
}

CurrentSample EstimatedField::sample(double x_m, double y_m, double depth_m, double t_utc_s) const {
    const double t = t_utc_s - lag_s_;
    CurrentSample c;
    if (shifted_) {
        // Navigability is the forecast's own at (x, y); the current comes
        // from where the feature was forecast.
        const double seabed = forecast_.seabed_depth_m(x_m, y_m);
        if (seabed < 0.0 || depth_m > seabed) return forecast_.sample(x_m, y_m, depth_m, t_utc_s);
        c = forecast_.sample(x_m - estimate_.shift_x_m, y_m - estimate_.shift_y_m, depth_m, t);
        if (!has_current(c.status)) c = forecast_.sample(x_m, y_m, depth_m, t);
    } else {
        c = forecast_.sample(x_m, y_m, depth_m, t);
    }
    if (!has_current(c.status)) return c;
    correct(c, x_m, y_m, t_utc_s);
    return c;
}

WaterSample EstimatedField::sample_in_water(double x_m, double y_m, double nominal_depth_m, double altitude_margin_m,
                                            double t_utc_s) const {
    // Navigability never depends on time, so the forecast's at the lagged
    // time is the forecast's; displaced, sample() takes the current elsewhere.
    if (shifted_) return CurrentField::sample_in_water(x_m, y_m, nominal_depth_m, altitude_margin_m, t_utc_s);
    WaterSample result = forecast_.sample_in_water(x_m, y_m, nominal_depth_m, altitude_margin_m, t_utc_s - lag_s_);
    if (result.water && has_current(result.current.status)) correct(result.current, x_m, y_m, t_utc_s);
    return result;
}

void EstimatedField::add_terms(CurrentSample& c, double x_m, double y_m, double t_utc_s) const {
    if (tide_) {
        double tide_u = 0.0, tide_v = 0.0;
        estimated_tide(estimate_, t_utc_s, tide_u, tide_v);
        c.u_m_s += tide_u;
        c.v_m_s += tide_v;
    }
    if (residual_field_ != nullptr) residual_field_->add_to(x_m, y_m, t_utc_s, c.u_m_s, c.v_m_s);
    if (newest_residual_) {
        // Beyond kResidualCutoff scales (in time, then in all) the residual's weight is under
        // exp(-9) = 1.2e-4: left out, without the distance and the exponential.
        const double time_part = std::fabs(t_utc_s - estimate_.residual_utc_s) / time_scale_s_;
        if (time_part < kResidualCutoff) {
            const double exponent =
                std::hypot(x_m - estimate_.residual_at.x_m, y_m - estimate_.residual_at.y_m) / length_scale_m_ + time_part;
            if (exponent < kResidualCutoff) {
                const double weight = std::exp(-exponent);
                c.u_m_s += estimate_.residual_x_m_s * weight;
                c.v_m_s += estimate_.residual_y_m_s * weight;
            }
        }
    }
}

}  // namespace glidepath
