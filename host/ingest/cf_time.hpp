// CF time coordinates ("UNITS since EPOCH" with a calendar) to UTC seconds.
//
// Model calendars map onto real time as follows: standard/gregorian (Julian
// before 1582-10-15), proleptic_gregorian and julian are real time lines;
// noleap/365_day dates are taken as the same Gregorian date and time of day;
// 360_day and all_leap/366_day dates are mapped by their fraction of the model
// year onto the same Gregorian year (monotonic, no date collides).
#pragma once

#include <cstdint>
#include <string>

#include "common/utc_time.hpp"

namespace glidepath {

enum class Calendar { standard, proleptic_gregorian, julian, noleap, all_leap, day360 };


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

}  // namespace glidepath
