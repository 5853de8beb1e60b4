// A "true" ocean made from a forecast by a known perturbation, for the
// closed-loop study (`glidepath sim --perturb-truth SPEC`): the forecast's
// features displaced, stronger or weaker, late or early, with a uniform bias
// and an eddy it does not have. Applied to a tile (any forecast, analytic or
// real), giving a tile on the same grid:
//   truth(x, t) = scale * forecast(x - displacement, t - shift) + bias + eddy(x)
// where the displaced point has no current (land or outside), the forecast
// at x itself is taken; land and seabed stay where they are.
//
// SPEC is semicolon-separated key=value (any subset, order free):
//   shift_h=3              the truth is the forecast 3 h later: a tide 3 h late
//   scale=1.3              every current 30% stronger
//   bias=0.05,-0.02        m/s added along tile x/y (grid east/north)
//   displace_km=0,8        features 8 km further along +y (grid north)
//   eddy=0.5,-5,0.25,20    an eddy at 0.5 of the way from the mission's
//                          start to its goal, 5 km to the right of that
//                          line, peak speed 0.25 m/s (counter-clockwise if
//                          positive) at 20 km from its centre
#pragma once

#include <string>

#include "ingest/tile_file.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

struct TruthPerturbation {
    double time_shift_s = 0.0;
    double amplitude_scale = 1.0;
    double bias_x_m_s = 0.0, bias_y_m_s = 0.0;
    double displace_x_m = 0.0, displace_y_m = 0.0;
    double eddy_along_fraction = 0.5, eddy_right_m = 0.0, eddy_speed_m_s = 0.0, eddy_radius_m = 20000.0;

    // The spec text that parses back to this perturbation.
    std::string spec() const;
};

// Parses SPEC (above); InputError names `what` (e.g. "--perturb-truth") and the key.
TruthPerturbation parse_truth_perturbation(const std::string& text, const std::string& what);

// The eddy's velocity at `p` (plane x/y), centred as the spec says on the
// line from `start` to `goal`.
PlanePoint eddy_velocity(const TruthPerturbation& perturbation, PlanePoint start, PlanePoint goal, PlanePoint p);

// `base` perturbed, on its own grid, levels and times (bilinear in x/y and
// linear in time where displaced or shifted), re-encoded as a tile.
LoadedTile perturb_tile(const LoadedTile& base, const TruthPerturbation& perturbation, PlanePoint start, PlanePoint goal);

}  // namespace glidepath
