// The gain scheduler's guard in accelerated plans and interpreted runs (standard headers only:
// this text is compiled into the plans).
#pragma once

namespace sbaero {

// Whether GainScheduler's output may change at this major step: from next_tick on (which its
// output() keeps), or when a pass runs again at a tick before the last call's.
inline bool scheduleDue(long tick, long& next_tick, long& last_tick) { return tick >= next_tick || tick < last_tick; }

}  // namespace sbaero
