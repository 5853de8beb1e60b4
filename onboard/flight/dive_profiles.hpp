// The set of dive profiles a leg is costed with (the paper's Section III.B,
// Fig. 4): every pair of a climb-to and a dive-to depth from evenly spaced
// levels whose amplitude is at least the minimum. Fixed capacity, no heap.
#pragma once

#include <cstddef>
#include <cstdint>

#include "glidepath/status.hpp"

namespace glidepath {

struct DiveProfile {
    double climb_to_m = 0.0;  // shallowest depth of each yo (top of the saw-tooth)
    double dive_to_m = 0.0;   // deepest depth of each yo
    double amplitude_m() const { return dive_to_m - climb_to_m; }
};

struct DiveProfileParameters {
    double min_depth_m = 0.0;        // z_min: shallowest climb-to depth
    double max_depth_m = 200.0;      // z_max: deepest dive-to depth
    double max_climb_to_m = 100.0;   // z_climb-to_max
    double min_amplitude_m = 50.0;   // z_minRange: dive-to minus climb-to, at least
    std::uint8_t climb_to_levels = 3;  // n_climb-to_levels, from min_depth to max_climb_to
    std::uint8_t dive_to_levels = 4;   // n_dive-to_levels, from min_depth + min_amplitude to max_depth
};

inline constexpr std::size_t kMaxDiveProfiles = 64;

class DiveProfileSet {
public:
    // Builds the set; invalid_parameters if depths are inconsistent or no
    // profile results, capacity_too_small beyond kMaxDiveProfiles.
    [[nodiscard]] Status build(const DiveProfileParameters& parameters);
    // A set of exactly one profile.
    void set_single(const DiveProfile& profile);

    std::size_t size() const { return count_; }
    const DiveProfile& operator[](std::size_t index) const { return profiles_[index]; }

private:
    DiveProfile profiles_[kMaxDiveProfiles];
    std::size_t count_ = 0;
};

}  // namespace glidepath
