#include "plan/mission_planner.hpp"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <new>

#include <sys/mman.h>

#include "common/utc_time.hpp"
#include "search/lattice_stencil.hpp"
#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "plan/flown_plan.hpp"
#include "plan/route_candidates.hpp"
#include "plan/route_lists.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

// The default lattice's largest vertex count (see plan_mission), and in
// strong currents, where its spacing is finer.
constexpr double kMaxDefaultLatticeVertices = 250000.0;
constexpr double kMaxStrongCurrentLatticeVertices = 3000000.0;
// The default lattice in strong currents: spacing and stencil radius, and
// the coarse factor outside blocks whose current may exceed the glider's
// speed (PlanRequest::coarse_factor): 0.5 km there, 2 km elsewhere.
constexpr double kStrongCurrentSpacingM = 500.0;
constexpr int kStrongCurrentStencilRadius = 2;
constexpr int kStrongCurrentCoarseFactor = 4;
// And A*'s weight there (PlanRequest::search_weight): a lattice path within
// 10% of the lattice's best, found with about a third of the expansions;
// smoothing and refinement take back nearly all of the difference (0.2% at
// most on the Gulf Stream crossings, docs/benchmarks.md).
constexpr double kStrongCurrentSearchWeight = 1.1;
// Regional current bounds for A* in strong currents (PlannerCapacity):
// blocks of 4 x 4 lattice steps, 10 bytes a vertex; larger blocks bound the
// time to the goal less tightly (docs/benchmarks.md).
constexpr double kBoundBlockSteps = 4.0;
// Room for each block's table of held-track speed bounds, on average
// (PlannerCapacity::max_bound_speeds): its fixed offsets and about 24
// incoming fan offsets; blocks beyond compute theirs when asked.
constexpr std::uint32_t kBoundSpeedsPerBlock = 40;
// The longest lattice path a plan keeps: 131 000 km at 0.5 km.
constexpr std::uint32_t kMaxLatticePathWaypoints = 262144;

TransverseMercator frame_of(const LoadedTile& tile) {
    return tile_frame(tile.tile.header);
}

// Memory of at least `bytes` in whole 2 MiB pages, which the kernel is asked
// to back with huge pages (where it does, a search over millions of
// vertices takes a fraction of the page faults and TLB misses); freed with
// std::free.
std::uint8_t* huge_page_memory(std::size_t bytes) {
    constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* memory = std::aligned_alloc(kHugePageBytes, rounded);
    if (memory == nullptr) throw std::bad_alloc();
    (void)madvise(memory, rounded, MADV_HUGEPAGE);  // (only advice: without huge pages it runs as before)
    return static_cast<std::uint8_t*>(memory);
}

// A planner and its planning space with their memory, sized for a
// request's lattice and navigability mask; paths of up to `max_waypoints`
// (0: as many as the lattice has vertices, plus start and goal, up to
// kMaxLatticePathWaypoints).
struct SizedPlanner {
    SizedPlanner(const PlanRequest& r, std::uint32_t max_waypoints) {
        const LatticeSize size = lattice_size(r.region_min, r.region_max, r.lattice_spacing_m);
        if (size.vertices() > 4.0e6) {
            throw InputError("the lattice would have " + std::to_string(static_cast<long>(size.vertices())) +
                             " vertices; use a coarser [graph] spacing_m or a smaller region");
        }
        PlannerCapacity capacity;
        capacity.max_vertices = static_cast<std::uint32_t>(size.vertices()) + 1;
        capacity.max_waypoints = max_waypoints > 0 ? max_waypoints : std::min(capacity.max_vertices + 2, kMaxLatticePathWaypoints);
        capacity.max_bound_blocks = static_cast<std::uint32_t>((std::ceil(size.nx / kBoundBlockSteps) + 1) *
                                                               (std::ceil(size.ny / kBoundBlockSteps) + 1));
        capacity.max_bound_speeds = capacity.max_bound_blocks * kBoundSpeedsPerBlock;
        // (Left uninitialised: the planner and space write what they read,
        // and pages a plan never touches are never faulted in.)
        const std::size_t planner_bytes = Planner::required_bytes(capacity);
        planner_memory.reset(huge_page_memory(planner_bytes));
        const auto mask_cells = static_cast<std::uint32_t>(size.mask_cells());
        const std::size_t space_bytes = PlanningSpace::required_bytes(mask_cells);
        space_memory.reset(huge_page_memory(space_bytes));
        if (planner.setup(planner_memory.get(), planner_bytes, capacity) != Status::ok ||
            space.setup(space_memory.get(), space_bytes, mask_cells) != Status::ok) {
            throw InternalError("planner set-up failed");
        }
        path.resize(capacity.max_waypoints);
    }
    struct FreeMemory {
        void operator()(std::uint8_t* memory) const { std::free(memory); }
    };
    std::unique_ptr<std::uint8_t[], FreeMemory> planner_memory, space_memory;
    Planner planner;
    PlanningSpace space;
    std::vector<PlanWaypoint> path;
};

std::string describe_position(GeoPosition p) {
    char text[64];
    std::snprintf(text, sizeof text, "%.4f,%.4f", p.lat_deg, p.lon_deg);
    return text;
}

// The request's region: the tile's extent, cut to the mission's region or
// to the start-goal box with a margin.
void set_region(PlannedMission& plan, const TransverseMercator& frame, const tile::TileHeader& h) {
    const Mission& m = plan.mission;
    PlanRequest& r = plan.request;
    const PlanePoint tile_min{h.origin_x_m, h.origin_y_m};
    const PlanePoint tile_max{h.origin_x_m + (h.nx - 1) * h.spacing_m, h.origin_y_m + (h.ny - 1) * h.spacing_m};
    PlanePoint lo{std::min(r.start.x_m, r.goal.x_m), std::min(r.start.y_m, r.goal.y_m)};
    PlanePoint hi{std::max(r.start.x_m, r.goal.x_m), std::max(r.start.y_m, r.goal.y_m)};
    if (m.region) {
        const GeoBox& b = *m.region;
        const double east = b.east_unwrapped_deg();
        lo = PlanePoint{1e300, 1e300};
        hi = PlanePoint{-1e300, -1e300};
        for (int k = 0; k <= 16; ++k) {
            const double f = k / 16.0;
            for (const GeoPoint g : {GeoPoint{b.south_deg, b.west_deg + f * (east - b.west_deg)},
                                     GeoPoint{b.north_deg, b.west_deg + f * (east - b.west_deg)},
                                     GeoPoint{b.south_deg + f * (b.north_deg - b.south_deg), b.west_deg},
                                     GeoPoint{b.south_deg + f * (b.north_deg - b.south_deg), east}}) {
                const PlanePoint p = frame.forward(g);
                lo = PlanePoint{std::min(lo.x_m, p.x_m), std::min(lo.y_m, p.y_m)};
                hi = PlanePoint{std::max(hi.x_m, p.x_m), std::max(hi.y_m, p.y_m)};
            }
        }
    } else {
        const double margin = m.region_margin_km * 1000.0;
        lo = PlanePoint{lo.x_m - margin, lo.y_m - margin};
        hi = PlanePoint{hi.x_m + margin, hi.y_m + margin};
    }
    r.region_min = PlanePoint{std::max(lo.x_m, tile_min.x_m), std::max(lo.y_m, tile_min.y_m)};
    r.region_max = PlanePoint{std::min(hi.x_m, tile_max.x_m), std::min(hi.y_m, tile_max.y_m)};
    if (!(r.region_max.x_m > r.region_min.x_m && r.region_max.y_m > r.region_min.y_m)) {
        throw InputError("the mission region does not overlap the forecast tile");
    }

}

// "1200 x 800 km" for a plane region.
std::string region_text(PlanePoint lo, PlanePoint hi) {
    return fixed_text((hi.x_m - lo.x_m) / 1000.0, 0) + " x " + fixed_text((hi.y_m - lo.y_m) / 1000.0, 0) + " km";
}

// Turns a search that did not reach the goal into the message a user needs.
void throw_unless_reached(const PlannedMission& plan, const PlanningSpace& space) {
    const Mission& m = plan.mission;
    const PlanRequest& r = plan.request;
    const CurrentField& field = space.field();
    switch (plan.search.status) {
        case PlanStatus::reached: break;
        case PlanStatus::invalid_request: {
            const PlanProblem p = plan.search.problem;
            if (p == PlanProblem::start_outside_region) throw InputError("--start " + describe_position(*m.start) + " lies outside the mission region and forecast tile");
            if (p == PlanProblem::goal_outside_region) throw InputError("--goal " + describe_position(*m.goal) + " lies outside the mission region and forecast tile");
            if (p == PlanProblem::start_not_navigable || p == PlanProblem::goal_not_navigable) {
                const bool start = p == PlanProblem::start_not_navigable;
                const NavigabilityBlock block = space.block_at(start ? r.start : r.goal);
                const std::string why = block == NavigabilityBlock::shallow_water
                                            ? "in water shallower than " + std::to_string(m.min_dive_depth_m) + " m"
                                        : block == NavigabilityBlock::restricted_area ? "in a restricted area"
                                        : block == NavigabilityBlock::coastline ? "within " + fixed_text(m.coastline_clearance_m, 0) + " m of the coastline ([coastline] clearance_m)"
                                        : block == NavigabilityBlock::land            ? "on land"
                                                                                      : "outside the forecast";
                throw InputError(std::string(start ? "--start " : "--goal ") + describe_position(start ? *m.start : *m.goal) +
                                 " is " + why);
            }
            if (p == PlanProblem::departure_outside_forecast) {
                throw InputError("--depart " + format_iso8601_utc(*m.depart_utc_s) + " is outside the forecast, which runs from " +
                                 format_iso8601_utc(static_cast<std::int64_t>(field.first_time_utc_s())) + " to " +
                                 format_iso8601_utc(static_cast<std::int64_t>(field.last_time_utc_s())));
            }
            throw InputError(std::string("the planning request is invalid: ") + plan_problem_name(p));
        }
        case PlanStatus::impassable:
            throw NoRouteError("no route from " + describe_position(*m.start) + " to " + describe_position(*m.goal) +
                               " in the region searched (" + region_text(r.region_min, r.region_max) +
                               "): every path is blocked by land, restricted areas or currents stronger than the glider");
        case PlanStatus::budget_exhausted:
            throw InputError("the compute budget ([graph] max_compute_s) ran out before the goal was reached");
        case PlanStatus::capacity_exceeded: throw InputError("the route needs more memory than the planner was given");
        case PlanStatus::internal_error: throw InternalError("the planner reported a broken invariant (see the line above)");
    }
}

// The search lattice: by default the forecast's own spacing, coarsened for
// a large region, and in strong currents the refined lattice, its stencil
// and A*'s weight; what was chosen and why goes into the plan's notes.
void choose_lattice(PlannedMission& plan, const CurrentField& field, const tile::TileHeader& h) {
    Mission& m = plan.mission;
    PlanRequest& r = plan.request;
    // Lattice: by default the forecast's own spacing (at least 1 km, at most
    // 5 km) and 32 directions; see docs/planning.md for the convergence study.
    // In strong currents (where the fan starts at 32 directions, 2.2 V), a
    // leg that holds its ground track follows a jet's flank only when it is
    // short: there the search's default lattice is 0.5 km with 16 directions
    // (the fan from 1.6 V) where the current may beat the glider, 2 km
    // elsewhere, searched by a weighted A*, docs/benchmarks.md. The onboard
    // plan keeps the forecast's spacing: the replanner sizes its own lattice.
    const bool spacing_given = m.lattice_spacing_m.has_value(), stencil_given = m.stencil_radius.has_value();
    const double strong_m_s = FanSelector::threshold_m_s(m.speed_m_s, defaults::kStencilRadius);
    const bool strong = field.speed_bound_m_s() >= strong_m_s;
    const bool strong_defaults = strong && !spacing_given && !stencil_given;
    const auto coarsened = [&](double spacing_m, double max_vertices, const char* finer_than, bool noted) {
        // A large region (an ocean crossing, a grown region) on a coarser
        // lattice: at most max_vertices, so the search's cost follows the
        // mission, not the square of its length.
        const LatticeSize size = lattice_size(r.region_min, r.region_max, spacing_m);
        if (size.vertices() <= max_vertices) return spacing_m;
        const double area_m2 = (r.region_max.x_m - r.region_min.x_m) * (r.region_max.y_m - r.region_min.y_m);
        const double coarser_m = std::ceil(std::sqrt(area_m2 / max_vertices) / 100.0) * 100.0;
        if (!noted) return coarser_m;
        plan.notes.push_back("the region (" + region_text(r.region_min, r.region_max) + ") is planned on a " +
                             fixed_text(coarser_m / 1000.0, 1) + " km lattice, coarser than " + finer_than +
                             ", to keep the search to about " + std::to_string(static_cast<long>(max_vertices)) +
                             " vertices ([graph] spacing_m sets it)");
        return coarser_m;
    };
    if (!spacing_given) m.lattice_spacing_m = coarsened(std::clamp(h.spacing_m, 1000.0, 5000.0), kMaxDefaultLatticeVertices, "the forecast's", !strong_defaults);
    if (!(*m.lattice_spacing_m >= 100.0)) throw InputError("[graph] spacing_m must be at least 100 m");
    r.lattice_spacing_m = *m.lattice_spacing_m;
    r.stencil_radius = static_cast<std::uint8_t>(m.stencil_radius.value_or(defaults::kStencilRadius));
    if (strong_defaults) {
        // (Never coarser than the forecast's default: 4x its vertex cap.)
        r.lattice_spacing_m = coarsened(kStrongCurrentSpacingM, kMaxStrongCurrentLatticeVertices, "0.5 km", true);
        r.stencil_radius = static_cast<std::uint8_t>(kStrongCurrentStencilRadius);
        r.coarse_factor = static_cast<std::uint8_t>(kStrongCurrentCoarseFactor);
        r.search_weight = m.search_weight.value_or(kStrongCurrentSearchWeight);
        plan.notes.push_back("currents up to " + fixed_text(field.speed_bound_m_s(), 2) + " m/s, over " +
                             fixed_text(strong_m_s / m.speed_m_s, 1) +
                             " times the glider's speed: searched on a " + fixed_text(r.lattice_spacing_m / 1000.0, 1) +
                             " km lattice with " + std::to_string(fixed_stencil_directions(r.stencil_radius)) +
                             " directions and the strong-current fan where the current may exceed the glider's " +
                             fixed_text(m.speed_m_s, 2) + " m/s, and " +
                             fixed_text(r.coarse_factor * r.lattice_spacing_m / 1000.0, 1) +
                             " km elsewhere ([graph] spacing_m or stencil_radius sets a uniform lattice)" +
                             (r.search_weight > 1.0 ? ", with A* weighted " + fixed_text(r.search_weight, 2) +
                                                          " (a lattice path within that factor of its best; [graph] search_weight)"
                                                    : std::string()));
    }
    if (!strong_defaults) r.search_weight = m.search_weight.value_or(1.0);
}

// The search's depth, algorithm, budget, dive profiles, travel costing and
// restricted areas (into the plane) from the mission.
void set_search_settings(PlannedMission& plan, const TransverseMercator& frame) {
    const Mission& m = plan.mission;
    PlanRequest& r = plan.request;
    r.min_dive_depth_m = m.min_dive_depth_m;
    r.algorithm = m.algorithm;
    r.max_compute_s = m.max_compute_s;
    if (plan.profiles.build(m.dive) != Status::ok) {
        throw InputError("[dive]: these depths give no valid dive profile (need max_depth_m >= min_depth_m + "
                         "min_amplitude_m, max_climb_to_m >= min_depth_m, at most 64 profiles)");
    }
    r.profiles = &plan.profiles;
    r.travel.speed_m_s = m.speed_m_s;
    r.travel.altitude_margin_m = m.altitude_margin_m;
    r.travel.choice = m.profile_choice;
    r.travel.deep_margin_fraction = m.deep_margin_fraction;

    // Restricted areas into the plane.
    for (const NamedPolygon& polygon : m.restricted_areas) {
        for (const GeoPosition& g : polygon.vertices) plan.area_vertices.push_back(frame.forward(GeoPoint{g.lat_deg, g.lon_deg}));
    }
    std::size_t offset = 0;
    for (const NamedPolygon& polygon : m.restricted_areas) {
        plan.areas.push_back(RestrictedArea{plan.area_vertices.data() + offset, polygon.vertices.size()});
        offset += polygon.vertices.size();
    }
    r.areas = plan.areas.data();
    r.area_count = plan.areas.size();
}

}  // namespace

MissionField::MissionField(const LoadedTile& tile, const Mission& mission) {
    const bool onboard_methods = mission.horizontal != ResampleMethod::bicubic &&
                                 (mission.depth_method == AxisMethod::nearest || mission.depth_method == AxisMethod::linear) &&
                                 (mission.time_method == AxisMethod::nearest || mission.time_method == AxisMethod::linear);
    description_ = std::string(resample_method_name(mission.horizontal)) + "/" + axis_method_name(mission.depth_method) +
                   "/" + axis_method_name(mission.time_method);
    if (onboard_methods) {
        InterpolationMethods methods;
        methods.horizontal = mission.horizontal == ResampleMethod::nearest ? HorizontalInterpolation::nearest
                                                                           : HorizontalInterpolation::bilinear;
        methods.depth = mission.depth_method == AxisMethod::nearest ? AxisInterpolation::nearest : AxisInterpolation::linear;
        methods.time = mission.time_method == AxisMethod::nearest ? AxisInterpolation::nearest : AxisInterpolation::linear;
        onboard_ = std::make_unique<TileCurrentModel>(tile.tile, methods);
        field_ = onboard_.get();
        description_ += " (the onboard model)";
    } else {
        grid_ = std::make_unique<GriddedCurrents>(gridded_currents_from_tile(tile.tile));
        host_ = std::make_unique<GriddedCurrentModel>(*grid_, HostInterpolation{mission.horizontal, mission.depth_method,
                                                                               mission.time_method});
        field_ = host_.get();
        description_ += " (host model)";
    }
}

void relink(PlannedMission& plan) {
    std::size_t offset = 0;
    for (RestrictedArea& area : plan.areas) {
        area.vertices = plan.area_vertices.data() + offset;
        offset += area.vertex_count;
    }
    plan.request.areas = plan.areas.data();
    plan.request.area_count = plan.areas.size();
    plan.request.profiles = &plan.profiles;
    plan.coastline_view = plan.coastline.view();
    plan.request.coastline = plan.coastline.used ? &plan.coastline_view : nullptr;
}

PlannedMission plan_single_leg(const LoadedTile& tile, const MissionField& mission_field, const Mission& input) {
    const auto started = std::chrono::steady_clock::now();
    PlannedMission plan;
    plan.mission = input;
    Mission& m = plan.mission;
    if (!m.start) throw InputError("no start: give --start LAT,LON or [mission] start");
    if (!m.goal) throw InputError("no goal: give --goal LAT,LON or [mission] goal");
    if (!m.depart_utc_s) throw InputError("no departure: give --depart ISO8601 or [mission] depart");
    if (!(m.speed_m_s >= 0.05 && m.speed_m_s <= 5.0)) {
        throw InputError("glider speed " + fixed_text(m.speed_m_s, 3) + " m/s: must be between 0.05 and 5 m/s");
    }
    const CurrentField& field = mission_field.field();
    plan.field_description = mission_field.description();
    const tile::TileHeader& h = tile.tile.header;
    const TransverseMercator frame = frame_of(tile);
    char proj[200];
    std::snprintf(proj, sizeof proj, "+proj=tmerc +lat_0=%.12g +lon_0=%.12g +k=%.12g +x_0=0 +y_0=0 +ellps=WGS84 +units=m",
                  h.projection_lat0_deg, h.projection_lon0_deg, h.projection_k0);
    plan.projection = proj;
    plan.frame_lat0_deg = h.projection_lat0_deg;
    plan.frame_lon0_deg = h.projection_lon0_deg;

    PlanRequest& r = plan.request;
    r.start = frame.forward(GeoPoint{m.start->lat_deg, m.start->lon_deg});
    r.goal = frame.forward(GeoPoint{m.goal->lat_deg, m.goal->lon_deg});
    r.depart_utc_s = static_cast<double>(*m.depart_utc_s);

    set_region(plan, frame, h);
    // The coastline over the whole tile (a grown region, and the onboard
    // replans, stay inside it).
    plan.coastline = mission_coastline(m.coastline_source, m.coastline_clearance_m, frame, PlanePoint{h.origin_x_m, h.origin_y_m},
                                       PlanePoint{h.origin_x_m + (h.nx - 1) * h.spacing_m, h.origin_y_m + (h.ny - 1) * h.spacing_m});
    plan.coastline_view = plan.coastline.view();
    r.coastline = plan.coastline.used ? &plan.coastline_view : nullptr;
    plan.notes.push_back(coastline_note(plan.coastline));

    choose_lattice(plan, field, h);
    set_search_settings(plan, frame);

    SizedPlanner sized(r, 0);
    Planner& planner = sized.planner;
    const PlanningSpace& space = sized.space;
    std::vector<PlanWaypoint>& path = sized.path;
    if (sized.space.build(field, r) == SpaceStatus::bad_parameters) {
        throw InternalError("the planning region or lattice spacing is invalid");
    }
    plan.search = planner.plan(space, path.data(), path.size());
    throw_unless_reached(plan, space);
    const std::size_t unsmoothed = plan.search.waypoint_count;
    std::vector<PlanWaypoint> lattice_path(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(unsmoothed));
    std::size_t count = planner.smooth(space, path.data(), unsmoothed);
    const std::vector<PlanWaypoint> unrefined(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(count));
    planner.refine(space, path.data(), count);
    if (m.extra_time_for_fewer_waypoints_s > 0.0) {
        count = planner.reduce(space, path.data(), count, static_cast<std::size_t>(m.max_waypoints_per_list) + 1,
                               m.extra_time_for_fewer_waypoints_s);
    }
    plan.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    plan.route_compute_s = plan.compute_s;
    plan.route_at_speed_s = path[count - 1].arrival_utc_s - r.depart_utc_s;

    set_route(plan, frame, std::vector<PlanWaypoint>(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(count)),
              lattice_path);
    split_route(plan);
    // Straight line, with and without current.
    plan.straight_line_length_m = std::hypot(r.goal.x_m - r.start.x_m, r.goal.y_m - r.start.y_m);
    plan.straight_line_no_current_s = plan.straight_line_length_m / m.speed_m_s;
    const LegTime straight = space.leg(r.start, r.goal, r.depart_utc_s);
    if (straight.passable()) plan.straight_line_time_s = straight.time_s;

    const std::vector<std::string> planning_notes = plan.notes;  // before any flight's
    fly_plan(plan, space, frame);
    RouteCandidateSearch candidates{field, planner, sized.space, path, frame, planning_notes};
    fly_route_candidates(plan, candidates, unrefined, count);
    plan.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    relink(plan);
    return plan;
}

}  // namespace glidepath
