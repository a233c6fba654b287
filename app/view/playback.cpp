#include "view/playback.hpp"

#include <algorithm>

namespace rfem::view {

void Playback::advanceSimulated(double dt, double front, double end, bool complete) {
    if (!playing) return;
    double next = time + dt;
    if (complete && next > front) {
        // the run is over: wrap around or stop at its last sample
        if (loop && front > 0.0) next = next > front + 1e-12 ? 0.0 : front;
        else {
            next = front;
            playing = false;
        }
    }
    time = std::clamp(next, 0.0, std::min(front, end));  // never ahead of the computed front
}

void Playback::advance(double wallSeconds, double front, double end, bool complete) {
    advanceSimulated(speed * wallSeconds, front, end, complete);
}

void Playback::step(int count, double outputInterval, double front) {
    playing = false;
    time = std::clamp(time + count * outputInterval, 0.0, front);
}

void Playback::scrub(double t, double front) { time = std::clamp(t, 0.0, front); }

std::size_t sampleIndexAt(const std::vector<SharedSample>& samples, double t) {
    const auto after = std::upper_bound(samples.begin(), samples.end(), t + 1e-9,
                                        [](double value, const SharedSample& s) { return value < s->t; });
    return after == samples.begin() ? 0 : static_cast<std::size_t>(after - samples.begin() - 1);
}

}  // namespace rfem::view
