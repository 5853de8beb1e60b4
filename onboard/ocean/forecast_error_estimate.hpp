// What the glider's dives say about the forecast's error, estimated on board
// from the dive history (dive_history.hpp), and the corrected field the replan
// uses. No heap (fixed-size Eigen), no exceptions.
//
// Error model: the truth is the forecast with its features displaced by s,
// stronger or weaker by A, late by `lag` (a tide late, or early if
// negative; within half an M2 period), plus a uniform bias b and a tide the
// forecast lacks, T(t): M2 and K1 harmonics (a cosine and a sine amplitude
// per plane axis), as Merckelbach et al. 2016 fit a DAC series, each fitted
// only once the dives used span half its period (before that its terms stay
// at the prior's zero; their prior spread is tide_sigma_m_s):
//   truth(x, t) ~ b + T(t) + A F(x - s, t - lag).
// The fourteen parameters (b, A, lag, s, T) are fitted by Gauss-Newton
// (maximum a posteriori, a prior of no error; steps limited, so that the lag
// is found from a start of none within half a period) to the dives' innovations:
// each DAC against the model averaged as the glider averaged the current, along the dive's track (dive start to fix), over the depths
// of the yo flown and over the dive's underwater interval; older dives
// weigh less (dac_memory_s). The newest dive is first checked against the
// fit of the others: an innovation beyond dac_gate standard deviations (the
// fit's uncertainty plus the DAC's noise) is rejected, unless the dive
// before was rejected too (then the ocean changed, and both count). What
// the model cannot explain (an eddy the forecast lacks) is left in the
// newest dive's residual, spread around the fix as before
// (dac_length_scale_m, dac_time_scale_s). A displacement within twice its
// standard deviation (or under 500 m) is not applied: it is no information;
// nor is a residual or a tide under 5 mm/s.
// With no forecast (a zero field) this is the DAC series' own model: a
// fading mean, the tides and the newest residual (docs/glider-data.md).
#pragma once

#include <cmath>
#include <cstddef>

#include "base/current_field.hpp"
#include "base/mission_defaults.hpp"
#include "base/transverse_mercator.hpp"
#include "glidepath/units.hpp"
#include "ocean/dive_history.hpp"
#include "ocean/dive_residual_field.hpp"

namespace glidepath {

// b_x, b_y, A, lag (h), s_x, s_y, then per tide (M2, K1) its cosine and sine
// amplitudes on x and y (m/s): cos_x, cos_y, sin_x, sin_y.
inline constexpr int kErrorParameters = 14;
inline constexpr int kTideConstituents = 2;  // M2, K1
inline constexpr int kFirstTideParameter = 6;

// The M2 and K1 periods (s), and M2's angular frequency (rad/s).
inline constexpr double kTidePeriodS[kTideConstituents] = {12.4206 * 3600.0, 23.9345 * 3600.0};
inline constexpr double kM2OmegaRadS = 2.0 * kPi / kTidePeriodS[0];

// One tidal constituent's current (plane x/y) at t: cos(w t) * cos_* + sin(w t) * sin_*,
// t in UTC seconds (cosine and sine from base/cycle_cosine.hpp's table).
struct TideHarmonic {
    double cos_x_m_s = 0.0, cos_y_m_s = 0.0, sin_x_m_s = 0.0, sin_y_m_s = 0.0;
    bool fitted = false;  // the dives spanned half its period
    // The largest speed it reaches (m/s).
    double amplitude_bound_m_s() const {
        return std::sqrt(cos_x_m_s * cos_x_m_s + sin_x_m_s * sin_x_m_s + cos_y_m_s * cos_y_m_s + sin_y_m_s * sin_y_m_s);
    }
};

struct ForecastErrorEstimate {
    double bias_x_m_s = 0.0, bias_y_m_s = 0.0;  // plane x/y
    double amplitude = 1.0;                     // A
    double lag_s = 0.0;                         // the truth is the forecast this much later
    double shift_x_m = 0.0, shift_y_m = 0.0;    // features displaced by this
    TideHarmonic tides[kTideConstituents];       // M2, K1: the tide the forecast lacks
    double sigma[kErrorParameters] = {};        // posterior standard deviations, same order
    std::size_t dives_used = 0, dives_rejected = 0;
    bool newest_rejected = false;
    bool newest_track_known = false, newest_profile_known = false;
    // The newest accepted dive's innovation left after the fit, and where
    // and when it applies (the fix).
    double residual_x_m_s = 0.0, residual_y_m_s = 0.0;
    PlanePoint residual_at;
    double residual_utc_s = 0.0;
    // The newest dive's innovation against the forecast itself (no correction).
    double innovation_x_m_s = 0.0, innovation_y_m_s = 0.0;
    // Every accepted dive's residual after the fit, oldest first: what the
    // correction field (dive_residual_field.hpp) spreads.
    DiveResidual dive_residuals[kMaxHistoryDives];
    std::size_t dive_residual_count = 0;
    double made_utc_s = 0.0;  // the estimate's present

    double bias_m_s() const { return std::hypot(bias_x_m_s, bias_y_m_s); }
    double residual_m_s() const { return std::hypot(residual_x_m_s, residual_y_m_s); }
    double tide_bound_m_s() const { return tides[0].amplitude_bound_m_s() + tides[1].amplitude_bound_m_s(); }
    bool has_tide() const { return tide_bound_m_s() > 0.0; }
};

// What the estimate is told: whether to correct at all, the seabed margin
// of the dives' yos, how fast a dive's weight fades, one DAC's noise and
// the innovation gate (the mission plan's dac_* keys; replan/dac_history.hpp
// reads them from it).
struct EstimateSettings {
    bool dac_correction = true;
    double altitude_margin_m = defaults::kAltitudeMarginM;
    double dac_memory_s = defaults::kDacMemoryS;
    double dac_noise_m_s = defaults::kDacNoiseMS;
    double dac_gate = defaults::kDacGate;
    double tide_sigma_m_s = defaults::kDacTideSigmaMS;  // the tidal terms' prior spread
    bool dive_residuals = false;  // keep every accepted dive's residual (for the correction field)
};

// Estimates the error of `forecast` from `history` (its newest dive just
// added; its `rejected` flag is set here). `frame` maps the history's
// positions to the forecast's plane.
ForecastErrorEstimate estimate_forecast_error(const CurrentField& forecast, const TransverseMercator& frame,
                                              DacHistory& history, const EstimateSettings& settings, double now_utc_s);

// The tide the estimate adds at t (plane x/y, m/s).
void estimated_tide(const ForecastErrorEstimate& estimate, double t_utc_s, double& u_m_s, double& v_m_s);

// The forecast as the estimate corrects it:
//   A F(x - s, t - lag) + b + T(t) + residual * exp(-|x - fix| / L - |t - t_fix| / T).
// Where the displaced point has no current the forecast at x is used; land
// and seabed stay the forecast's.
class EstimatedField final : public CurrentField {
public:
    // `hold_until_utc_s`: the field's last time is at least this (the
    // forecast's last currents held beyond its end).
    // `residual_field`: when given (built, not empty; it must outlive this),
    // the dives' correction field (dive_residual_field.hpp) in place of the
    // newest residual.
    EstimatedField(const CurrentField& forecast, const ForecastErrorEstimate& estimate, double length_scale_m,
                   double time_scale_s, double hold_until_utc_s = -1e300, const DiveResidualField* residual_field = nullptr);
    CurrentSample sample(double x_m, double y_m, double depth_m, double t_utc_s) const override;
    double seabed_depth_m(double x_m, double y_m) const override { return forecast_.seabed_depth_m(x_m, y_m); }
    // Unshifted, the forecast's own answer at the lagged time, corrected.
    WaterSample sample_in_water(double x_m, double y_m, double nominal_depth_m, double altitude_margin_m,
                                double t_utc_s) const override;
    double speed_bound_m_s() const override { return amplitude_ * forecast_.speed_bound_m_s() + added_m_s_; }
    double directional_bound_m_s(double ex, double ey) const override {
        return amplitude_ * forecast_.directional_bound_m_s(ex, ey) + added_m_s_;
    }
    bool varies_with_depth() const override { return forecast_.varies_with_depth(); }
    bool has_seabed_depths() const override { return forecast_.has_seabed_depths(); }
    // The forecast's times and the same shifted by the lag: a fix at the
    // forecast's first step is inside whichever way the lag goes (outside
    // the shifted times the forecast's end steps are held).
    double first_time_utc_s() const override { return std::fmin(forecast_.first_time_utc_s(), forecast_.first_time_utc_s() + lag_s_); }
    double last_time_utc_s() const override {
        return std::fmax(hold_until_utc_s_, std::fmax(forecast_.last_time_utc_s(), forecast_.last_time_utc_s() + lag_s_));
    }

private:
    // The corrections: amplitude and bias here, then (when there are any)
    // the tide and the residuals.
    void correct(CurrentSample& c, double x_m, double y_m, double t_utc_s) const {
        c.u_m_s = amplitude_ * c.u_m_s + estimate_.bias_x_m_s;
        c.v_m_s = amplitude_ * c.v_m_s + estimate_.bias_y_m_s;
        if (tide_ || newest_residual_ || residual_field_ != nullptr) add_terms(c, x_m, y_m, t_utc_s);
    }
    void add_terms(CurrentSample& c, double x_m, double y_m, double t_utc_s) const;

    const CurrentField& forecast_;
    ForecastErrorEstimate estimate_;
    double amplitude_, lag_s_, added_m_s_;
    bool shifted_, tide_;
    double length_scale_m_, time_scale_s_;
    double hold_until_utc_s_;
    bool newest_residual_;                   // the newest residual spread around the fix
    const DiveResidualField* residual_field_;  // or every dive's (null: not)
};

}  // namespace glidepath
