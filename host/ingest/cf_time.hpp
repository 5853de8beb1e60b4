// CF time coordinates ("UNITS since EPOCH" with a calendar) to UTC seconds,
// and ISO 8601 text to and from UTC seconds.
//
// Model calendars map onto real time as follows: standard/gregorian (Julian
// before 1582-10-15), proleptic_gregorian and julian are real time lines;
// noleap/365_day dates are taken as the same Gregorian date and time of day;
// 360_day and all_leap/366_day dates are mapped by their fraction of the model
// year onto the same Gregorian year (monotonic, no date collides).
#pragma once

#include <cstdint>
#include <string>

namespace glidepath {

enum class Calendar { standard, proleptic_gregorian, julian, noleap, all_leap, day360 };

struct CivilTime {
    int year = 1970, month = 1, day = 1;
    int hour = 0, minute = 0;
    double second = 0.0;
    int utc_offset_minutes = 0;
};

class CfTimeAxis {
public:
    // Parses `units` and `calendar` (empty means standard) of the time
    // variable named in `context` (for messages). Throws InputError.
    CfTimeAxis(const std::string& units, const std::string& calendar, const std::string& context);
    // Converts one coordinate value to UTC seconds since 1970-01-01.
    double to_utc_seconds(double value) const;
    Calendar calendar() const { return calendar_; }
    double seconds_per_unit() const { return seconds_per_unit_; }

private:
    Calendar calendar_;
    double seconds_per_unit_;
    CivilTime epoch_;
    double epoch_model_seconds_;  // epoch in the calendar's own day count
};

// Days from 1970-01-01 to a proleptic Gregorian date.
std::int64_t days_from_civil(int year, int month, int day);
// Parses "YYYY-MM-DD[THH:MM[:SS[.fff]]][Z|+hh:mm]" (also a space for T).
// Returns false on malformed text.
bool parse_civil_time(const std::string& text, CivilTime& time);
// Parses ISO 8601 UTC text to seconds since 1970; throws InputError naming `field`.
std::int64_t parse_iso8601_utc(const std::string& text, const std::string& field);
// Formats seconds since 1970 as "YYYY-MM-DDTHH:MM:SSZ".
std::string format_iso8601_utc(std::int64_t utc_s);

}  // namespace glidepath
