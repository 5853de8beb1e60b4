// ISO 8601 text to and from UTC seconds since 1970, and the civil
// (proleptic Gregorian) calendar arithmetic under it.
#pragma once

#include <cstdint>
#include <string>

namespace glidepath {

struct CivilTime {
    int year = 1970, month = 1, day = 1;
    int hour = 0, minute = 0;
    double second = 0.0;
    int utc_offset_minutes = 0;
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

// The time a file records as the time of its making: SOURCE_DATE_EPOCH
// (seconds since 1970, the reproducible-builds convention) when it is set to
// a whole number, else the clock. Pinned, two runs write the same bytes.
std::int64_t file_creation_utc_s();

// A duration as "dd:hh:mm:ss" (days, then hours, minutes, seconds).
std::string format_duration(double seconds);

}  // namespace glidepath
