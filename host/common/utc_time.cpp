#include "common/utc_time.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "glidepath/units.hpp"

namespace glidepath {

std::int64_t days_from_civil(int year, int month, int day) {
    // Howard Hinnant's days_from_civil.
    const std::int64_t y = static_cast<std::int64_t>(year) - (month <= 2 ? 1 : 0);
    const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
    const std::int64_t yoe = y - era * 400;
    const std::int64_t mp = (month + 9) % 12;
    const std::int64_t doy = (153 * mp + 2) / 5 + day - 1;
    const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

bool parse_civil_time(const std::string& raw, CivilTime& time) {
    const std::string text = trim_blanks(raw);
    int year = 0, month = 0, day = 0, consumed = 0;
    if (std::sscanf(text.c_str(), "%d-%d-%d%n", &year, &month, &day, &consumed) != 3) return false;
    if (year < -9999 || year > 9999 || month < 1 || month > 12 || day < 1 || day > 31) return false;
    time = CivilTime{};
    time.year = year;
    time.month = month;
    time.day = day;
    std::size_t pos = static_cast<std::size_t>(consumed);
    if (pos < text.size() && (text[pos] == 'T' || text[pos] == ' ')) {
        ++pos;
        int hour = 0, minute = 0, used = 0;
        if (std::sscanf(text.c_str() + pos, "%d:%d%n", &hour, &minute, &used) == 2) {
            pos += static_cast<std::size_t>(used);
            double second = 0.0;
            if (pos < text.size() && text[pos] == ':') {
                if (std::sscanf(text.c_str() + pos + 1, "%lf%n", &second, &used) != 1) return false;
                pos += 1 + static_cast<std::size_t>(used);
            }
            if (hour < 0 || hour > 24 || minute < 0 || minute > 59 || second < 0.0 || second >= 61.0) return false;
            time.hour = hour;
            time.minute = minute;
            time.second = second;
        } else if (std::sscanf(text.c_str() + pos, "%d%n", &hour, &used) == 1 && used <= 2) {
            pos += static_cast<std::size_t>(used);
            time.hour = hour;
        }
    }
    while (pos < text.size() && text[pos] == ' ') ++pos;
    if (pos < text.size()) {
        const std::string zone = text.substr(pos);
        if (zone == "Z" || zone == "UTC" || zone == "GMT" || zone == "z") return true;
        int sign = 0;
        if (zone[0] == '+') sign = 1;
        if (zone[0] == '-') sign = -1;
        if (sign == 0) return false;
        // +h, +hh, +hhmm, +h:mm or +hh:mm
        int hh = 0, mm = 0;
        std::size_t k = 1;
        const auto is_digit = [&zone](std::size_t i) { return i < zone.size() && zone[i] >= '0' && zone[i] <= '9'; };
        while (is_digit(k)) ++k;
        const std::size_t run = k - 1;
        if (run == 4 && k == zone.size()) {
            hh = (zone[1] - '0') * 10 + (zone[2] - '0');
            mm = (zone[3] - '0') * 10 + (zone[4] - '0');
        } else if (run == 1 || run == 2) {
            for (std::size_t i = 1; i < k; ++i) hh = hh * 10 + (zone[i] - '0');
            if (k < zone.size()) {
                if (zone[k] != ':' || !is_digit(k + 1) || !is_digit(k + 2) || k + 3 != zone.size()) return false;
                mm = (zone[k + 1] - '0') * 10 + (zone[k + 2] - '0');
            }
        } else {
            return false;
        }
        if (hh > 23 || mm > 59) return false;
        time.utc_offset_minutes = sign * (hh * 60 + mm);
    }
    return true;
}

std::int64_t parse_iso8601_utc(const std::string& text, const std::string& field) {
    CivilTime time;
    if (!parse_civil_time(text, time)) {
        throw InputError(field + ": '" + text + "' is not an ISO 8601 time (expected e.g. 2024-01-01T00:00:00Z)");
    }
    const double seconds = static_cast<double>(days_from_civil(time.year, time.month, time.day)) * kSecondsPerDay +
                           time.hour * 3600.0 + time.minute * 60.0 + time.second - time.utc_offset_minutes * 60.0;
    return static_cast<std::int64_t>(std::llround(seconds));
}

std::string format_iso8601_utc(std::int64_t utc_s) {
    std::int64_t days = utc_s / 86400;
    std::int64_t rem = utc_s % 86400;
    if (rem < 0) {
        rem += 86400;
        days -= 1;
    }
    // Howard Hinnant's civil_from_days.
    const std::int64_t z = days + 719468;
    const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
    const std::int64_t doe = z - era * 146097;
    const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const std::int64_t mp = (5 * doy + 2) / 153;
    const std::int64_t day = doy - (153 * mp + 2) / 5 + 1;
    const std::int64_t month = mp < 10 ? mp + 3 : mp - 9;
    const std::int64_t year = yoe + era * 400 + (month <= 2 ? 1 : 0);
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%04lld-%02lld-%02lldT%02lld:%02lld:%02lldZ", static_cast<long long>(year),
                  static_cast<long long>(month), static_cast<long long>(day), static_cast<long long>(rem / 3600),
                  static_cast<long long>((rem % 3600) / 60), static_cast<long long>(rem % 60));
    return buffer;
}

std::string format_duration(double seconds) {
    const long long total = std::llround(seconds);
    char text[48];
    std::snprintf(text, sizeof text, "%02lld:%02lld:%02lld:%02lld", total / 86400, (total / 3600) % 24, (total / 60) % 60,
                  total % 60);
    return text;
}

std::int64_t file_creation_utc_s() {
    const char* pinned = std::getenv("SOURCE_DATE_EPOCH");
    if (pinned != nullptr && *pinned != '\0') {
        char* end = nullptr;
        errno = 0;
        const long long value = std::strtoll(pinned, &end, 10);
        if (errno == 0 && *end == '\0' && value >= 0) return static_cast<std::int64_t>(value);
    }
    return static_cast<std::int64_t>(std::time(nullptr));
}

}  // namespace glidepath
