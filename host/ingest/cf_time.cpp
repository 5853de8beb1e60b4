#include "ingest/cf_time.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "glidepath/units.hpp"
#include "ingest/cf_units.hpp"

namespace glidepath {

namespace {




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



CfTimeAxis::CfTimeAxis(const std::string& units, const std::string& calendar, const std::string& context) {
    const std::string units_lower = to_lower(trim_blanks(units));
    const std::size_t since = units_lower.find(" since ");
    if (since == std::string::npos) {
        throw InputError(context + ": time units '" + units +
                         "' have no epoch (expected 'UNITS since YYYY-MM-DD ...'); refusing to guess the time axis");
    }
    const std::string unit = trim_blanks(units_lower.substr(0, since));
    // Months and years are refused before UDUNITS-2 sees them: it would take
    // them as fractions of a mean year, which CF calls ambiguous.
    for (const char* ambiguous : {"month", "months", "year", "years", "yr", "yrs", "common_year", "common_years", "a"}) {
        if (unit == ambiguous) {
            throw InputError(context + ": time unit '" + unit +
                             "' is not supported (months and years are ambiguous in CF; seconds to days, in any spelling)");
        }
    }
    std::string problem;
    const std::optional<UnitConversion> per_unit = unit_conversion(trim_blanks(units).substr(0, since), "s", problem);
    if (!per_unit || per_unit->offset != 0.0 || !(per_unit->factor > 0.0)) {
        throw InputError(context + ": time unit '" + unit + "' is not a time (" + problem + ")");
    }
    seconds_per_unit_ = per_unit->factor;
    const bool epoch_parsed = parse_civil_time(trim_blanks(units).substr(since + 7), epoch_);

    const std::string cal = to_lower(trim_blanks(calendar));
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
    // On the standard calendar the epoch is UDUNITS-2's reading of the whole
    // "UNITS since DATE" (its calendar is CF's standard one, and it takes
    // more date forms); other calendars' dates are read here.
    if (calendar_ == Calendar::standard) {
        std::string time_problem;
        if (const std::optional<UdunitsTimeAxis> axis = udunits_time_axis(trim_blanks(units), time_problem)) {
            epoch_model_seconds_ = axis->epoch_utc_s;
            return;
        }
        if (!epoch_parsed) {
            throw InputError(context + ": cannot parse the epoch in time units '" + units + "' (" + time_problem + ")");
        }
    } else if (!epoch_parsed) {
        throw InputError(context + ": cannot parse the epoch in time units '" + units + "'");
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



}  // namespace glidepath
