// Replanner: its memory (capacities carved from one block at start-up),
// the area it replans in (the fix-target box plus margin, inside the tile or
// the window decoded of it), and the search request for that area.
#include "replan/replanner.hpp"

#include <cmath>
#include <cstdint>
#include <new>

#include "base/memory_carving.hpp"

namespace glidepath {

namespace {

// Mask cells for a lattice of `vertices`: a square region needs about four
// per vertex (lattice_size().mask_cells()); room for an elongated one too.
std::uint32_t mask_cells_for(std::uint32_t vertices) { return 6u * vertices + 4096u; }

// An axis-aligned box in the plane, metres.
struct PlaneBox {
    PlanePoint min{}, max{};
};

// The box of `a` and `b` plus `margin_m` on every side, clipped to `within`.
PlaneBox margin_box(PlanePoint a, PlanePoint b, double margin_m, const PlaneBox& within) {
    return PlaneBox{PlanePoint{std::fmax(within.min.x_m, std::fmin(a.x_m, b.x_m) - margin_m),
                               std::fmax(within.min.y_m, std::fmin(a.y_m, b.y_m) - margin_m)},
                    PlanePoint{std::fmin(within.max.x_m, std::fmax(a.x_m, b.x_m) + margin_m),
                               std::fmin(within.max.y_m, std::fmax(a.y_m, b.y_m) + margin_m)}};
}

}  // namespace

PlannerCapacity Replanner::capacity_for(const MissionPlanFile& plan) {
    PlannerCapacity capacity;
    capacity.max_vertices = plan.max_vertices;
    capacity.max_waypoints = plan.max_vertices + 2;
    return capacity;
}

std::size_t Replanner::required_bytes(const MissionPlanFile& plan) {
    return Planner::required_bytes(capacity_for(plan)) + PlanningSpace::required_bytes(mask_cells_for(plan.max_vertices)) +
           (static_cast<std::size_t>(plan.max_vertices) + 2) * sizeof(PlanWaypoint) + 64 +
           (plan.dac_field ? sizeof(DiveResidualField) + alignof(DiveResidualField) : 0);
}

Status Replanner::setup(void* memory, std::size_t bytes, const MissionPlanFile& plan) {
    if (memory == nullptr || bytes < required_bytes(plan)) return Status::invalid_parameters;
    max_current_samples_ = nullptr;  // a new set-up: scan the next tile afresh
    const PlannerCapacity capacity = capacity_for(plan);
    std::uint8_t* cursor = static_cast<std::uint8_t*>(memory);
    std::uint8_t* const end = cursor + bytes;
    const std::size_t planner_bytes = Planner::required_bytes(capacity);
    Status status = planner_.setup(cursor, planner_bytes, capacity);
    if (status != Status::ok) return status;
    cursor += planner_bytes;
    const std::uint32_t mask_cells = mask_cells_for(plan.max_vertices);
    const std::size_t space_bytes = PlanningSpace::required_bytes(mask_cells);
    status = space_.setup(cursor, space_bytes, mask_cells);
    if (status != Status::ok) return status;
    cursor += space_bytes;
    path_capacity_ = static_cast<std::size_t>(plan.max_vertices) + 2;
    path_ = carve<PlanWaypoint>(cursor, end, path_capacity_);
    if (path_ == nullptr) return Status::invalid_parameters;
    // The dives' correction field, where the plan asks for it (27 KB).
    residual_field_ = nullptr;
    if (plan.dac_field) {
        void* field = carve<DiveResidualField>(cursor, end, 1);
        if (field == nullptr) return Status::invalid_parameters;
        residual_field_ = new (field) DiveResidualField();
    }
    return profiles_.build(plan.dive);
}

double Replanner::max_current_m_s(const tile::Tile& tile) {
    // A tile, or a window of one, is known by its samples' address, its
    // creation time and its place and size in the file (a widened window
    // may be decoded at the same address).
    const tile::TileHeader& h = tile.header;
    const std::uint64_t shape = (static_cast<std::uint64_t>(h.window_x0) << 48) ^ (static_cast<std::uint64_t>(h.window_y0) << 32) ^
                                (static_cast<std::uint64_t>(h.window_t0) << 16) ^ (static_cast<std::uint64_t>(h.nx) << 40) ^
                                (static_cast<std::uint64_t>(h.ny) << 24) ^ h.nt;
    if (tile.samples != max_current_samples_ || h.created_utc_s != max_current_created_utc_s_ || shape != max_current_shape_) {
        max_current_m_s_ = TileCurrentModel(tile, InterpolationMethods{}).max_speed_m_s();
        max_current_samples_ = tile.samples;
        max_current_created_utc_s_ = h.created_utc_s;
        max_current_shape_ = shape;
    }
    return max_current_m_s_;
}

bool Replanner::window_cuts_area(const tile::TileHeader& h, double margin_m, PlanePoint fix, PlanePoint target) {
    if (!h.cut_in_x() && !h.cut_in_y()) return false;
    const double file_x0 = h.origin_x_m - h.window_x0 * h.spacing_m, file_y0 = h.origin_y_m - h.window_y0 * h.spacing_m;
    const PlaneBox file{PlanePoint{file_x0, file_y0},
                        PlanePoint{file_x0 + (h.file_nx - 1.0) * h.spacing_m, file_y0 + (h.file_ny - 1.0) * h.spacing_m}};
    const double window_x1 = h.origin_x_m + (h.nx - 1.0) * h.spacing_m, window_y1 = h.origin_y_m + (h.ny - 1.0) * h.spacing_m;
    // The area inside the file, and whether the window holds all of it.
    const PlaneBox area = margin_box(fix, target, margin_m, file);
    return area.min.x_m < h.origin_x_m || area.min.y_m < h.origin_y_m || area.max.x_m > window_x1 || area.max.y_m > window_y1;
}

PlanRequest Replanner::replan_request(const tile::TileHeader& h, const MissionPlanFile& plan, PlanePoint fix,
                                      PlanePoint target, double now, double margin_m) const {
    // The replanning area: fix-target box plus margin, inside the tile.
    const PlaneBox tile{PlanePoint{h.origin_x_m, h.origin_y_m},
                        PlanePoint{h.origin_x_m + (h.nx - 1) * h.spacing_m, h.origin_y_m + (h.ny - 1) * h.spacing_m}};
    const PlaneBox area = margin_box(fix, target, margin_m, tile);
    PlanRequest request;
    request.start = fix;
    request.goal = target;
    request.depart_utc_s = now;
    request.region_min = area.min;
    request.region_max = area.max;
    request.lattice_spacing_m = plan.lattice_spacing_m;
    // Coarsen the lattice until it fits the configured capacity.
    for (int attempt = 0; attempt < 20; ++attempt) {
        const LatticeSize size = lattice_size(request.region_min, request.region_max, request.lattice_spacing_m);
        if (size.vertices() <= plan.max_vertices && size.mask_cells() <= mask_cells_for(plan.max_vertices)) break;
        request.lattice_spacing_m *= 1.25;
    }
    request.stencil_radius = static_cast<std::uint8_t>(plan.replan_stencil_radius());
    // No strong-current fan on board yet: in the replan benchmark's 0.8 m/s
    // double gyre it found faster ideal routes that the vehicle model could
    // not fly at any of the fallback speeds (docs/planning.md).
    request.fan_radius = request.stencil_radius;
    request.min_dive_depth_m = plan.min_dive_depth_m;
    request.coastline = coastline_;
    request.areas = areas_;
    request.area_count = area_count_;
    request.profiles = &profiles_;
    request.travel.speed_m_s = plan.speed_m_s;
    request.travel.altitude_margin_m = plan.altitude_margin_m;
    request.algorithm = SearchAlgorithm::astar;
    request.max_compute_s = plan.max_compute_s;
    return request;
}

}  // namespace glidepath
