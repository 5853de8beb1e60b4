#include "search/planning_space.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "base/memory_carving.hpp"
#include "search/coastline_clearance.hpp"
#include "search/planner.hpp"

namespace glidepath {

namespace {

bool point_in_polygon(PlanePoint p, const RestrictedArea& area) {
    bool inside = false;
    for (std::size_t i = 0, j = area.vertex_count - 1; i < area.vertex_count; j = i++) {
        const PlanePoint a = area.vertices[i], b = area.vertices[j];
        if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
            p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m) {
            inside = !inside;
        }
    }
    return inside;
}


// The sample status a mask block stands for, for callers that read LegTime's
// blocking_status.
SampleStatus sample_status_of(NavigabilityBlock block) {
    switch (block) {
        case NavigabilityBlock::outside_region: return SampleStatus::outside_region;
        case NavigabilityBlock::shallow_water: return SampleStatus::below_seabed;
        case NavigabilityBlock::none: return SampleStatus::ok;
        case NavigabilityBlock::land:
        case NavigabilityBlock::coastline:
        case NavigabilityBlock::restricted_area: return SampleStatus::land;
    }
    return SampleStatus::land;
}

}  // namespace

LatticeSize lattice_size(PlanePoint region_min, PlanePoint region_max, double spacing_m) {
    LatticeSize size;
    size.nx = std::floor((region_max.x_m - region_min.x_m) / spacing_m) + 1;
    size.ny = std::floor((region_max.y_m - region_min.y_m) / spacing_m) + 1;
    return size;
}

std::size_t PlanningSpace::required_bytes(std::uint32_t max_mask_cells) { return max_mask_cells + 64; }

Status PlanningSpace::setup(void* memory, std::size_t bytes, std::uint32_t max_mask_cells) {
    status_ = SpaceStatus::not_built;
    if (memory == nullptr || bytes < required_bytes(max_mask_cells) || max_mask_cells == 0) {
        return Status::invalid_parameters;
    }
    std::uint8_t* cursor = static_cast<std::uint8_t*>(memory);
    mask_ = carve<std::uint8_t>(cursor, cursor + bytes, max_mask_cells);
    if (mask_ == nullptr) return Status::invalid_parameters;
    max_mask_cells_ = max_mask_cells;
    return Status::ok;
}

SpaceStatus PlanningSpace::build(const CurrentField& field, const PlanRequest& request) {
    field_ = &field;
    request_ = &request;
    status_ = SpaceStatus::bad_parameters;
    if (mask_ == nullptr || !(request.lattice_spacing_m > 0) ||
        !(request.region_max.x_m > request.region_min.x_m) || !(request.region_max.y_m > request.region_min.y_m)) {
        return status_;
    }
    region_min_ = request.region_min;
    region_max_ = request.region_max;
    lattice_spacing_m_ = request.lattice_spacing_m;
    const LatticeSize lattice = lattice_size(region_min_, region_max_, lattice_spacing_m_);
    mask_spacing_m_ = 0.5 * lattice_spacing_m_;
    mask_x0_m_ = region_min_.x_m - 0.5 * lattice_spacing_m_;
    mask_y0_m_ = region_min_.y_m - 0.5 * lattice_spacing_m_;
    const double nx = std::ceil((region_max_.x_m + 0.5 * lattice_spacing_m_ - mask_x0_m_) / mask_spacing_m_);
    const double ny = std::ceil((region_max_.y_m + 0.5 * lattice_spacing_m_ - mask_y0_m_) / mask_spacing_m_);
    if (nx * ny > static_cast<double>(max_mask_cells_) || lattice.vertices() > 4.0e9) {
        status_ = SpaceStatus::capacity_exceeded;
        return status_;
    }
    lattice_nx_ = static_cast<std::uint32_t>(lattice.nx);
    lattice_ny_ = static_cast<std::uint32_t>(lattice.ny);
    mask_nx_ = static_cast<std::uint32_t>(nx);
    mask_ny_ = static_cast<std::uint32_t>(ny);
    const double probe_time_s = std::isfinite(field.first_time_utc_s()) ? field.first_time_utc_s() : request.depart_utc_s;
    for (std::uint32_t j = 0; j < mask_ny_; ++j) {
        for (std::uint32_t i = 0; i < mask_nx_; ++i) {
            const PlanePoint centre{mask_x0_m_ + (i + 0.5) * mask_spacing_m_, mask_y0_m_ + (j + 0.5) * mask_spacing_m_};
            const double seabed_m = field.seabed_depth_m(centre.x_m, centre.y_m);
            NavigabilityBlock block = NavigabilityBlock::none;
            if (seabed_m < 0.0) {
                const SampleStatus why = field.sample(centre.x_m, centre.y_m, 0.0, probe_time_s).status;
                block = why == SampleStatus::outside_region ? NavigabilityBlock::outside_region : NavigabilityBlock::land;
            } else if (!(seabed_m >= request.min_dive_depth_m)) {
                block = NavigabilityBlock::shallow_water;
            }
            for (std::size_t a = 0; block == NavigabilityBlock::none && a < request.area_count; ++a) {
                if (request.areas[a].vertex_count >= 3 && point_in_polygon(centre, request.areas[a])) {
                    block = NavigabilityBlock::restricted_area;
                }
            }
            mask_[j * mask_nx_ + i] = static_cast<std::uint8_t>(block);
        }
    }
    mark_area_boundaries();
    if (request.coastline != nullptr) {
        const CellGrid grid{mask_x0_m_, mask_y0_m_, mask_spacing_m_, mask_nx_, mask_ny_};
        for_each_cell_near_coastline(*request.coastline, grid, [this](std::uint32_t i, std::uint32_t j) {
            std::uint8_t& cell = mask_[static_cast<std::size_t>(j) * mask_nx_ + i];
            if (cell == static_cast<std::uint8_t>(NavigabilityBlock::none)) cell = static_cast<std::uint8_t>(NavigabilityBlock::coastline);
        });
    }
    status_ = SpaceStatus::ready;
    return status_;
}

void PlanningSpace::mark_area_boundaries() {
    for (std::size_t a = 0; a < request_->area_count; ++a) {
        const RestrictedArea& area = request_->areas[a];
        for (std::size_t k = 0; k < area.vertex_count; ++k) {
            const PlanePoint p = area.vertices[k], q = area.vertices[(k + 1) % area.vertex_count];
            const int samples = static_cast<int>(std::ceil(distance(p, q) / (0.25 * mask_spacing_m_))) + 1;
            for (int s = 0; s <= samples; ++s) {
                const double f = static_cast<double>(s) / samples;
                const double x = (p.x_m + f * (q.x_m - p.x_m) - mask_x0_m_) / mask_spacing_m_;
                const double y = (p.y_m + f * (q.y_m - p.y_m) - mask_y0_m_) / mask_spacing_m_;
                if (x < 0 || y < 0 || x >= mask_nx_ || y >= mask_ny_) continue;
                std::uint8_t& cell = mask_[static_cast<std::size_t>(y) * mask_nx_ + static_cast<std::size_t>(x)];
                if (cell == static_cast<std::uint8_t>(NavigabilityBlock::none)) {
                    cell = static_cast<std::uint8_t>(NavigabilityBlock::restricted_area);
                }
            }
        }
    }
}

NavigabilityBlock PlanningSpace::block_at(PlanePoint p) const {
    const double x = (p.x_m - mask_x0_m_) / mask_spacing_m_, y = (p.y_m - mask_y0_m_) / mask_spacing_m_;
    if (!(x >= 0 && y >= 0 && x < mask_nx_ && y < mask_ny_)) return NavigabilityBlock::outside_region;
    return static_cast<NavigabilityBlock>(mask_[static_cast<std::size_t>(y) * mask_nx_ + static_cast<std::size_t>(x)]);
}

NavigabilityBlock PlanningSpace::segment_block(PlanePoint a, PlanePoint b) const {
    // Every mask cell the segment touches, in order (a grid traversal, as
    // Amanatides and Woo walk a ray through voxels): no corner is skipped.
    const double x0 = (a.x_m - mask_x0_m_) / mask_spacing_m_, y0 = (a.y_m - mask_y0_m_) / mask_spacing_m_;
    const double x1 = (b.x_m - mask_x0_m_) / mask_spacing_m_, y1 = (b.y_m - mask_y0_m_) / mask_spacing_m_;
    const auto in_mask = [this](double x, double y) { return x >= 0 && y >= 0 && x < mask_nx_ && y < mask_ny_; };
    if (!in_mask(x0, y0) || !in_mask(x1, y1)) return NavigabilityBlock::outside_region;
    long i = static_cast<long>(x0), j = static_cast<long>(y0);
    const long i_end = static_cast<long>(x1), j_end = static_cast<long>(y1);
    const double dx = x1 - x0, dy = y1 - y0;
    const long step_i = dx > 0 ? 1 : -1, step_j = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    // Parameter (0..1 along the segment) of the next vertical and horizontal
    // cell boundary, and the parameter between successive ones.
    const double delta_i = dx != 0 ? std::fabs(1.0 / dx) : inf, delta_j = dy != 0 ? std::fabs(1.0 / dy) : inf;
    double next_i = dx > 0 ? (std::floor(x0) + 1 - x0) * delta_i : dx < 0 ? (x0 - std::floor(x0)) * delta_i : inf;
    double next_j = dy > 0 ? (std::floor(y0) + 1 - y0) * delta_j : dy < 0 ? (y0 - std::floor(y0)) * delta_j : inf;
    const long max_steps = std::labs(i_end - i) + std::labs(j_end - j);
    for (long n = 0;; ++n) {
        const auto block = static_cast<NavigabilityBlock>(mask_[static_cast<std::size_t>(j) * mask_nx_ + static_cast<std::size_t>(i)]);
        if (block != NavigabilityBlock::none) return block;
        if ((i == i_end && j == j_end) || n >= max_steps) return NavigabilityBlock::none;
        if (next_i < next_j) {
            i += step_i;
            next_i += delta_i;
        } else if (next_j < next_i) {
            j += step_j;
            next_j += delta_j;
        } else {
            // Through a cell corner: both neighbours it touches count.
            const long ci = i + step_i, cj = j + step_j;
            if (ci >= 0 && ci < static_cast<long>(mask_nx_)) {
                const auto side = static_cast<NavigabilityBlock>(mask_[static_cast<std::size_t>(j) * mask_nx_ + static_cast<std::size_t>(ci)]);
                if (side != NavigabilityBlock::none) return side;
            }
            if (cj >= 0 && cj < static_cast<long>(mask_ny_)) {
                const auto side = static_cast<NavigabilityBlock>(mask_[static_cast<std::size_t>(cj) * mask_nx_ + static_cast<std::size_t>(i)]);
                if (side != NavigabilityBlock::none) return side;
            }
            i = ci;
            j = cj;
            next_i += delta_i;
            next_j += delta_j;
            ++n;
        }
        if (i < 0 || j < 0 || i >= static_cast<long>(mask_nx_) || j >= static_cast<long>(mask_ny_)) return NavigabilityBlock::outside_region;
    }
}

LegTime PlanningSpace::leg(PlanePoint from, PlanePoint to, double t_start_utc_s, double limit_s) const {
    const NavigabilityBlock block = segment_block(from, to);
    if (block != NavigabilityBlock::none) {
        LegTime blocked;
        blocked.outcome = LegOutcome::not_navigable;
        blocked.blocked_by = block;
        blocked.blocking_status = sample_status_of(block);
        return blocked;
    }
    return leg_travel_time(*field_, from, to, *request_->profiles, t_start_utc_s, request_->travel, limit_s);
}

bool PlanningSpace::simulate(PlanWaypoint* waypoints, std::size_t count) const {
    for (std::size_t k = 1; k < count; ++k) {
        const LegTime step = leg(waypoints[k - 1].position, waypoints[k].position, waypoints[k - 1].arrival_utc_s);
        if (!step.passable()) return false;
        waypoints[k].arrival_utc_s = waypoints[k - 1].arrival_utc_s + step.time_s;
        waypoints[k].profile_index = static_cast<std::int16_t>(step.profile_index);
    }
    return true;
}

bool PlanningSpace::simulate_from(PlanWaypoint* waypoints, std::size_t count, std::size_t first,
                                  double before_utc_s) const {
    for (std::size_t k = first > 0 ? first : 1; k < count; ++k) {
        const double t0 = waypoints[k - 1].arrival_utc_s;
        // Leg times are never negative: once an arrival reaches the cut-off,
        // every later one does too.
        if (!(t0 < before_utc_s)) return false;
        const LegTime step = leg(waypoints[k - 1].position, waypoints[k].position, t0, before_utc_s - t0);
        if (!step.passable()) return false;
        waypoints[k].arrival_utc_s = t0 + step.time_s;
        waypoints[k].profile_index = static_cast<std::int16_t>(step.profile_index);
    }
    return count > 0 && waypoints[count - 1].arrival_utc_s < before_utc_s;
}

}  // namespace glidepath
