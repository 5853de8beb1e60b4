// The space a plan is searched, costed, smoothed and simulated in: the
// request's region and lattice over a current field, and the navigability
// mask built from them. Built once per request, then handed to everything
// that costs a leg (Planner::plan, smooth, reduce, and leg or route
// costing), as OMPL hands a SpaceInformation to its planners; nothing uses
// a mask left behind by an earlier plan.
//
// The mask: cells of half the lattice spacing over the region (plus half a
// spacing on every side), each navigable or blocked by what makes it so:
// outside the tile, land, water shallower than min_dive_depth_m, or a
// restricted area (cells an area's boundary passes through are blocked too,
// so no edge slips through a corner), or within the request's coastline
// clearance (coastline_clearance.hpp). Memory: one block handed to setup().
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/current_field.hpp"
#include "glidepath/status.hpp"
#include "flight/travel_time.hpp"

namespace glidepath {

struct PlanRequest;
struct PlanWaypoint;

// The lattice and mask a region needs: nx * ny vertices at `spacing_m`, and
// the mask cells (doubles, so an oversized region does not wrap around).
struct LatticeSize {
    double nx = 0, ny = 0;
    double vertices() const { return nx * ny; }
    double mask_cells() const { return (2 * nx + 2) * (2 * ny + 2); }
};
LatticeSize lattice_size(PlanePoint region_min, PlanePoint region_max, double spacing_m);

enum class SpaceStatus : std::uint8_t { not_built, ready, capacity_exceeded, bad_parameters };

class PlanningSpace {
public:
    PlanningSpace() = default;
    PlanningSpace(const PlanningSpace&) = delete;  // refers to its memory block
    PlanningSpace& operator=(const PlanningSpace&) = delete;

    // Bytes setup() needs for a mask of `max_mask_cells`.
    static std::size_t required_bytes(std::uint32_t max_mask_cells);
    // Hands over the mask memory, once.
    [[nodiscard]] Status setup(void* memory, std::size_t bytes, std::uint32_t max_mask_cells);

    // Builds the region, lattice and mask of `request` over `field`; both
    // must outlive every use of the space. ready, or why not.
    [[nodiscard]] SpaceStatus build(const CurrentField& field, const PlanRequest& request);
    SpaceStatus status() const { return status_; }
    bool ready() const { return status_ == SpaceStatus::ready; }

    const CurrentField& field() const { return *field_; }
    const PlanRequest& request() const { return *request_; }
    double lattice_spacing_m() const { return lattice_spacing_m_; }
    std::uint32_t lattice_nx() const { return lattice_nx_; }
    std::uint32_t lattice_ny() const { return lattice_ny_; }
    PlanePoint lattice_point(std::uint32_t column, std::uint32_t row) const {
        return PlanePoint{region_min_.x_m + column * lattice_spacing_m_, region_min_.y_m + row * lattice_spacing_m_};
    }
    bool inside_region(PlanePoint p) const {
        return p.x_m >= region_min_.x_m && p.x_m <= region_max_.x_m && p.y_m >= region_min_.y_m && p.y_m <= region_max_.y_m;
    }

    // What blocks the point, or none.
    NavigabilityBlock block_at(PlanePoint p) const;
    // The first block met along the straight segment a-b (every mask cell it
    // touches, both sides of a cell corner it passes through), or none.
    NavigabilityBlock segment_block(PlanePoint a, PlanePoint b) const;

    // The cost of a straight leg as the planner sees it: the mask first (a
    // blocked leg is not_navigable, with the block and the matching sample
    // status), then the glider cost over the request's profiles.
    [[nodiscard]] LegTime leg(PlanePoint from, PlanePoint to, double t_start_utc_s,
                              double limit_s = kNoTimeLimit) const;

    // Flies a waypoint list from its first waypoint's time, rewriting every
    // arrival and profile; false if a leg is impassable.
    [[nodiscard]] bool simulate(PlanWaypoint* waypoints, std::size_t count) const;
    // simulate from waypoint `first` on (the arrivals before it stand),
    // giving up as soon as an arrival reaches `before_utc_s`: true only if
    // every leg is passable and the last arrival is earlier than that.
    [[nodiscard]] bool simulate_from(PlanWaypoint* waypoints, std::size_t count, std::size_t first,
                                     double before_utc_s) const;

private:
    void mark_area_boundaries();

    SpaceStatus status_ = SpaceStatus::not_built;
    const CurrentField* field_ = nullptr;
    const PlanRequest* request_ = nullptr;
    PlanePoint region_min_, region_max_;
    double lattice_spacing_m_ = 1.0;
    std::uint32_t lattice_nx_ = 0, lattice_ny_ = 0;
    // Mask cells hold a NavigabilityBlock each.
    std::uint8_t* mask_ = nullptr;
    std::uint32_t max_mask_cells_ = 0;
    std::uint32_t mask_nx_ = 0, mask_ny_ = 0;
    double mask_x0_m_ = 0, mask_y0_m_ = 0, mask_spacing_m_ = 1;
};

}  // namespace glidepath
