#include "ingest/slocum_dives.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "common/input_error.hpp"
#include "glidepath/units.hpp"

namespace glidepath::slocum {

namespace {

constexpr double kDiveDepthM = 10.0;    // deeper than this is a dive (subsets without x_dr_state)
constexpr double kSurfaceDepthM = 5.0;  // a GPS value reported deeper than this is no fix (subsets re-send old ones)
constexpr double kSurfaceDepthAgeS = 30.0;  // ... when that depth was measured within this
constexpr double kMinUnderwaterS = 600.0;  // a clean dive lasts at least this
constexpr double kEarthRadiusM = 6371008.8;

bool known(double v) { return v == v; }

// What one cycle of the merged flight log says, NaN where it says nothing
// new; "latest" fields carry the last value the glider reported.
struct Cycle {
    double utc_s = kUnknown;
    double dr_state = kUnknown;                       // new x_dr_state
    double fix_lat_deg = kUnknown, fix_lon_deg = kUnknown;  // a new, valid GPS fix
    double depth_m = kUnknown, speed_m_s = kUnknown;  // new values
    double water_vx = kUnknown, water_vy = kUnknown;  // new m_water_vx/vy
    double dr_time_s = kUnknown;                      // new m_dr_time
    double latest_vx = kUnknown, latest_vy = kUnknown;
    double latest_wpt_lat = kUnknown, latest_wpt_lon = kUnknown;
    double latest_lat = kUnknown, latest_lon = kUnknown;  // m_lat/m_lon, dead reckoned underwater
    double latest_correction = kUnknown;
    double latest_mag_var_rad = kUnknown;  // m_gps_mag_var
    double latest_dist_to_wpt_m = kUnknown;
    double latest_depth_m = kUnknown, latest_depth_utc_s = kUnknown;
    bool has_fix() const { return known(fix_lat_deg) && known(fix_lon_deg); }
};

char kind_of(const DataFile& f) {
    const std::string ext = std::filesystem::path(f.path).extension().string();
    return ext.size() == 4 ? static_cast<char>(std::tolower(static_cast<unsigned char>(ext[1]))) : '?';
}

int flight_rank(char kind) { return kind == 'd' ? 3 : kind == 'm' ? 2 : kind == 's' ? 1 : 0; }

// The flight files to use: one per segment (the fullest kind), in time order.
std::vector<const DataFile*> flight_files(const std::vector<DataFile>& files) {
    std::map<std::string, const DataFile*> by_segment;
    for (const DataFile& f : files) {
        if (flight_rank(kind_of(f)) == 0 || f.find("m_present_time") < 0) continue;
        std::string segment = f.tag("full_filename");
        if (segment.empty()) segment = f.path;
        const auto found = by_segment.find(segment);
        if (found == by_segment.end() || flight_rank(kind_of(*found->second)) < flight_rank(kind_of(f))) {
            by_segment[segment] = &f;
        }
    }
    std::vector<std::pair<double, const DataFile*>> timed;
    for (const auto& [segment, f] : by_segment) {
        const std::vector<double> time = f->column("m_present_time");
        double first = kUnknown;
        for (std::size_t k = 1; k < time.size() && !known(first); ++k) first = time[k];
        if (known(first)) timed.emplace_back(first, f);
    }
    std::sort(timed.begin(), timed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<const DataFile*> out;
    for (const auto& [first, f] : timed) out.push_back(f);
    return out;
}

// The cycles of `f` after its stale first one, appended to `cycles`.
void append_cycles(const DataFile& f, std::vector<Cycle>& cycles) {
    const std::vector<double> time = f.column("m_present_time");
    const std::vector<double> state = f.new_value_column("x_dr_state");
    const std::vector<double> gps_lat = f.new_value_column("m_gps_lat"), gps_lon = f.column("m_gps_lon");
    const std::vector<double> gps_status = f.column("m_gps_status");
    const std::vector<double> depth = f.new_value_column("m_depth"), speed = f.new_value_column("m_speed");
    const std::vector<double> vx = f.new_value_column("m_water_vx"), vy = f.new_value_column("m_water_vy");
    const std::vector<double> vx_all = f.column("m_water_vx"), vy_all = f.column("m_water_vy");
    const std::vector<double> dr_time = f.new_value_column("m_dr_time");
    const std::vector<double> wpt_lat = f.column("c_wpt_lat"), wpt_lon = f.column("c_wpt_lon");
    const std::vector<double> lat = f.column("m_lat"), lon = f.column("m_lon");
    const std::vector<double> correction = f.column("u_use_current_correction");
    const std::vector<double> mag_var = f.column("m_gps_mag_var");
    const std::vector<double> dist_to_wpt = f.column("m_dist_to_wpt");
    const bool status_known = f.find("m_gps_status") >= 0;
    // What is carried from cycle to cycle (and file to file): the latest
    // values; the events of a cycle (new values, fixes) are its own.
    Cycle carried;
    if (!cycles.empty()) {
        const Cycle& last = cycles.back();
        carried.latest_vx = last.latest_vx;
        carried.latest_vy = last.latest_vy;
        carried.latest_wpt_lat = last.latest_wpt_lat;
        carried.latest_wpt_lon = last.latest_wpt_lon;
        carried.latest_lat = last.latest_lat;
        carried.latest_lon = last.latest_lon;
        carried.latest_correction = last.latest_correction;
        carried.latest_mag_var_rad = last.latest_mag_var_rad;
        carried.latest_dist_to_wpt_m = last.latest_dist_to_wpt_m;
        carried.latest_depth_m = last.latest_depth_m;
        carried.latest_depth_utc_s = last.latest_depth_utc_s;
    }
    double status = 0.0;
    for (std::size_t k = 0; k < f.cycle_count; ++k) {
        // The stale first cycle sets what is carried, and is no event.
        const auto carry = [&](double& into, double value) {
            if (known(value)) into = value;
        };
        carry(carried.latest_vx, vx_all[k]);
        carry(carried.latest_vy, vy_all[k]);
        carry(carried.latest_wpt_lat, nmea_to_degrees(wpt_lat[k]));
        carry(carried.latest_wpt_lon, nmea_to_degrees(wpt_lon[k]));
        carry(carried.latest_lat, nmea_to_degrees(lat[k]));
        carry(carried.latest_lon, nmea_to_degrees(lon[k]));
        carry(carried.latest_correction, correction[k]);
        carry(carried.latest_mag_var_rad, mag_var[k]);
        carry(carried.latest_dist_to_wpt_m, dist_to_wpt[k]);
        if (known(depth[k])) {
            carried.latest_depth_m = depth[k];
            carried.latest_depth_utc_s = time[k];
        }
        if (known(gps_status[k])) status = gps_status[k];
        if (k == 0 || !known(time[k])) continue;
        Cycle c = carried;
        c.utc_s = time[k];
        c.dr_state = state[k];
        const double fix_lat = nmea_to_degrees(gps_lat[k]), fix_lon = nmea_to_degrees(gps_lon[k]);
        // A GPS value with the glider deeper than kSurfaceDepthM within the
        // last kSurfaceDepthAgeS is an old fix re-sent, not a fix.
        const bool at_surface = !known(carried.latest_depth_m) || carried.latest_depth_m < kSurfaceDepthM ||
                                !(time[k] - carried.latest_depth_utc_s <= kSurfaceDepthAgeS);
        if (known(fix_lat) && known(fix_lon) && (!status_known || status == 0.0) && at_surface) {
            c.fix_lat_deg = fix_lat;
            c.fix_lon_deg = fix_lon;
        }
        c.depth_m = depth[k];
        c.speed_m_s = speed[k];
        c.water_vx = vx[k];
        c.water_vy = vy[k];
        c.dr_time_s = dr_time[k];
        cycles.push_back(c);
    }
}

// Builds the dives from the merged cycles.
class DiveBuilder {
public:
    explicit DiveBuilder(bool has_dr_state) : has_dr_state_(has_dr_state) {}

    void add(const Cycle& c, const Cycle* before) {
        const bool underwater_now = underwater(c);
        if (!diving_ && underwater_now) begin(c);
        if (diving_) {
            during(c, before);
            if (!underwater_now) surface(c, before);
        } else if (!dives_.empty() && surfaced_) {
            after(c, before);
        }
        if (c.has_fix()) last_fix_ = Fix{c.utc_s, c.fix_lat_deg, c.fix_lon_deg};
        if (known(c.dr_state)) state_ = c.dr_state;
    }
    std::vector<Dive> finish() { return std::move(dives_); }

private:
    bool has_dr_state_;
    bool diving_ = false, surfaced_ = false;
    double state_ = kUnknown;
    Fix last_fix_;
    std::vector<Dive> dives_;
    double speed_sum_ = 0.0;
    std::size_t speed_count_ = 0;
    double deep_since_ = kUnknown, last_deep_ = kUnknown, shallow_between_ = kUnknown, shallow_candidate_ = kUnknown;
    Fix last_surface_fix_;

    // Underwater by the glider's own state where it has one, else by depth
    // since the last fix.
    bool underwater(const Cycle& c) const {
        if (has_dr_state_) {
            const double s = known(c.dr_state) ? c.dr_state : state_;
            return s == 1.0;
        }
        if (c.has_fix()) return false;
        return diving_ || (known(c.depth_m) && c.depth_m > kDiveDepthM);
    }
    void begin(const Cycle& c) {
        Dive d;
        // The fix of the cycle the dive began in counts as its start.
        d.start = c.has_fix() ? Fix{c.utc_s, c.fix_lat_deg, c.fix_lon_deg} : last_fix_;
        d.dive_utc_s = has_dr_state_ ? c.utc_s : d.start.utc_s;
        d.dac_used_east_m_s = c.latest_vx;
        d.dac_used_north_m_s = c.latest_vy;
        d.current_correction = c.latest_correction;
        if (known(c.latest_wpt_lat)) d.waypoints.push_back(CommandedWaypoint{c.latest_wpt_lat, c.latest_wpt_lon, Fix{}, kUnknown});
        dives_.push_back(d);
        diving_ = true;
        surfaced_ = false;
        speed_sum_ = 0.0;
        speed_count_ = 0;
        deep_since_ = last_deep_ = shallow_between_ = shallow_candidate_ = kUnknown;
    }

    void during(const Cycle& c, const Cycle* before) {
        Dive& d = dives_.back();
        if (known(c.depth_m)) {
            d.depth_min_m = known(d.depth_min_m) ? std::fmin(d.depth_min_m, c.depth_m) : c.depth_m;
            d.depth_max_m = known(d.depth_max_m) ? std::fmax(d.depth_max_m, c.depth_m) : c.depth_m;
            // The shallowest point between two times below kDiveDepthM: a yo's climb-to inflection.
            if (c.depth_m > kDiveDepthM) {
                if (known(last_deep_) && known(shallow_candidate_)) {
                    shallow_between_ = known(shallow_between_) ? std::fmin(shallow_between_, shallow_candidate_) : shallow_candidate_;
                }
                if (!known(deep_since_)) deep_since_ = c.utc_s;
                last_deep_ = c.utc_s;
                shallow_candidate_ = kUnknown;
            } else if (known(last_deep_)) {
                shallow_candidate_ = known(shallow_candidate_) ? std::fmin(shallow_candidate_, c.depth_m) : c.depth_m;
            }
        }
        if (known(c.speed_m_s)) {
            speed_sum_ += c.speed_m_s;
            ++speed_count_;
        }
        if (known(c.latest_wpt_lat) && (d.waypoints.empty() || d.waypoints.back().lat_deg != c.latest_wpt_lat ||
                                        d.waypoints.back().lon_deg != c.latest_wpt_lon)) {
            const Cycle& at = before != nullptr ? *before : c;
            d.waypoints.push_back(CommandedWaypoint{c.latest_wpt_lat, c.latest_wpt_lon, Fix{c.utc_s, at.latest_lat, at.latest_lon},
                                                    at.latest_dist_to_wpt_m});
        }
        if (c.has_fix() && has_dr_state_ && underwater(c) && c.utc_s > d.dive_utc_s) d.mid_dive_fix = true;
    }

    void surface(const Cycle& c, const Cycle* before) {
        Dive& d = dives_.back();
        d.surface_utc_s = c.utc_s;
        if (speed_count_ > 0) d.mean_speed_m_s = speed_sum_ / static_cast<double>(speed_count_);
        d.yo_min_depth_m = shallow_between_;
        diving_ = false;
        surfaced_ = true;
        last_surface_fix_ = Fix{};
        after(c, before);
    }

    // The surface time after the newest dive: its end fix, DACs, m_dr_time,
    // the dead-reckoned position before the fix, the drift until the next dive.
    void after(const Cycle& c, const Cycle* before) {
        Dive& d = dives_.back();
        if (!d.end.known()) {
            if (c.has_fix()) {
                d.end = Fix{c.utc_s, c.fix_lat_deg, c.fix_lon_deg};
                d.gps_mag_var_rad = c.latest_mag_var_rad;
                const Cycle& dr = before != nullptr ? *before : c;
                d.dead_reckoned = Fix{dr.utc_s, dr.latest_lat, dr.latest_lon};
                if (known(dr.latest_lat) && known(dr.latest_lon)) {
                    d.dr_error_m = surface_distance_m(dr.latest_lat, dr.latest_lon, d.end.lat_deg, d.end.lon_deg);
                }
                if (!has_dr_state_) d.surface_utc_s = c.utc_s;
            }
        }
        if (known(c.dr_time_s) && c.dr_time_s > 0 && !known(d.dr_time_s)) d.dr_time_s = c.dr_time_s;
        if (known(c.water_vx) && known(c.water_vy) && d.end.known()) {
            if (!known(d.dac_first_east_m_s)) {
                d.dac_first_east_m_s = c.water_vx;
                d.dac_first_north_m_s = c.water_vy;
            }
            d.dac_refined_east_m_s = c.water_vx;
            d.dac_refined_north_m_s = c.water_vy;
        }
        if (c.has_fix()) {
            last_surface_fix_ = Fix{c.utc_s, c.fix_lat_deg, c.fix_lon_deg};
            if (d.end.known() && last_surface_fix_.utc_s > d.end.utc_s) {
                d.surface_drift_m_s = surface_distance_m(d.end.lat_deg, d.end.lon_deg, last_surface_fix_.lat_deg,
                                                         last_surface_fix_.lon_deg) /
                                      (last_surface_fix_.utc_s - d.end.utc_s);
            }
        }
        if (known(d.surface_utc_s)) d.surface_time_s = c.utc_s - d.surface_utc_s;
    }
};

}  // namespace

EastNorth Dive::used_dac_east_north() const {
    return glider_axes_to_east_north(start.lat_deg, start.lon_deg, gps_mag_var_or_zero(), dac_used_east_m_s, dac_used_north_m_s);
}

EastNorth Dive::refined_dac_east_north() const {
    return glider_axes_to_east_north(end.lat_deg, end.lon_deg, gps_mag_var_or_zero(), dac_refined_east_m_s, dac_refined_north_m_s);
}

bool Dive::clean() const {
    return start.known() && end.known() && !mid_dive_fix && known(dac_first_east_m_s) && known(surface_utc_s) &&
           underwater_s() >= kMinUnderwaterS;
}

DiveRecord dive_record(const Dive& d) {
    DiveRecord r;
    r.start_utc_s = d.dive_utc_s;
    r.end_utc_s = known(d.dr_time_s) ? d.dive_utc_s + d.dr_time_s : d.surface_utc_s;
    r.start_lat_deg = d.start.lat_deg;
    r.start_lon_deg = d.start.lon_deg;
    r.end_lat_deg = d.end.lat_deg;
    r.end_lon_deg = d.end.lon_deg;
    const EastNorth dac = d.refined_dac_east_north();  // (the history keeps true east/north)
    r.dac_east_m_s = dac.east;
    r.dac_north_m_s = dac.north;
    r.track_known = d.start.known();
    const double climb_to = known(d.yo_min_depth_m) ? d.yo_min_depth_m : d.depth_min_m;
    r.profile_known = known(climb_to) && known(d.depth_max_m);
    r.climb_to_m = r.profile_known ? std::fmax(0.0, climb_to) : 0.0;
    r.dive_to_m = r.profile_known ? d.depth_max_m : 0.0;
    return r;
}

double surface_distance_m(double lat0_deg, double lon0_deg, double lat1_deg, double lon1_deg) {
    const double p0 = lat0_deg * kDegToRad, p1 = lat1_deg * kDegToRad;
    const double dp = p1 - p0, dl = (lon1_deg - lon0_deg) * kDegToRad;
    const double a = std::sin(dp / 2) * std::sin(dp / 2) + std::cos(p0) * std::cos(p1) * std::sin(dl / 2) * std::sin(dl / 2);
    return 2.0 * kEarthRadiusM * std::asin(std::sqrt(std::fmin(1.0, a)));
}

Deployment extract_dives(const std::vector<DataFile>& files) {
    Deployment deployment;
    const std::vector<const DataFile*> flight = flight_files(files);
    if (flight.empty()) {
        throw InputError("glider files: no flight file (.dbd, .sbd, .mbd or their compressed twins) with m_present_time");
    }
    static const char* const kNavigation[] = {"m_present_time", "m_gps_lat", "m_gps_lon", "m_gps_status", "m_lat", "m_lon",
                                              "m_depth", "m_water_vx", "m_water_vy", "m_dr_time", "x_dr_state",
                                              "m_speed", "c_wpt_lat", "c_wpt_lon", "u_use_current_correction",
                                              "m_gps_mag_var"};
    for (const char* sensor : kNavigation) {
        const bool carried = std::any_of(flight.begin(), flight.end(), [&](const DataFile* f) { return f->find(sensor) >= 0; });
        if (!carried) deployment.missing_sensors.emplace_back(sensor);
    }
    // Bounded by the glider's own states only where the files report them
    // (a subset may list x_dr_state and never send it).
    deployment.has_dr_state = std::any_of(flight.begin(), flight.end(), [](const DataFile* f) {
        const int k = f->find("x_dr_state");
        return k >= 0 && f->new_value_count(static_cast<std::size_t>(k)) > 1;
    });
    if (std::find(deployment.missing_sensors.begin(), deployment.missing_sensors.end(), "m_gps_lat") !=
        deployment.missing_sensors.end()) {
        throw InputError("glider files: no flight file carries m_gps_lat (no GPS fixes to bound dives)");
    }
    std::vector<Cycle> cycles;
    for (const DataFile* f : flight) {
        deployment.files.push_back(f->path);
        append_cycles(*f, cycles);
    }
    std::stable_sort(cycles.begin(), cycles.end(), [](const Cycle& a, const Cycle& b) { return a.utc_s < b.utc_s; });
    DiveBuilder builder(deployment.has_dr_state);
    for (std::size_t k = 0; k < cycles.size(); ++k) builder.add(cycles[k], k > 0 ? &cycles[k - 1] : nullptr);
    deployment.dives = builder.finish();
    // A dive still underwater when the files end has no end: dropped.
    while (!deployment.dives.empty() && !deployment.dives.back().end.known()) deployment.dives.pop_back();
    std::string name = flight.front()->tag("full_filename");
    if (name.empty()) name = std::filesystem::path(flight.front()->path).stem().string();
    const std::size_t year = name.find("-20");
    deployment.glider = year == std::string::npos ? name : name.substr(0, year);
    return deployment;
}

}  // namespace glidepath::slocum
