#include "study/study_results.hpp"

#include "study/closed_loop_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "common/utc_time.hpp"
#include "flight/glider_flight.hpp"
#include "ingest/forecast_loading.hpp"
#include "outputs/plan_outputs.hpp"
#include "plan/flown_plan.hpp"
#include "plan/mission.hpp"
#include "plan/mission_planner.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

std::optional<double> number_or_null(const nlohmann::json& j, const char* key) {
    if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
    return j.at(key).get<double>();
}

std::string base_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string csv_number(const std::optional<double>& value) {
    if (!value) return "";
    std::ostringstream text;
    text.precision(10);
    text << *value;
    return text.str();
}

nlohmann::json json_number(const std::optional<double>& value) { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); }

// The p-th percentile (0-100) of values, a missing one counted as never
// arriving (infinity), by the nearest-rank method.
double percentile_of(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    const std::size_t rank = static_cast<std::size_t>(std::ceil(p / 100.0 * values.size()));
    return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// The plan of `folder` (a plan case's output) flown by the vehicle model
// through `field`; the travel time, or nullopt if it does not arrive.
std::optional<double> fly_plan_folder(const std::string& folder, const nlohmann::json& plan_json, const Mission& mission,
                                      const LoadedTile& tile, const MissionField& field) {
    const TransverseMercator frame = tile_frame(tile.tile.header);
    std::vector<std::vector<PlanePoint>> points;
    std::vector<FlightList> lists;
    for (const auto& list : plan_json.at("goto_lists")) {
        points.emplace_back();
        for (const GeoPosition& g : read_goto_file(folder + "/" + list.at("file").get<std::string>())) {
            points.back().push_back(frame.forward(GeoPoint{g.lat_deg, g.lon_deg}));
        }
    }
    std::size_t k = 0;
    for (const auto& list : plan_json.at("goto_lists")) {
        lists.push_back(FlightList{points[k].data(), points[k].size(), list.at("climb_to_m").get<double>(),
                                   list.at("dive_to_m").get<double>()});
        ++k;
    }
    const bool correction = plan_json.at("flight").at("current_correction").get<bool>();
    const double depart = static_cast<double>(parse_iso8601_utc(plan_json.at("departure").get<std::string>(), folder));
    const PlanePoint start = frame.forward(GeoPoint{mission.start->lat_deg, mission.start->lon_deg});
    const PlanePoint goal = frame.forward(GeoPoint{mission.goal->lat_deg, mission.goal->lon_deg});
    const double max_s = std::max(30.0 * 86400.0, 4.0 * plan_json.at("travel_time_s").get<double>());
    const FlightPrediction flight = predict_flight(field.field(), plan_flight_vehicle(mission, correction), start, depart, goal,
                                                   lists.data(), lists.size(), max_s);
    if (!flight.arrived()) return std::nullopt;
    return flight.arrival_utc_s - depart;
}

std::string svg_text(const std::string& text) {
    std::string out;
    for (const char ch : text) out += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
    return out;
}

// Arrival against departure (ensemble) or the (c)/(b) and (c)/(a) ratios
// (closed loop), as an SVG a pilot reads at a glance.
std::string results_svg(const StudyManifest& m, const StudyResults& r) {
    const double width = 720, height = 420, left = 70, right = 20, top = 40, bottom = 60;
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    struct Point {
        double x, y;
        bool marked;
        std::string colour;
    };
    std::vector<Point> points, medians;  // medians: closed loop, one bar per ratio (marked: has values)
    double x_span = 0.0;                 // closed loop: the x axis is fixed at [0, 3]
    std::string title, x_label, y_label;
    if (m.spec.kind == StudyKind::ensemble) {
        title = "arrival against departure across members (ring: robust choice)";
        x_label = "departure, hours after the first";
        y_label = "travel time, days";
        const double first = m.spec.departures.empty() ? 0.0 : static_cast<double>(m.spec.departures.front());
        for (const StudyRow& row : r.rows) {
            if (!row.travel_time_s) continue;
            const double depart = row.departure.empty() ? first : static_cast<double>(parse_iso8601_utc(row.departure, "row"));
            const double y = (row.flown_percentile_s ? *row.flown_percentile_s : *row.travel_time_s) / 86400.0;
            bool chosen = false;
            for (const RobustChoice& c : r.choices) chosen = chosen || c.case_id == row.id;
            points.push_back({(depart - first) / 3600.0, y, chosen, "#3465a4"});
        }
    } else {
        title = "closed loop: distributions of (c)/(b), (c)/(a), (d)/(c) over the cases (bar: median)";
        x_label = "(c)/(b)                                 (c)/(a)                                 (d)/(c)";
        y_label = "ratio of travel times";
        const ClosedLoopSummary summary = summarise_closed_loop(r.rows);
        const std::vector<double>* columns[3] = {&summary.c_over_b, &summary.c_over_a, &summary.d_over_c};
        const char* colours[3] = {"#3465a4", "#f57900", "#4e9a06"};
        for (int k = 0; k < 3; ++k) {
            const std::vector<double>& values = *columns[k];
            for (std::size_t i = 0; i < values.size(); ++i) {
                const double jitter = values.size() > 1 ? 0.5 * static_cast<double>(i) / (values.size() - 1) - 0.25 : 0.0;
                points.push_back({0.5 + k + jitter, values[i], false, colours[k]});
            }
            medians.push_back({0.5 + k, median_of(values), !values.empty(), colours[k]});
        }
        x_span = 3.0;
    }
    double x0 = 0, x1 = x_span > 0 ? x_span : 1, y0 = 1e300, y1 = -1e300;
    for (const Point& p : points) {
        if (x_span <= 0) x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    }
    if (points.empty()) y0 = 0, y1 = 1;
    if (y1 - y0 < 1e-9) y0 -= 0.5, y1 += 0.5;
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad;
    y1 += pad;
    const auto sx = [&](double x) { return left + (x - x0) / (x1 - x0 + 1e-12) * (width - left - right); };
    const auto sy = [&](double y) { return height - bottom - (y - y0) / (y1 - y0) * (height - top - bottom); };
    svg << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">" << svg_text(title) << "</text>\n";
    svg << "<line x1=\"" << left << "\" y1=\"" << height - bottom << "\" x2=\"" << width - right << "\" y2=\""
        << height - bottom << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left
        << "\" y2=\"" << height - bottom << "\" stroke=\"black\"/>\n";
    for (int k = 0; k <= 4; ++k) {
        const double y = y0 + k * (y1 - y0) / 4, x = x0 + k * (x1 - x0) / 4;
        svg << "<text x=\"" << left - 6 << "\" y=\"" << sy(y) + 4 << "\" text-anchor=\"end\">" << std::fixed;
        svg.precision(2);
        svg << y << "</text>\n<text x=\"" << sx(x) << "\" y=\"" << height - bottom + 16 << "\" text-anchor=\"middle\">";
        svg.precision(1);
        svg << x << "</text>\n";
    }
    svg << "<text x=\"" << (left + width - right) / 2 << "\" y=\"" << height - 18 << "\" text-anchor=\"middle\">"
        << svg_text(x_label) << "</text>\n<text x=\"16\" y=\"" << (top + height - bottom) / 2
        << "\" transform=\"rotate(-90 16 " << (top + height - bottom) / 2 << ")\" text-anchor=\"middle\">"
        << svg_text(y_label) << "</text>\n";
    svg.precision(2);
    for (const Point& p : points) {
        svg << "<circle cx=\"" << sx(p.x) << "\" cy=\"" << sy(p.y) << "\" r=\"3\" fill=\"" << p.colour << "\" opacity=\"0.7\"/>\n";
        if (p.marked) svg << "<circle cx=\"" << sx(p.x) << "\" cy=\"" << sy(p.y) << "\" r=\"8\" fill=\"none\" stroke=\"#cc0000\" stroke-width=\"2\"/>\n";
    }
    for (const Point& bar : medians) {
        if (!bar.marked) continue;
        svg << "<line x1=\"" << sx(bar.x - 0.35) << "\" y1=\"" << sy(bar.y) << "\" x2=\"" << sx(bar.x + 0.35) << "\" y2=\""
            << sy(bar.y) << "\" stroke=\"" << bar.colour << "\" stroke-width=\"3\"/>\n";
    }
    if (x_span > 0 && y0 < 1.0 && y1 > 1.0) {
        svg << "<line x1=\"" << sx(0) << "\" y1=\"" << sy(1.0) << "\" x2=\"" << sx(x_span) << "\" y2=\"" << sy(1.0)
            << "\" stroke=\"#888888\" stroke-dasharray=\"4,3\"/>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

// One case's row: its status (r's counts updated) and, once done, what its
// result file says; a done plan's plan.json goes into `plans` by id.
StudyRow case_row(const StudyFolder& folder, const StudyManifest& m, const StudyCase& c, StudyResults& r,
                  std::map<std::string, nlohmann::json>& plans) {
    StudyRow row;
    if (c.command == "sim" && c.member_index >= 0 && static_cast<std::size_t>(c.member_index) < m.spec.pairs.size()) {
        row.recorded_d_s = m.spec.pairs[static_cast<std::size_t>(c.member_index)].recorded_d_s;
    }
    row.id = c.id;
    row.command = c.command;
    row.member = c.command == "plan" ? base_name(c.member) : c.member;
    row.mission = base_name(c.mission);
    row.departure = c.depart_utc_s ? format_iso8601_utc(*c.depart_utc_s) : "";
    row.speed_m_s = c.speed_m_s.value_or(0.0);
    row.log = folder.log(c);
    if (!case_done(folder, c)) {
        const int code = case_exit_code(folder, c);
        row.status = code < 0 ? "not run" : "failed (exit " + std::to_string(code) + ")";
        (code < 0 ? r.not_run : r.failed)++;
        return row;
    }
    row.status = "done";
    ++r.done;
    std::ifstream file(folder.case_dir(c) + "/" + case_result_file(c));
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(file);
    } catch (const nlohmann::json::exception& error) {
        throw InputError(folder.case_dir(c) + "/" + case_result_file(c) + ": unreadable: " + error.what());
    }
    if (c.command == "plan") {
        row.travel_time_s = number_or_null(j, "travel_time_s");
        row.path_length_m = number_or_null(j, "path_length_m");
        row.ideal_travel_time_s = number_or_null(j.at("flight"), "ideal_travel_time_s");
        row.flight_arrived = j.at("flight").at("arrived").get<bool>();
        row.compute_s = j.at("compute_time_s").get<double>();
        if (row.departure.empty()) row.departure = j.at("departure").get<std::string>();
        if (row.speed_m_s == 0.0) row.speed_m_s = j.at("settings").at("speed_m_s").get<double>();
        plans[c.id] = j;
    } else {
        for (const auto& s : j.at("scenarios")) {
            const std::string which = s.at("scenario").get<std::string>();
            const std::optional<double> t = number_or_null(s, "travel_time_s");
            if (which == "a") row.a_s = t;
            if (which == "b") row.b_s = t;
            if (which == "c") {
                row.c_s = t;
                row.c_longest_held_s = s.value("longest_held_s", 0.0);
                row.c_max_replan_s = s.value("max_replan_compute_s", 0.0);
            }
            if (which == "d") row.d_s = t;
        }
        row.compute_s = j.at("planning_s").get<double>() + j.at("scenarios_s").get<double>();
        if (row.departure.empty()) row.departure = j.at("departure").get<std::string>();
    }
    return row;
}

// The ensemble's cross-evaluation: each done plan flown through every member
// of its mission, its percentile time, and each mission's robust choice.
void cross_evaluate(const StudyFolder& folder, const StudyManifest& m, const std::map<std::string, nlohmann::json>& plans,
                    StudyResults& r) {
    for (std::size_t q = 0; q < m.spec.missions.size(); ++q) {
        const Mission base = read_mission_file(m.spec.missions[q]);
        // Each member once, over the mission's area (as its plans read
        // it); one that cannot be read (its plans failed too) is left
        // out of every plan's cross-evaluation, and named.
        std::vector<std::unique_ptr<LoadedTile>> tiles;
        std::vector<std::unique_ptr<MissionField>> fields;
        for (std::size_t member_index = 0; member_index < m.spec.members.size(); ++member_index) {
            const std::string& member = m.spec.members[member_index];
            try {
                ForecastArea area = forecast_area(base);
                if (m.spec.member_realizations[member_index] >= 0) {
                    area.realization = static_cast<std::size_t>(m.spec.member_realizations[member_index]);
                }
                auto tile = std::make_unique<LoadedTile>(load_forecast({member}, "", "", area));
                fields.push_back(std::make_unique<MissionField>(*tile, base));
                tiles.push_back(std::move(tile));
            } catch (const InputError& error) {
                if (q == 0) r.unreadable_members.push_back(member + ": " + error.what());
            }
        }
        std::optional<RobustChoice> choice;
        for (std::size_t k = 0; k < r.rows.size(); ++k) {
            StudyRow& row = r.rows[k];
            const auto found = plans.find(row.id);
            if (found == plans.end() || m.cases[k].mission_index != static_cast<int>(q)) continue;
            Mission mission = base;
            mission.speed_m_s = row.speed_m_s;
            std::vector<double> times;
            for (std::size_t member = 0; member < tiles.size(); ++member) {
                const std::optional<double> t = fly_plan_folder(folder.case_dir(m.cases[k]), found->second, mission,
                                                                *tiles[member], *fields[member]);
                row.flown_through_members_s.push_back(t);
                times.push_back(t ? *t : std::numeric_limits<double>::infinity());
            }
            if (times.empty()) continue;
            const double p = percentile_of(times, m.spec.percentile);
            if (std::isfinite(p)) row.flown_percentile_s = p;
            if (row.flown_percentile_s && (!choice || p < choice->percentile_travel_time_s)) {
                choice = RobustChoice{base_name(m.spec.missions[q]), "", row.id, row.departure, row.member,
                                      m.spec.percentile, p};
            }
        }
        if (!choice) continue;
        choice->dir = folder.dir + "/choice";
        if (m.spec.missions.size() > 1) choice->dir += "/" + std::filesystem::path(m.spec.missions[q]).stem().string();
        r.choices.push_back(*choice);
    }
}

// results.csv and results.json's rows (timing in compute_s only).
void results_tables(const StudyResults& r, std::string& csv_text, nlohmann::json& rows) {
    std::ostringstream csv;
    csv << "case,command,mission,member,departure,speed_m_s,status,travel_time_s,ideal_travel_time_s,path_length_m,flight_arrived,"
           "a_s,b_s,c_s,d_s,c_over_b,c_over_a,c_longest_held_s,c_max_replan_s,recorded_d_s,flown_percentile_s,compute_s\n";
    rows = nlohmann::json::array();
    for (const StudyRow& row : r.rows) {
        const std::optional<double> c_over_b = row.c_s && row.b_s ? std::optional<double>(*row.c_s / *row.b_s) : std::nullopt;
        const std::optional<double> c_over_a = row.c_s && row.a_s ? std::optional<double>(*row.c_s / *row.a_s) : std::nullopt;
        csv << csv_cell(row.id) << "," << row.command << "," << csv_cell(row.mission) << "," << csv_cell(row.member) << ","
            << row.departure << "," << csv_number(row.speed_m_s) << "," << csv_cell(row.status) << "," << csv_number(row.travel_time_s) << "," << csv_number(row.ideal_travel_time_s) << ","
            << csv_number(row.path_length_m) << "," << (row.status == "done" && row.command == "plan" ? (row.flight_arrived ? "1" : "0") : "")
            << "," << csv_number(row.a_s) << "," << csv_number(row.b_s) << "," << csv_number(row.c_s) << ","
            << csv_number(row.d_s) << "," << csv_number(c_over_b) << "," << csv_number(c_over_a) << ","
            << (row.command == "plan" ? "" : csv_number(row.c_longest_held_s)) << ","
            << (row.command == "plan" ? "" : csv_number(row.c_max_replan_s)) << "," << csv_number(row.recorded_d_s) << ","
            << csv_number(row.flown_percentile_s) << "," << csv_number(row.compute_s) << "\n";
        nlohmann::json through = nlohmann::json::array();
        for (const auto& t : row.flown_through_members_s) through.push_back(json_number(t));
        rows.push_back({{"case", row.id},
                        {"command", row.command},
                        {"mission", row.mission},
                        {"member", row.member},
                        {"departure", row.departure},
                        {"speed_m_s", row.speed_m_s},
                        {"status", row.status},
                        {"log", row.log},
                        {"travel_time_s", json_number(row.travel_time_s)},
                        {"ideal_travel_time_s", json_number(row.ideal_travel_time_s)},
                        {"path_length_m", json_number(row.path_length_m)},
                        {"flight_arrived", row.flight_arrived},
                        {"a_s", json_number(row.a_s)},
                        {"b_s", json_number(row.b_s)},
                        {"c_s", json_number(row.c_s)},
                        {"d_s", json_number(row.d_s)},
                        {"recorded_d_s", json_number(row.recorded_d_s)},
                        {"c_over_b", json_number(c_over_b)},
                        {"c_over_a", json_number(c_over_a)},
                        {"c_longest_held_s", row.command == "plan" ? nlohmann::json() : nlohmann::json(row.c_longest_held_s)},
                        {"c_max_replan_s", row.command == "plan" ? nlohmann::json() : nlohmann::json(row.c_max_replan_s)},
                        {"flown_through_members_s", through},
                        {"flown_percentile_s", json_number(row.flown_percentile_s)},
                        {"compute_s", row.compute_s}});
    }
    csv_text = csv.str();
}

// Each chosen plan's upload files copied under folder/choice, and their json.
nlohmann::json copy_robust_choices(const StudyFolder& folder, const StudyManifest& m, const StudyResults& r) {
    nlohmann::json choices = nlohmann::json::array();
    std::filesystem::remove_all(folder.dir + "/choice");
    for (const RobustChoice& choice : r.choices) {
        choices.push_back({{"mission", choice.mission},
                           {"case", choice.case_id},
                           {"departure", choice.departure},
                           {"member", choice.member},
                           {"percentile", choice.percentile},
                           {"percentile_travel_time_s", choice.percentile_travel_time_s},
                           {"files", choice.dir}});
        std::filesystem::create_directories(choice.dir);
        for (const StudyCase& c : m.cases) {
            if (c.id != choice.case_id) continue;
            for (const auto& entry : std::filesystem::directory_iterator(folder.case_dir(c))) {
                const std::string name = entry.path().filename().string();
                if (name.rfind("goto_l", 0) == 0 || name.rfind("yo", 0) == 0 || name == "plan.json") {
                    std::filesystem::copy_file(entry.path(), choice.dir + "/" + name);
                }
            }
        }
    }
    return choices;
}

}  // namespace

StudyResults collect_study(const StudyFolder& folder) {
    const StudyManifest m = read_study_manifest(folder);
    StudyResults r;
    std::map<std::string, nlohmann::json> plans;  // done plan cases, by id
    for (const StudyCase& c : m.cases) r.rows.push_back(case_row(folder, m, c, r, plans));
    if (m.spec.kind == StudyKind::ensemble && m.spec.cross_evaluation && !plans.empty()) cross_evaluate(folder, m, plans, r);
    std::string csv;
    nlohmann::json rows;
    results_tables(r, csv, rows);
    nlohmann::json out = {{"kind", study_kind_name(m.spec.kind)},
                          {"study_file", m.spec.path},
                          {"cases", m.cases.size()},
                          {"done", r.done},
                          {"failed", r.failed},
                          {"not_run", r.not_run},
                          {"members_left_out_of_cross_evaluation", r.unreadable_members},
                          {"rows", rows}};
    out["robust_choices"] = copy_robust_choices(folder, m, r);
    write_file_atomically(folder.dir + "/results.csv", csv);
    write_file_atomically(folder.dir + "/results.json", out.dump(1) + "\n");
    write_file_atomically(folder.dir + "/results.svg", results_svg(m, r));
    if (m.spec.kind == StudyKind::closed_loop) {
        write_file_atomically(folder.dir + "/closed_loop.md", closed_loop_markdown(summarise_closed_loop(r.rows), r.rows));
    }
    return r;
}

std::string failed_cases_text(const StudyResults& results) {
    std::string text;
    for (const StudyRow& row : results.rows) {
        if (row.status.rfind("failed", 0) == 0) text += "  " + row.id + ": " + row.status + ", log " + row.log + "\n";
    }
    return text;
}

}  // namespace glidepath
