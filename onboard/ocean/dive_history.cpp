#include "ocean/dive_history.hpp"

namespace glidepath {

void DacHistory::add(const DiveRecord& dive, std::size_t capacity) {
    if (capacity < 1) capacity = 1;
    if (capacity > kMaxHistoryDives) capacity = kMaxHistoryDives;
    while (count > 0 && dives[count - 1].end_utc_s >= dive.end_utc_s) --count;  // a retry replaces
    while (count >= capacity) {
        for (std::size_t k = 1; k < count; ++k) dives[k - 1] = dives[k];
        --count;
    }
    dives[count++] = dive;
}

}  // namespace glidepath
