#include "replan/commanded_displacement.hpp"

#include <cmath>

namespace glidepath {

DisplacementStep displace_step(const PlanningSpace& space, const PlanePoint* planned, const PlanePoint* passed_at,
                               std::size_t count, bool flight_arrived, PlanePoint* commanded) {
    DisplacementStep step;
    for (std::size_t k = 0; k < count; ++k) {
        if (!std::isfinite(passed_at[k].x_m)) {
            if (!flight_arrived) break;
            continue;
        }
        const PlanePoint miss{planned[k].x_m - passed_at[k].x_m, planned[k].y_m - passed_at[k].y_m};
        step.worst_miss_m = std::fmax(step.worst_miss_m, std::hypot(miss.x_m, miss.y_m));
        PlanePoint offset{commanded[k].x_m - planned[k].x_m + kDisplacementGain * miss.x_m,
                          commanded[k].y_m - planned[k].y_m + kDisplacementGain * miss.y_m};
        const double length_m = std::hypot(offset.x_m, offset.y_m);
        if (length_m > kMaxDisplacementM) {
            offset = PlanePoint{offset.x_m * kMaxDisplacementM / length_m, offset.y_m * kMaxDisplacementM / length_m};
        }
        const PlanePoint next{planned[k].x_m + offset.x_m, planned[k].y_m + offset.y_m};
        if (space.segment_block(planned[k], next) != NavigabilityBlock::none) continue;
        step.moved = step.moved || next.x_m != commanded[k].x_m || next.y_m != commanded[k].y_m;
        commanded[k] = next;
    }
    return step;
}

}  // namespace glidepath
