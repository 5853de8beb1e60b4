#include "ingest/horizontal_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/input_error.hpp"
#include "glidepath/units.hpp"

namespace glidepath {

namespace {


// Fractional position of `value` on a monotonic axis, or nullopt outside it.
std::optional<double> locate_on_axis(const std::vector<double>& axis, double value, double tolerance) {
    const std::size_t n = axis.size();
    if (n == 1) {
        if (std::fabs(value - axis[0]) <= tolerance) return 0.0;
        return std::nullopt;
    }
    const bool increasing = axis[n - 1] > axis[0];
    const double lo = increasing ? axis[0] : axis[n - 1];
    const double hi = increasing ? axis[n - 1] : axis[0];
    if (value < lo || value > hi) return std::nullopt;
    std::size_t left = 0, right = n - 1;  // invariant: value between axis[left] and axis[right]
    while (right - left > 1) {
        const std::size_t mid = (left + right) / 2;
        const bool below = increasing ? value < axis[mid] : value > axis[mid];
        (below ? right : left) = mid;
    }
    const double span = axis[right] - axis[left];
    return static_cast<double>(left) + (span != 0.0 ? (value - axis[left]) / span : 0.0);
}

bool strictly_monotonic(const std::vector<double>& axis) {
    if (axis.size() < 2) return true;
    const bool increasing = axis[1] > axis[0];
    for (std::size_t k = 1; k < axis.size(); ++k) {
        if (increasing ? !(axis[k] > axis[k - 1]) : !(axis[k] < axis[k - 1])) return false;
    }
    return true;
}

}  // namespace




GeoBox grid_coverage(const HorizontalGrid& grid) {
    std::vector<double> lons = grid.lon_deg;
    std::nth_element(lons.begin(), lons.begin() + static_cast<std::ptrdiff_t>(lons.size() / 2), lons.end());
    const double median = lons[lons.size() / 2];
    GeoBox box{90.0, std::numeric_limits<double>::max(), -90.0, -std::numeric_limits<double>::max()};
    for (double lat : grid.lat_deg) {
        box.south_deg = std::min(box.south_deg, lat);
        box.north_deg = std::max(box.north_deg, lat);
    }
    for (double lon : grid.lon_deg) {
        const double unwrapped = unwrap_longitude(lon, median);
        box.west_deg = std::min(box.west_deg, unwrapped);
        box.east_deg = std::max(box.east_deg, unwrapped);
    }
    return box;
}

GridWindow window_for_box(const HorizontalGrid& grid, const GeoBox& box, std::size_t margin_cells,
                          const std::string& where) {
    const double centre = box.centre_lon_deg();
    const double west = unwrap_longitude(box.west_deg, centre);
    const double east = west + (box.east_unwrapped_deg() - box.west_deg);
    std::size_t j_min = grid.ny, j_max = 0, i_min = grid.nx, i_max = 0;
    bool any = false;
    // A node counts if it lies in the box grown by a small tolerance, so that
    // boxes between two nodes still find their neighbours.
    const double tolerance_deg = 0.5;
    if (!grid.curvilinear) {
        for (std::size_t i = 0; i < grid.nx; ++i) {
            const double lon = unwrap_longitude(grid.lon_deg[i], centre);
            if (lon >= west - tolerance_deg && lon <= east + tolerance_deg) {
                i_min = std::min(i_min, i);
                i_max = std::max(i_max, i);
            }
        }
        for (std::size_t j = 0; j < grid.ny; ++j) {
            const double lat = grid.lat_deg[j];
            if (lat >= box.south_deg - tolerance_deg && lat <= box.north_deg + tolerance_deg) {
                j_min = std::min(j_min, j);
                j_max = std::max(j_max, j);
            }
        }
        any = i_min <= i_max && j_min <= j_max;
    } else {
        for (std::size_t j = 0; j < grid.ny; ++j) {
            for (std::size_t i = 0; i < grid.nx; ++i) {
                const double lon = unwrap_longitude(grid.lon_at(j, i), centre);
                const double lat = grid.lat_at(j, i);
                if (lon >= west - tolerance_deg && lon <= east + tolerance_deg && lat >= box.south_deg - tolerance_deg &&
                    lat <= box.north_deg + tolerance_deg) {
                    any = true;
                    j_min = std::min(j_min, j);
                    j_max = std::max(j_max, j);
                    i_min = std::min(i_min, i);
                    i_max = std::max(i_max, i);
                }
            }
        }
    }
    if (!any) {
        const GeoBox coverage = grid_coverage(grid);
        throw InputError(where + ": the region does not overlap the forecast, which covers latitudes " +
                         std::to_string(coverage.south_deg) + " to " + std::to_string(coverage.north_deg) +
                         " and longitudes " + std::to_string(coverage.west_deg) + " to " +
                         std::to_string(coverage.east_deg));
    }
    GridWindow window;
    window.j0 = j_min > margin_cells ? j_min - margin_cells : 0;
    window.i0 = i_min > margin_cells ? i_min - margin_cells : 0;
    window.j1 = std::min(grid.ny, j_max + margin_cells + 1);
    window.i1 = std::min(grid.nx, i_max + margin_cells + 1);
    if (!grid.curvilinear && grid.nx > 2) {
        // A global longitude axis whose selected columns sit at both of its
        // ends: the region straddles the file's seam; read it as one window
        // wrapping round (the columns outside the region are the gap).
        const double step = std::fabs(grid.lon_deg[1] - grid.lon_deg[0]);
        const double span = std::fabs(grid.lon_deg[grid.nx - 1] - grid.lon_deg[0]);
        // An axis holding the seam meridian twice (-180 and 180) wraps over its
        // first nx - 1 columns.
        const std::size_t columns = std::fabs(span - 360.0) < 0.01 * step ? grid.nx - 1 : grid.nx;
        std::vector<bool> selected(columns, false);
        for (std::size_t i = 0; i < columns; ++i) {
            const double lon = unwrap_longitude(grid.lon_deg[i], centre);
            selected[i] = lon >= west - tolerance_deg && lon <= east + tolerance_deg;
        }
        if (span + 1.5 * step >= 360.0 && selected.front() && selected.back()) {
            std::size_t gap_start = columns, gap_end = columns;  // first unselected column, first selected after it
            for (std::size_t i = 0; i < columns && gap_start == columns; ++i) {
                if (!selected[i]) gap_start = i;
            }
            for (std::size_t i = gap_start; i < columns && gap_end == columns; ++i) {
                if (selected[i]) gap_end = i;
            }
            if (gap_start < columns && gap_end < columns) {
                const std::size_t gap = gap_end - gap_start, margin = std::min(margin_cells, gap / 2);
                window.wraps = true;
                window.grid_nx = columns;
                window.i0 = gap_end - margin;
                window.i1 = gap_start + margin;
            }
        }
    }
    if (!grid.curvilinear) {
        std::vector<double> lons;
        for (std::size_t k = 0; k < window.nx(); ++k) lons.push_back(unwrap_longitude(grid.lon_deg[window.column(k)], centre));
        if (!strictly_monotonic(lons)) {
            throw InputError(where + ": longitude axis '" + grid.lon_variable +
                             "' is not monotonic over the region (the region straddles the file's longitude seam, or "
                             "the axis is unsorted); not supported");
        }
        std::vector<double> lats(grid.lat_deg.begin() + static_cast<std::ptrdiff_t>(window.j0),
                                 grid.lat_deg.begin() + static_cast<std::ptrdiff_t>(window.j1));
        if (!strictly_monotonic(lats)) {
            throw InputError(where + ": latitude axis '" + grid.lat_variable + "' is not strictly monotonic");
        }
    }
    return window;
}

HorizontalLocator::HorizontalLocator(const HorizontalGrid& grid, const GridWindow& window, double centre_lon_deg,
                                     double single_point_tolerance_deg)
    : curvilinear_(grid.curvilinear),
      ny_(window.ny()),
      nx_(window.nx()),
      centre_lon_deg_(centre_lon_deg),
      tolerance_deg_(single_point_tolerance_deg),
      cos_lat_(1.0) {
    if (!curvilinear_) {
        for (std::size_t k = 0; k < window.nx(); ++k) axis_lon_.push_back(unwrap_longitude(grid.lon_deg[window.column(k)], centre_lon_deg));
        for (std::size_t j = window.j0; j < window.j1; ++j) axis_lat_.push_back(grid.lat_deg[j]);
        return;
    }
    double lat_sum = 0.0;
    for (std::size_t j = window.j0; j < window.j1; ++j) {
        for (std::size_t i = window.i0; i < window.i1; ++i) {
            node_lon_.push_back(unwrap_longitude(grid.lon_at(j, i), centre_lon_deg));
            node_lat_.push_back(grid.lat_at(j, i));
            lat_sum += grid.lat_at(j, i);
        }
    }
    cos_lat_ = std::cos(lat_sum / static_cast<double>(node_lat_.size()) * kDegToRad);
    // Buckets about the size of a grid cell.
    double x_min = std::numeric_limits<double>::max(), x_max = -x_min, y_min = x_min, y_max = -x_min;
    for (std::size_t j = 0; j < ny_; ++j) {
        for (std::size_t i = 0; i < nx_; ++i) {
            x_min = std::min(x_min, node_x(j, i));
            x_max = std::max(x_max, node_x(j, i));
            y_min = std::min(y_min, node_y(j, i));
            y_max = std::max(y_max, node_y(j, i));
        }
    }
    const double extent = std::max({x_max - x_min, y_max - y_min, 1e-9});
    bucket_size_ = extent / std::max<double>(1.0, std::sqrt(static_cast<double>(ny_ * nx_)));
    bucket_x0_ = x_min;
    bucket_y0_ = y_min;
    buckets_x_ = static_cast<std::size_t>((x_max - x_min) / bucket_size_) + 1;
    buckets_y_ = static_cast<std::size_t>((y_max - y_min) / bucket_size_) + 1;
    std::vector<std::size_t> counts(buckets_x_ * buckets_y_ + 1, 0);
    const auto bucket_of = [&](std::size_t node) {
        const auto bx = static_cast<std::size_t>((node_lon_[node] * cos_lat_ - bucket_x0_) / bucket_size_);
        const auto by = static_cast<std::size_t>((node_lat_[node] - bucket_y0_) / bucket_size_);
        return std::min(by, buckets_y_ - 1) * buckets_x_ + std::min(bx, buckets_x_ - 1);
    };
    for (std::size_t node = 0; node < node_lon_.size(); ++node) ++counts[bucket_of(node) + 1];
    for (std::size_t b = 1; b < counts.size(); ++b) counts[b] += counts[b - 1];
    bucket_start_ = counts;
    bucket_nodes_.assign(node_lon_.size(), 0);
    std::vector<std::size_t> fill = counts;
    for (std::size_t node = 0; node < node_lon_.size(); ++node) bucket_nodes_[fill[bucket_of(node)]++] = node;
}

std::optional<FractionalIndex> HorizontalLocator::locate(double lat_deg, double lon_deg) const {
    if (curvilinear_) return locate_curvilinear(lat_deg, lon_deg);
    const auto i = locate_on_axis(axis_lon_, unwrap_longitude(lon_deg, centre_lon_deg_), tolerance_deg_);
    const auto j = locate_on_axis(axis_lat_, lat_deg, tolerance_deg_);
    if (!i || !j) return std::nullopt;
    return FractionalIndex{*j, *i};
}

bool HorizontalLocator::inverse_bilinear(std::size_t j, std::size_t i, double px, double py,
                                         FractionalIndex& result) const {
    const double x00 = node_x(j, i), y00 = node_y(j, i);
    const double x10 = node_x(j, i + 1), y10 = node_y(j, i + 1);
    const double x01 = node_x(j + 1, i), y01 = node_y(j + 1, i);
    const double x11 = node_x(j + 1, i + 1), y11 = node_y(j + 1, i + 1);
    double s = 0.5, t = 0.5;  // s along i, t along j
    for (int iteration = 0; iteration < 20; ++iteration) {
        const double x = (1 - s) * (1 - t) * x00 + s * (1 - t) * x10 + (1 - s) * t * x01 + s * t * x11;
        const double y = (1 - s) * (1 - t) * y00 + s * (1 - t) * y10 + (1 - s) * t * y01 + s * t * y11;
        const double dx_ds = (1 - t) * (x10 - x00) + t * (x11 - x01);
        const double dy_ds = (1 - t) * (y10 - y00) + t * (y11 - y01);
        const double dx_dt = (1 - s) * (x01 - x00) + s * (x11 - x10);
        const double dy_dt = (1 - s) * (y01 - y00) + s * (y11 - y10);
        const double det = dx_ds * dy_dt - dx_dt * dy_ds;
        if (std::fabs(det) < 1e-18) return false;
        const double rx = px - x, ry = py - y;
        const double ds = (dy_dt * rx - dx_dt * ry) / det;
        const double dt = (-dy_ds * rx + dx_ds * ry) / det;
        s += ds;
        t += dt;
        if (std::fabs(ds) < 1e-12 && std::fabs(dt) < 1e-12) break;
    }
    constexpr double kEdge = 1e-9;
    if (s < -kEdge || s > 1 + kEdge || t < -kEdge || t > 1 + kEdge) return false;
    result = FractionalIndex{static_cast<double>(j) + std::clamp(t, 0.0, 1.0),
                             static_cast<double>(i) + std::clamp(s, 0.0, 1.0)};
    return true;
}

std::optional<FractionalIndex> HorizontalLocator::locate_curvilinear(double lat_deg, double lon_deg) const {
    const double px = unwrap_longitude(lon_deg, centre_lon_deg_) * cos_lat_;
    const double py = lat_deg;
    // Nearest node by expanding rings of buckets.
    const double fx = (px - bucket_x0_) / bucket_size_;
    const double fy = (py - bucket_y0_) / bucket_size_;
    if (fx < -1 || fy < -1 || fx > static_cast<double>(buckets_x_) + 1 || fy > static_cast<double>(buckets_y_) + 1) {
        return std::nullopt;
    }
    const auto cx = static_cast<long>(std::clamp(fx, 0.0, static_cast<double>(buckets_x_ - 1)));
    const auto cy = static_cast<long>(std::clamp(fy, 0.0, static_cast<double>(buckets_y_ - 1)));
    double best = std::numeric_limits<double>::max();
    std::size_t best_node = node_lon_.size();
    const long max_ring = static_cast<long>(std::max(buckets_x_, buckets_y_));
    for (long ring = 0; ring <= max_ring; ++ring) {
        for (long by = cy - ring; by <= cy + ring; ++by) {
            for (long bx = cx - ring; bx <= cx + ring; ++bx) {
                if (std::labs(by - cy) != ring && std::labs(bx - cx) != ring) continue;
                if (bx < 0 || by < 0 || bx >= static_cast<long>(buckets_x_) || by >= static_cast<long>(buckets_y_)) continue;
                const std::size_t bucket = static_cast<std::size_t>(by) * buckets_x_ + static_cast<std::size_t>(bx);
                for (std::size_t k = bucket_start_[bucket]; k < bucket_start_[bucket + 1]; ++k) {
                    const std::size_t node = bucket_nodes_[k];
                    const double dx = node_lon_[node] * cos_lat_ - px, dy = node_lat_[node] - py;
                    const double distance = dx * dx + dy * dy;
                    if (distance < best) {
                        best = distance;
                        best_node = node;
                    }
                }
            }
        }
        // Nodes in further rings are at least `ring` buckets away.
        if (best_node < node_lon_.size() && std::sqrt(best) <= static_cast<double>(ring) * bucket_size_) break;
    }
    if (best_node >= node_lon_.size()) return std::nullopt;
    const std::size_t nj = best_node / nx_, ni = best_node % nx_;
    FractionalIndex result;
    for (int dj = -1; dj <= 0; ++dj) {
        for (int di = -1; di <= 0; ++di) {
            const long j = static_cast<long>(nj) + dj, i = static_cast<long>(ni) + di;
            if (j < 0 || i < 0 || j + 1 >= static_cast<long>(ny_) || i + 1 >= static_cast<long>(nx_)) continue;
            if (inverse_bilinear(static_cast<std::size_t>(j), static_cast<std::size_t>(i), px, py, result)) return result;
        }
    }
    return std::nullopt;
}

}  // namespace glidepath
