#include <doctest/doctest.h>

#include "ingest/cf_time.hpp"
#include "common/input_error.hpp"

using namespace glidepath;

namespace {
double utc(const std::string& iso) { return static_cast<double>(parse_iso8601_utc(iso, "test")); }
}  // namespace

TEST_CASE("CF time units with the real-time calendars") {
    CHECK(CfTimeAxis("days since 2024-01-01 00:00:00", "proleptic_gregorian", "t").to_utc_seconds(0) == utc("2024-01-01T00:00:00Z"));
    CHECK(CfTimeAxis("hours since 1950-01-01", "gregorian", "t").to_utc_seconds(639912) == utc("2023-01-01T00:00:00Z"));
    CHECK(CfTimeAxis("seconds since 2016-01-01 00:00:00", "", "t").to_utc_seconds(86400.5) == utc("2016-01-02T00:00:00Z") + 0.5);
    CHECK(CfTimeAxis("days since 2000-12-31 00:00:00", "standard", "t").to_utc_seconds(8702.125) == utc("2024-10-28T03:00:00Z"));
    CHECK(CfTimeAxis("minutes since 2024-01-01T00:00:00Z", "standard", "t").to_utc_seconds(90) == utc("2024-01-01T01:30:00Z"));
    CHECK(CfTimeAxis("hours since 2024-01-01 00:00:00 +01:00", "standard", "t").to_utc_seconds(0) == utc("2023-12-31T23:00:00Z"));
}

TEST_CASE("the standard calendar is Julian before 1582-10-15, the proleptic one is not") {
    // 1582-10-04 (Julian) is followed by 1582-10-15 (Gregorian).
    CHECK(CfTimeAxis("days since 1582-10-04", "standard", "t").to_utc_seconds(1) ==
          CfTimeAxis("days since 1582-10-15", "proleptic_gregorian", "t").to_utc_seconds(0));
    CHECK(CfTimeAxis("days since 1582-10-04", "proleptic_gregorian", "t").to_utc_seconds(11) ==
          CfTimeAxis("days since 1582-10-15", "proleptic_gregorian", "t").to_utc_seconds(0));
}

TEST_CASE("noleap dates keep their month and day") {
    const CfTimeAxis axis("days since 1900-01-01", "NOLEAP", "t");
    CHECK(axis.calendar() == Calendar::noleap);
    CHECK(axis.to_utc_seconds(59) == utc("1900-03-01T00:00:00Z"));
    CHECK(axis.to_utc_seconds(365) == utc("1901-01-01T00:00:00Z"));
    // 1904 is a Gregorian leap year; noleap has no Feb 29, so day 4*365+59 is March 1.
    CHECK(axis.to_utc_seconds(4 * 365 + 59) == utc("1904-03-01T00:00:00Z"));
    CHECK(axis.to_utc_seconds(18250.5) == utc("1950-01-01T12:00:00Z"));  // ACCESS-OM2's first step
    CHECK(CfTimeAxis("days since 1900-01-01", "365_day", "t").to_utc_seconds(10) == axis.to_utc_seconds(10));
}

TEST_CASE("360_day and all_leap dates map monotonically into their year") {
    const CfTimeAxis axis("days since 2000-01-01", "360_day", "t");
    double previous = -1e300;
    for (double day = 0; day < 720; day += 0.5) {
        const double t = axis.to_utc_seconds(day);
        CHECK(t > previous);
        previous = t;
    }
    CHECK(axis.to_utc_seconds(360) == utc("2001-01-01T00:00:00Z"));
    CHECK(axis.to_utc_seconds(180) == doctest::Approx(utc("2000-01-01T00:00:00Z") + 183 * 86400.0));
    CHECK(CfTimeAxis("days since 2001-01-01", "all_leap", "t").to_utc_seconds(366) == utc("2002-01-01T00:00:00Z"));
}

TEST_CASE("time units without an epoch, ambiguous units or unknown calendars are refused") {
    CHECK_THROWS_WITH_AS(CfTimeAxis("hours", "standard", "f.nc: time"), doctest::Contains("no epoch"), InputError);
    CHECK_THROWS_WITH_AS(CfTimeAxis("months since 2000-01-01", "standard", "f.nc: time"), doctest::Contains("ambiguous"), InputError);
    CHECK_THROWS_WITH_AS(CfTimeAxis("days since 2000-01-01", "lunar", "f.nc: time"), doctest::Contains("lunar"), InputError);
    CHECK_THROWS_WITH_AS(CfTimeAxis("days since yesterday", "standard", "f.nc: time"), doctest::Contains("epoch"), InputError);
    CHECK_THROWS_AS(CfTimeAxis("days since 2001-02-30", "noleap", "t"), InputError);
}

TEST_CASE("ISO 8601 text round-trips") {
    CHECK(format_iso8601_utc(parse_iso8601_utc("2024-01-01T00:00:00Z", "x")) == "2024-01-01T00:00:00Z");
    CHECK(format_iso8601_utc(0) == "1970-01-01T00:00:00Z");
    CHECK(format_iso8601_utc(-1) == "1969-12-31T23:59:59Z");
    CHECK(format_iso8601_utc(parse_iso8601_utc("2024-02-29T23:59:59+00:00", "x")) == "2024-02-29T23:59:59Z");
    CHECK(parse_iso8601_utc("2024-01-01", "x") == 1704067200);
    CHECK_THROWS_WITH_AS(parse_iso8601_utc("tomorrow", "--depart"), doctest::Contains("--depart"), InputError);
}

TEST_CASE("UTC offsets: every written form is read, anything else is refused, never thrown past InputError") {
    const std::int64_t midnight = parse_iso8601_utc("2024-01-01T00:00:00Z", "t");
    CHECK(parse_iso8601_utc("2024-01-01T00:00:00+0130", "t") == midnight - 5400);
    CHECK(parse_iso8601_utc("2024-01-01T00:00:00-01:30", "t") == midnight + 5400);
    CHECK(parse_iso8601_utc("2024-01-01T00:00:00+1:30", "t") == midnight - 5400);
    CHECK(parse_iso8601_utc("2024-01-01T00:00:00+02", "t") == midnight - 7200);
    CHECK(CfTimeAxis("hours since 2024-01-01 00:00:00 +0:00", "standard", "t").to_utc_seconds(0) == midnight);
    // Found by fuzzing (tests/fuzz/regressions/mission_file): a four-character
    // offset that is not digits made std::stoi throw std::invalid_argument.
    for (const char* bad : {"2024-01-01T00:00:00+0a00", "2024-01-01T00:00:00+12345", "2024-01-01T00:00:00+25:00",
                            "2024-01-01T00:00:00+1:3", "2024-01-01T00:00:00+", "99999-01-01T00:00:00Z"}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(parse_iso8601_utc(bad, "mission.depart"), InputError);
    }
}

TEST_CASE("time units and epochs through UDUNITS-2: spellings the old lists lacked") {
    // Units UDUNITS-2 knows that the hand-written list did not.
    CHECK(CfTimeAxis("fortnights since 2024-01-01", "standard", "t").seconds_per_unit() == doctest::Approx(14 * 86400.0));
    CHECK(CfTimeAxis("ms since 2024-01-01", "standard", "t").to_utc_seconds(1500) == doctest::Approx(utc("2024-01-01T00:00:01Z") + 0.5));
    CHECK(CfTimeAxis("hr since 2024-01-01", "standard", "t").to_utc_seconds(2) == utc("2024-01-01T02:00:00Z"));
    CHECK(CfTimeAxis("weeks since 2024-01-01", "standard", "t").to_utc_seconds(1) == utc("2024-01-08T00:00:00Z"));
    // Date forms only UDUNITS-2 reads: unpadded fields with a time without
    // seconds, and the ISO 8601 basic form.
    CHECK(CfTimeAxis("days since 2024-1-1 6:00", "standard", "t").to_utc_seconds(1) == utc("2024-01-02T06:00:00Z"));
    CHECK(CfTimeAxis("hours since 20240101T000000Z", "standard", "t").to_utc_seconds(1) == utc("2024-01-01T01:00:00Z"));
    // Other calendars keep their own reading of the epoch.
    CHECK(CfTimeAxis("days since 2024-01-01", "noleap", "t").to_utc_seconds(59) == utc("2024-03-01T00:00:00Z"));
    CHECK_THROWS_WITH_AS(CfTimeAxis("parsecs since 2024-01-01", "standard", "f.nc: time"), doctest::Contains("not a time"), InputError);
    CHECK_THROWS_WITH_AS(CfTimeAxis("years since 2024-01-01", "standard", "f.nc: time"), doctest::Contains("ambiguous"), InputError);
}
