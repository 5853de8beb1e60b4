// The "true" ocean with the coastline as land, for the harness: a glider
// whose position falls in a 100 m cell the shoreline passes within 20 m of
// has run aground there (the sample is land, the seabed above the
// surface), whatever the forecast's grid says. Everywhere else the truth
// itself answers.
#pragma once

#include <cstdint>
#include <unordered_set>

#include "base/current_field.hpp"
#include "search/coastline_clearance.hpp"

namespace glidepath {

inline constexpr double kGroundingCellM = 100.0;
inline constexpr double kGroundingReachM = 20.0;

class CoastlineGroundedField : public CurrentField {
public:
    // `truth` must outlive this; `coast` is read once (its blocked_within_m ignored).
    CoastlineGroundedField(const CurrentField& truth, const Coastline& coast);

    bool aground(double x_m, double y_m) const;

    CurrentSample sample(double x_m, double y_m, double depth_m, double t_utc_s) const override;
    double seabed_depth_m(double x_m, double y_m) const override;
    double speed_bound_m_s() const override { return truth_.speed_bound_m_s(); }
    double directional_bound_m_s(double ex, double ey) const override { return truth_.directional_bound_m_s(ex, ey); }
    CurrentBounds bounds_within(double x0_m, double y0_m, double x1_m, double y1_m) const override {
        return truth_.bounds_within(x0_m, y0_m, x1_m, y1_m);
    }
    bool varies_with_depth() const override { return truth_.varies_with_depth(); }
    bool has_seabed_depths() const override { return truth_.has_seabed_depths(); }
    double first_time_utc_s() const override { return truth_.first_time_utc_s(); }
    double last_time_utc_s() const override { return truth_.last_time_utc_s(); }

private:
    static std::uint64_t key(std::int64_t i, std::int64_t j) {
        return (static_cast<std::uint64_t>(i + (1ll << 31)) << 32) | static_cast<std::uint64_t>(j + (1ll << 31));
    }
    const CurrentField& truth_;
    double x0_m_ = 0.0, y0_m_ = 0.0;
    std::unordered_set<std::uint64_t> cells_;
};

}  // namespace glidepath
