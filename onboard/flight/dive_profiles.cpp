#include "flight/dive_profiles.hpp"

#include <cmath>

namespace glidepath {

namespace {

double level(double first, double last, std::size_t index, std::size_t count) {
    return count <= 1 ? first : first + (last - first) * static_cast<double>(index) / static_cast<double>(count - 1);
}

}  // namespace

Status DiveProfileSet::build(const DiveProfileParameters& p) {
    count_ = 0;
    const bool finite = std::isfinite(p.min_depth_m) && std::isfinite(p.max_depth_m) &&
                        std::isfinite(p.max_climb_to_m) && std::isfinite(p.min_amplitude_m);
    if (!finite || p.min_depth_m < 0.0 || p.max_depth_m <= p.min_depth_m || p.max_climb_to_m < p.min_depth_m ||
        p.min_amplitude_m <= 0.0 || p.min_depth_m + p.min_amplitude_m > p.max_depth_m || p.climb_to_levels == 0 ||
        p.dive_to_levels == 0) {
        return Status::invalid_parameters;
    }
    const double first_dive_to = p.dive_to_levels == 1 ? p.max_depth_m : p.min_depth_m + p.min_amplitude_m;
    for (std::size_t c = 0; c < p.climb_to_levels; ++c) {
        const double climb_to = level(p.min_depth_m, p.max_climb_to_m, c, p.climb_to_levels);
        for (std::size_t d = 0; d < p.dive_to_levels; ++d) {
            const double dive_to = level(first_dive_to, p.max_depth_m, d, p.dive_to_levels);
            if (dive_to - climb_to < p.min_amplitude_m - 1e-9) continue;
            if (count_ == kMaxDiveProfiles) {
                count_ = 0;
                return Status::capacity_too_small;
            }
            profiles_[count_++] = DiveProfile{climb_to, dive_to};
        }
    }
    return count_ > 0 ? Status::ok : Status::invalid_parameters;
}

void DiveProfileSet::set_single(const DiveProfile& profile) {
    profiles_[0] = profile;
    count_ = 1;
}

}  // namespace glidepath
