// Finds where a geographic point falls in a source grid, as a fractional
// (j, i) index into a window of it: by binary search on 1-D lon/lat axes, or
// by nearest-node search plus inverse bilinear mapping on 2-D grids.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "common/geo_types.hpp"
#include "ingest/forecast_source.hpp"

namespace glidepath {


struct FractionalIndex {
    double j = 0.0;  // along y rows, relative to the window
    double i = 0.0;  // along x columns, relative to the window
};

// The index window of `grid` covering `box` plus `margin_cells` nodes; throws
// InputError (naming `where`) if the box misses the grid or straddles the
// file's longitude seam.
GridWindow window_for_box(const HorizontalGrid& grid, const GeoBox& box, std::size_t margin_cells,
                          const std::string& where);

// The lon/lat box covered by a grid (longitudes unwrapped around their median).
GeoBox grid_coverage(const HorizontalGrid& grid);

class HorizontalLocator {
public:
    // `single_point_tolerance_deg`: how far from a 1-point axis a point may be
    // and still count as on it (degenerate grids).
    HorizontalLocator(const HorizontalGrid& grid, const GridWindow& window, double centre_lon_deg,
                      double single_point_tolerance_deg);
    // Fractional index of (lat, lon), or nullopt outside the window's grid.
    std::optional<FractionalIndex> locate(double lat_deg, double lon_deg) const;

private:
    std::optional<FractionalIndex> locate_curvilinear(double lat_deg, double lon_deg) const;
    bool inverse_bilinear(std::size_t j, std::size_t i, double px, double py, FractionalIndex& result) const;
    double node_x(std::size_t j, std::size_t i) const { return node_lon_[j * nx_ + i] * cos_lat_; }
    double node_y(std::size_t j, std::size_t i) const { return node_lat_[j * nx_ + i]; }

    bool curvilinear_;
    std::size_t ny_, nx_;
    double centre_lon_deg_, tolerance_deg_, cos_lat_;
    std::vector<double> axis_lon_, axis_lat_;  // 1-D, window only, unwrapped
    std::vector<double> node_lon_, node_lat_;  // 2-D, window only, unwrapped
    // Bucket index for nearest-node search on 2-D grids.
    double bucket_x0_ = 0, bucket_y0_ = 0, bucket_size_ = 1;
    std::size_t buckets_x_ = 0, buckets_y_ = 0;
    std::vector<std::size_t> bucket_start_, bucket_nodes_;
};

}  // namespace glidepath
