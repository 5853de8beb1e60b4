// The Slocum data reader against real gliders' files (../shared/data/gliders)
// and against the text other readers wrote of the same files: Teledyne's
// dbd2asc (usf-bass-2016/dbd2asc, format-cases/dbdreader/dbd2asc_output.txt)
// and dbd2netcdf's CSV (format-cases/dbd2netcdf). Every value is compared.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/input_error.hpp"
#include "fixture_paths.hpp"
#include "ingest/slocum_data_file.hpp"

using namespace glidepath;
using namespace glidepath::slocum;
namespace fs = std::filesystem;

namespace {

std::string gliders(const std::string& relative) {
    const std::string path = test::shared_data_dir() + "/gliders/" + relative;
    REQUIRE_MESSAGE(fs::exists(path), "missing shared data file " << path << " (CI always has ../shared/data)");
    return path;
}

// A value as dbd2asc prints it: 8-byte doubles with 15 significant digits,
// everything else with 6; NaN where not updated.
std::string dbd2asc_text(double value, int bytes) {
    if (std::isnan(value)) return "NaN";
    char text[64];
    std::snprintf(text, sizeof text, bytes == 8 ? "%.15g" : "%g", value);
    return text;
}

// Whether `printed` (another reader's text of a value) is `value` to the
// digits printed: `value` rounded to as many significant digits reads the same.
bool matches_printed(const std::string& printed, double value) {
    int digits = 0;
    bool leading = true;
    for (const char c : printed) {
        if (c == 'e' || c == 'E') break;
        if (c < '0' || c > '9') continue;
        if (c != '0') leading = false;
        if (!leading) ++digits;
    }
    if (digits == 0) return value == 0.0;
    char text[64];
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    return std::stod(text) == std::stod(printed);
}

std::vector<std::string> words(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

struct AsciiTable {
    std::vector<std::string> names;
    std::vector<std::vector<std::string>> rows;
};

// A dbd2asc file: its tags, three label lines (names, units, bytes), rows.
AsciiTable read_dbd2asc(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in);
    std::string line;
    AsciiTable table;
    while (std::getline(in, line)) {
        if (table.names.empty()) {
            if (line.find(':') != std::string::npos) continue;  // a header tag
            table.names = words(line);
            std::getline(in, line);  // units
            std::getline(in, line);  // bytes
            continue;
        }
        table.rows.push_back(words(line));
    }
    return table;
}

// Checks every value of `file`'s sensors among `table`'s columns against
// the rows `rows` (in order, one per cycle); returns the values compared.
std::size_t compare_with_dbd2asc(const DataFile& file, const AsciiTable& table, const std::vector<std::size_t>& rows) {
    REQUIRE_MESSAGE(rows.size() == file.cycle_count, file.path);
    std::size_t compared = 0;
    for (std::size_t c = 0; c < table.names.size(); ++c) {
        const int k = file.find(table.names[c]);
        if (k < 0) continue;
        const std::vector<double> values = file.column(table.names[c]);
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const std::string& expected = table.rows[rows[r]][c];
            const std::string got = dbd2asc_text(values[r], file.sensors()[static_cast<std::size_t>(k)].bytes);
            if (got != expected) {
                FAIL_CHECK(file.path << " cycle " << r << " " << table.names[c] << ": read " << got << ", dbd2asc "
                                     << expected);
                return compared;
            }
            ++compared;
        }
    }
    return compared;
}

}  // namespace

TEST_SUITE_BEGIN("shared_data");

TEST_CASE("every value of usf-bass-2016's .sbd and .tbd files equals Teledyne's dbd2asc text of them") {
    const std::string dir = gliders("usf-bass-2016");
    std::size_t files = 0, values = 0;
    for (const auto& entry : fs::directory_iterator(dir + "/dbd2asc")) {
        // usf_bass_2016_252_1_0_sbd.dat holds usf-bass-2016-252-1-0.sbd and .tbd merged in time.
        std::string stem = entry.path().stem().string();
        stem = stem.substr(0, stem.size() - 4);
        for (char& ch : stem) ch = ch == '_' ? '-' : ch;
        INFO(stem);
        const AsciiTable table = read_dbd2asc(entry.path().string());
        std::size_t science_time = table.names.size();
        for (std::size_t c = 0; c < table.names.size(); ++c) {
            if (table.names[c] == "sci_m_present_time") science_time = c;
        }
        REQUIRE(science_time < table.names.size());
        std::vector<std::size_t> flight_rows, science_rows;
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            REQUIRE(table.rows[r].size() == table.names.size());
            (table.rows[r][science_time] == "NaN" ? flight_rows : science_rows).push_back(r);
        }
        const DataFile sbd = read_data_file(dir + "/rt/binary/" + stem + ".sbd", {dir + "/config"});
        const DataFile tbd = read_data_file(dir + "/rt/binary/" + stem + ".tbd", {dir + "/config"});
        values += compare_with_dbd2asc(sbd, table, flight_rows);
        values += compare_with_dbd2asc(tbd, table, science_rows);
        ++files;
    }
    MESSAGE(files << " dbd2asc files, " << values << " values equal");
    CHECK(files == 32);
    CHECK(values > 100000);
}


// Every sensor's every cycle equal between two readings.
void check_same_values(const DataFile& a, const DataFile& b) {
    REQUIRE(a.sensors().size() == b.sensors().size());
    REQUIRE(a.cycle_count == b.cycle_count);
    for (std::size_t k = 0; k < a.sensors().size(); ++k) {
        REQUIRE(a.sensors()[k].name == b.sensors()[k].name);
        const std::vector<double> x = a.column(a.sensors()[k].name), y = b.column(b.sensors()[k].name);
        for (std::size_t c = 0; c < x.size(); ++c) {
            if (!(x[c] == y[c] || (std::isnan(x[c]) && std::isnan(y[c])))) {
                FAIL_CHECK(a.path << " and " << b.path << " differ at cycle " << c << " " << a.sensors()[k].name);
                return;
            }
        }
    }
}

TEST_CASE("a compressed file and its plain twin give identical values") {
    const std::string osu = gliders("osu684-2025-philippine-sea/dbd_files");
    std::size_t pairs = 0;
    for (const auto& entry : fs::directory_iterator(osu)) {
        if (entry.path().extension() != ".dcd") continue;
        fs::path plain = entry.path();
        plain.replace_extension(".dbd");
        if (!fs::exists(plain)) continue;
        const DataFile compressed = read_data_file(entry.path().string(), {osu + "/cache"});
        const DataFile twin = read_data_file(plain.string(), {osu + "/cache"});
        CHECK(compressed.compressed);
        CHECK_FALSE(twin.compressed);
        CHECK(compressed.cycle_count > 0);
        check_same_values(compressed, twin);
        ++pairs;
    }
    CHECK(pairs == 18);
    const std::string cases = gliders("format-cases/dbdreader");
    for (const char* stem : {"01600001", "01600000"}) {
        for (const auto& [packed, unpacked] : {std::pair{".ecd", ".ebd"}, std::pair{".dcd", ".dbd"}}) {
            const std::string a = cases + "/" + stem + packed, b = cases + "/" + stem + unpacked;
            if (!fs::exists(a) || !fs::exists(b)) continue;
            INFO(a);
            check_same_values(read_data_file(a, {cases + "/cac"}), read_data_file(b, {cases + "/cac"}));
            ++pairs;
        }
    }
    CHECK(pairs == 18 + 3);
}

TEST_CASE("dbdreader's dbd2asc text of amadeus-2014-204-05-000.dbd equals the reader's, from its second cycle") {
    // The text's label says m_till_wpt, a sensor this glider does not have;
    // its values are m_time_til_wpt's, and it begins after the stale first
    // cycle (dbd2asc leaves it out), for 24 cycles.
    const std::string cases = gliders("format-cases/dbdreader");
    const DataFile dbd = read_data_file(cases + "/amadeus-2014-204-05-000.dbd", {cases + "/cac"});
    CHECK(dbd.find("m_till_wpt") < 0);
    std::ifstream in(cases + "/dbd2asc_output.txt");
    std::string line;
    std::getline(in, line);
    REQUIRE(line.find("m_till_wpt") != std::string::npos);
    const std::vector<double> time = dbd.column("m_present_time"), till = dbd.column("m_time_til_wpt");
    const int till_bytes = dbd.sensors()[static_cast<std::size_t>(dbd.find("m_time_til_wpt"))].bytes;
    std::size_t row = 0, numbers = 0;
    while (std::getline(in, line)) {
        const std::vector<std::string> w = words(line);
        REQUIRE(w.size() == 2);
        const std::size_t cycle = row + 1;
        REQUIRE(cycle < dbd.cycle_count);
        CHECK(w[0] == dbd2asc_text(time[cycle], 8));
        CHECK(w[1] == dbd2asc_text(till[cycle], till_bytes));
        numbers += w[1] != "NaN" ? 1u : 0u;
        ++row;
    }
    CHECK(row == 24);
    CHECK(numbers >= 15);
}

TEST_CASE("dbd2netcdf's CSV of 00300000.dcd equals the reader's values, every sensor of every cycle") {
    const std::string dir = gliders("format-cases/dbd2netcdf/data");
    const DataFile dcd = read_data_file(dir + "/00300000.dcd", {dir});
    std::ifstream in(dir + "/00300000.dcd.csv");
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    for (std::stringstream s(line); std::getline(s, line, ',');) names.push_back(line);
    REQUIRE(names.size() == dcd.sensors().size());
    std::vector<std::vector<double>> columns;
    for (const std::string& name : names) {
        REQUIRE_MESSAGE(dcd.find(name) >= 0, name);
        columns.push_back(dcd.column(name));
    }
    std::size_t row = 0, compared = 0;
    while (std::getline(in, line)) {
        REQUIRE(row < dcd.cycle_count);
        std::vector<std::string> fields;
        std::size_t from = 0;
        for (std::size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1) {
            fields.push_back(line.substr(from, comma - from));
        }
        fields.push_back(line.substr(from));
        REQUIRE(fields.size() == names.size());
        for (std::size_t k = 0; k < names.size(); ++k) {
            const double got = columns[k][row];
            if (fields[k].empty()) {
                CHECK_MESSAGE(std::isnan(got), names[k] << " row " << row);
                continue;
            }
            if (!matches_printed(fields[k], got)) FAIL_CHECK(names[k] << " row " << row << ": read " << got << ", CSV " << fields[k]);
            ++compared;
        }
        ++row;
    }
    CHECK(row == dcd.cycle_count);
    MESSAGE(compared << " values equal, the other " << row * names.size() - compared << " not updated in both");
    CHECK(compared > 5000);
}

TEST_CASE("both byte orders: maria's files are little-endian, rosie's and usf-bass's big-endian, and read alike") {
    const DataFile maria = read_data_file(gliders("maria-2022-saanich/realtime_raw/maria-997-2022-164-7-0.sbd"),
                                          {gliders("maria-2022-saanich/cac")});
    CHECK_FALSE(maria.big_endian);
    const std::string rosie_dir = gliders("rosie-2019-qcsound");
    std::string rosie_file;
    for (const auto& entry : fs::recursive_directory_iterator(rosie_dir)) {
        if (entry.path().extension() == ".sbd" && rosie_file.empty()) rosie_file = entry.path().string();
    }
    REQUIRE_FALSE(rosie_file.empty());
    const DataFile rosie = read_data_file(rosie_file, {rosie_dir + "/cac"});
    CHECK(rosie.big_endian);
    for (const DataFile* f : {&maria, &rosie}) {
        // Times in 2019-2022 and fixes where the README says the gliders were.
        const std::vector<double> time = f->column("m_present_time"), lat = f->new_value_column("m_gps_lat");
        double first_time = 0, a_lat = std::nan("");
        for (double t : time) {
            if (first_time == 0 && !std::isnan(t)) first_time = t;
        }
        for (double l : lat) {
            const double degrees = nmea_to_degrees(l);
            if (std::isnan(a_lat) && !std::isnan(degrees)) a_lat = degrees;
        }
        CHECK(first_time > 1.5e9);
        CHECK(first_time < 1.7e9);
        CHECK(a_lat > 48.0);
        CHECK(a_lat < 52.0);
    }
}

TEST_CASE("every Slocum file in ../shared/data/gliders is read, or refused naming the file and what is wrong") {
    const std::string top = gliders("");
    // The refusals expected: the deliberately bad cases, and G3 files of
    // osu684 whose compressed blocks do not continue the cycles (or hold no
    // header), docs/glider-data.md.
    const std::map<std::string, std::string> refused = {
        {"empty-2014-204-05-000.dbd", "empty file"},
        {"invalid_encoding-2014-204-05-000.dbd", "unknown encoding version 6"},
        {"02450137.tcd", "compressed block 0 at byte 0 is cut short"},
        {"02380108.ecd", "compressed block 20 at byte 415901 is cut short"},
        {"hal_1002-2024-183-4-4.sbd", "cache 616d8972.cac, found in none of the folders searched"},
        {"01330005.ecd", "compressed block 21"},
        {"01330007.ecd", "compressed block 18"},
        {"01330016.ecd", "compressed block 13"},
        {"01330013.ecd", "does not begin with 'dbd_label:'"},
        {"01330005.tcd", "does not begin with 'dbd_label:'"},
        {"01330007.tcd", "does not begin with 'dbd_label:'"},
        {"01330013.tcd", "does not begin with 'dbd_label:'"},
        {"01330016.tcd", "does not begin with 'dbd_label:'"},
    };
    std::size_t read = 0, refusals = 0;
    for (const auto& entry : fs::recursive_directory_iterator(top)) {
        const fs::path p = entry.path();
        if (!entry.is_regular_file() || !is_data_file_name(p.string())) continue;
        const fs::path folder = p.parent_path(), up = folder.parent_path();
        const std::vector<std::string> caches = {(folder / "cache").string(), (folder / "cac").string(),
                                                 (up / "cache").string(), (up / "cac").string(), (up / "config").string(),
                                                 (up.parent_path() / "config").string(), folder.string()};
        const std::string name = p.filename().string();
        INFO(p.string());
        try {
            const DataFile f = read_data_file(p.string(), caches);
            CHECK_MESSAGE(refused.count(name) == 0, "expected a refusal");
            CHECK(f.sensors().size() > 0);
            ++read;
        } catch (const InputError& e) {
            const std::string message = e.what();
            CHECK_MESSAGE(message.rfind(p.string() + ": ", 0) == 0, message);
            const auto expected = refused.find(name);
            CHECK_MESSAGE(expected != refused.end(), message);
            if (expected != refused.end()) CHECK_MESSAGE(message.find(expected->second) != std::string::npos, message);
            ++refusals;
        }
    }
    MESSAGE(read << " files read, " << refusals << " refused by name");
    CHECK(read > 550);
    CHECK(refusals == refused.size());
}

TEST_CASE("a factored sensor list's cache is found without regard to case, and a missing one is named") {
    const std::string cases = gliders("format-cases/dbdreader");
    const std::string file = cases + "/amadeus-2014-204-05-000.sbd";
    const DataFile f = read_data_file(file, {cases + "/cac_missing", cases + "/cac"});
    CHECK(f.sensor_list_from.find("/cac/") != std::string::npos);
    try {
        read_data_file(file, {cases + "/cac_missing"});
        FAIL("read without its cache");
    } catch (const InputError& e) {
        const std::string message = e.what();
        CHECK(message.find(file + ": its sensor list is in the cache " + f.tag("sensor_list_crc")) == 0);
        CHECK(message.find(cases + "/cac_missing") != std::string::npos);
    }
    // rosie's caches are named in upper case.
    bool upper = false;
    for (const auto& entry : fs::directory_iterator(gliders("rosie-2019-qcsound/cac"))) {
        const std::string n = entry.path().filename().string();
        upper = upper || n.find(".CAC") != std::string::npos;
    }
    CHECK(upper);
}

TEST_SUITE_END();

TEST_CASE("NMEA positions become degrees; the invalid mark and NaN do not") {
    CHECK(nmea_to_degrees(2821.1215) == doctest::Approx(28.0 + 21.1215 / 60.0).epsilon(1e-14));
    CHECK(nmea_to_degrees(-8017.0038) == doctest::Approx(-(80.0 + 17.0038 / 60.0)).epsilon(1e-14));
    CHECK(nmea_to_degrees(-5230.5) == doctest::Approx(-52.508333333333).epsilon(1e-12));
    CHECK(std::isnan(nmea_to_degrees(69696969.0)));
    CHECK(std::isnan(nmea_to_degrees(std::nan(""))));
}

TEST_CASE("a damaged or cut data file is refused naming the file and what is wrong, never a crash") {
    const fs::path dir = fs::temp_directory_path() / ("glidepath_slocum_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const auto write = [&](const std::string& name, const std::string& bytes) {
        std::ofstream(dir / name, std::ios::binary) << bytes;
        return (dir / name).string();
    };
    const std::string header =
        "dbd_label:    DBD(dinkum_binary_data)file\nencoding_ver:    5\nnum_ascii_tags:    8\n"
        "total_num_sensors:    2\nsensors_per_cycle:    2\nstate_bytes_per_cycle:    1\n"
        "sensor_list_crc:    0\nsensor_list_factored:    0\n"
        "s: T    0    0 4 m_depth m\ns: T    1    1 8 m_present_time timestamp\n";
    const std::string known("sa\x34\x12\x79\xe9\xf6\x42\xad\x69\x7e\x54\x34\x6f\x9d\x41", 16);
    // One cycle: both sensors new (state 2 2: 0xa0), little-endian.
    const float depth = 12.5f;
    const double time = 1.5e9;
    std::string cycle = "d\xa0";
    cycle.append(reinterpret_cast<const char*>(&depth), 4);
    cycle.append(reinterpret_cast<const char*>(&time), 8);
    const DataFile good = read_data_file(write("good.dbd", header + known + cycle + cycle + "X"), {});
    CHECK(good.cycle_count == 2);
    CHECK(good.column("m_depth")[1] == 12.5);
    CHECK(good.column("m_present_time")[0] == 1.5e9);
    CHECK(good.has_end_tag);
    const auto refuses = [&](const std::string& name, const std::string& bytes, const std::string& what) {
        const std::string path = write(name, bytes);
        try {
            read_data_file(path, {});
            FAIL_CHECK(name << " was read");
        } catch (const InputError& e) {
            const std::string message = e.what();
            CHECK_MESSAGE(message.find(path + ": " + what) == 0, message);
        }
    };
    refuses("cut_value.dbd", header + known + cycle.substr(0, 9), "cut short in cycle 0's value of m_present_time");
    refuses("cut_states.dbd", header + known + "d", "cut short in cycle 0's states");
    refuses("cut_header.dbd", header.substr(0, 60), "cut short in the header");
    refuses("cut_list.dbd", header.substr(0, header.size() - 30), "cut short in the sensor list");
    refuses("no_known.dbd", header + std::string(20, 'x'), "no known-bytes cycle");
    refuses("short_known.dbd", header + "sa", "cut short before its known-bytes cycle");
    refuses("bad_tag.dbd", header + known + "q", "cycle 0 at byte");
    refuses("state3.dbd", header + known + "d\xc0", "cycle 0 (at byte");
    refuses("not.dbd", "hello\n", "not a Slocum data file");
    refuses("bad.dcd", std::string("\x00\x05" "abcde", 7), "compressed block 0 at byte 0 is damaged");
    fs::remove_all(dir);
}
