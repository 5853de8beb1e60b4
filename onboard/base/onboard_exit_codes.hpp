// The exit codes of glidepath-onboard (README, "glidepath-onboard"): the
// replan's and the forecast update's. One table for both modes.
#pragma once

namespace glidepath {

enum OnboardExitCode {
    kOk = 0,
    kUsage = 2,
    kBadTile = 10,
    kBadPlan = 11,
    kBadState = 12,
    kNoTarget = 13,
    kCannotWrite = 14,
    kBadRequest = 15,
    kInternal = 16,
    kBadUpdate = 20,
    kWrongBase = 21,
    kBadResult = 22,
    kHelp = -1,  // --help printed: exit 0
};

}  // namespace glidepath
