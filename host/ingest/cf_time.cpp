#include "ingest/cf_time.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "common/input_error.hpp"

namespace glidepath {

namespace {

constexpr double kSecondsPerDay = 86400.0;

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::string trim(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

bool gregorian_leap(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

// Days from 1970-01-01 to a Julian-calendar date (via Julian day numbers).
std::int64_t days_from_julian(int year, int month, int day) {
    const int a = (14 - month) / 12;
    const std::int64_t y = static_cast<std::int64_t>(year) + 4800 - a;
    const int m = month + 12 * a - 3;
    const std::int64_t jdn = day + (153 * m + 2) / 5 + 365 * y + y / 4 - 32083;
    return jdn - 2440588;  // JDN of 1970-01-01
}

constexpr int kCumulativeDaysNoleap[13] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334, 365};
constexpr int kDaysInMonthNoleap[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

int model_year_days(Calendar calendar) {
    switch (calendar) {
        case Calendar::noleap: return 365;
        case Calendar::all_leap: return 366;
        case Calendar::day360: return 360;
        default: return 0;
    }
}

// Day of year (0-based) of month/day in a model calendar.
int model_day_of_year(Calendar calendar, int month, int day) {
    if (calendar == Calendar::day360) return (month - 1) * 30 + (day - 1);
    int doy = kCumulativeDaysNoleap[month - 1] + (day - 1);
    if (calendar == Calendar::all_leap && month > 2) doy += 1;
    return doy;
}

// Real UTC seconds of the start of a Gregorian year.
double gregorian_year_start_s(std::int64_t year) {
    return static_cast<double>(days_from_civil(static_cast<int>(year), 1, 1)) * kSecondsPerDay;
}

}  // namespace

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
    const std::string text = trim(raw);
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

CfTimeAxis::CfTimeAxis(const std::string& units, const std::string& calendar, const std::string& context) {
    const std::string units_lower = lower(trim(units));
    const std::size_t since = units_lower.find(" since ");
    if (since == std::string::npos) {
        throw InputError(context + ": time units '" + units +
                         "' have no epoch (expected 'UNITS since YYYY-MM-DD ...'); refusing to guess the time axis");
    }
    const std::string unit = trim(units_lower.substr(0, since));
    if (unit == "seconds" || unit == "second" || unit == "secs" || unit == "sec" || unit == "s") {
        seconds_per_unit_ = 1.0;
    } else if (unit == "minutes" || unit == "minute" || unit == "mins" || unit == "min") {
        seconds_per_unit_ = 60.0;
    } else if (unit == "hours" || unit == "hour" || unit == "hrs" || unit == "hr" || unit == "h") {
        seconds_per_unit_ = 3600.0;
    } else if (unit == "days" || unit == "day" || unit == "d") {
        seconds_per_unit_ = kSecondsPerDay;
    } else {
        throw InputError(context + ": time unit '" + unit +
                         "' is not supported (seconds, minutes, hours or days; months and years are ambiguous in CF)");
    }
    if (!parse_civil_time(units.substr(since + 7), epoch_)) {
        throw InputError(context + ": cannot parse the epoch in time units '" + units + "'");
    }

    const std::string cal = lower(trim(calendar));
    if (cal.empty() || cal == "standard" || cal == "gregorian") {
        calendar_ = Calendar::standard;
    } else if (cal == "proleptic_gregorian") {
        calendar_ = Calendar::proleptic_gregorian;
    } else if (cal == "julian") {
        calendar_ = Calendar::julian;
    } else if (cal == "noleap" || cal == "365_day") {
        calendar_ = Calendar::noleap;
    } else if (cal == "all_leap" || cal == "366_day") {
        calendar_ = Calendar::all_leap;
    } else if (cal == "360_day") {
        calendar_ = Calendar::day360;
    } else {
        throw InputError(context + ": calendar '" + calendar + "' is not supported");
    }

    const double time_of_day_s = epoch_.hour * 3600.0 + epoch_.minute * 60.0 + epoch_.second -
                                 epoch_.utc_offset_minutes * 60.0;
    const int year_days = model_year_days(calendar_);
    if (year_days > 0) {
        const int month_days = calendar_ == Calendar::day360 ? 30
                               : (calendar_ == Calendar::all_leap && epoch_.month == 2)
                                   ? 29
                                   : kDaysInMonthNoleap[epoch_.month - 1];
        if (epoch_.day > month_days) throw InputError(context + ": epoch day does not exist in calendar '" + calendar + "'");
        epoch_model_seconds_ = (static_cast<double>(epoch_.year) * year_days +
                                model_day_of_year(calendar_, epoch_.month, epoch_.day)) *
                                   kSecondsPerDay +
                               time_of_day_s;
    } else {
        const bool julian_date = calendar_ == Calendar::julian ||
                                 (calendar_ == Calendar::standard &&
                                  (epoch_.year < 1582 || (epoch_.year == 1582 && (epoch_.month < 10 ||
                                                                                  (epoch_.month == 10 && epoch_.day < 15)))));
        const std::int64_t days = julian_date ? days_from_julian(epoch_.year, epoch_.month, epoch_.day)
                                              : days_from_civil(epoch_.year, epoch_.month, epoch_.day);
        epoch_model_seconds_ = static_cast<double>(days) * kSecondsPerDay + time_of_day_s;
    }
}

double CfTimeAxis::to_utc_seconds(double value) const {
    const double model_s = epoch_model_seconds_ + value * seconds_per_unit_;
    const int year_days = model_year_days(calendar_);
    if (year_days == 0) return model_s;  // real time line already
    const double year_s = year_days * kSecondsPerDay;
    const double year = std::floor(model_s / year_s);
    const double into_year_s = model_s - year * year_s;
    const auto y = static_cast<std::int64_t>(year);
    if (calendar_ == Calendar::noleap) {
        // Same Gregorian month, day and time of day.
        const int doy = static_cast<int>(into_year_s / kSecondsPerDay);
        int month = 0;
        while (month < 11 && kCumulativeDaysNoleap[month + 1] <= doy) ++month;
        const int day = doy - kCumulativeDaysNoleap[month] + 1;
        const double time_of_day_s = into_year_s - doy * kSecondsPerDay;
        return static_cast<double>(days_from_civil(static_cast<int>(y), month + 1, day)) * kSecondsPerDay +
               time_of_day_s;
    }
    const double real_year_s = (gregorian_leap(static_cast<int>(y)) ? 366.0 : 365.0) * kSecondsPerDay;
    return gregorian_year_start_s(y) + into_year_s / year_s * real_year_s;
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

}  // namespace glidepath
