#include "sim/simulated_device.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cautery::sim {

SimulatedDevice::SimulatedDevice(Gesture gesture, const DeviceOptions& options)
    : gesture_(std::move(gesture)), options_(options), rng_(options.seed) {
    if (!(options_.rate_hz > 0)) throw std::invalid_argument("the device rate must be positive");
    if (gesture_.samples.empty()) throw std::invalid_argument("the gesture has no sample");
    // Readings at k / rate for every k with k / rate <= the last sample's time.
    length_ =
        static_cast<std::size_t>(std::floor(gesture_.duration() * options_.rate_hz + 1e-6)) + 1;
}

double SimulatedDevice::quantize(double x, double quantum) {
    if (!(quantum > 0)) return x;
    double counts = x / quantum;
    if (options_.noise_counts > 0) counts += options_.noise_counts * rng_.normal();
    return std::round(counts) * quantum;
}

bool SimulatedDevice::read(DeviceState& out) {
    if (next_ >= length_) return false;
    const double t = static_cast<double>(next_) / options_.rate_hz;
    DeviceState s = gesture_.at(t);
    const DeviceLimits& l = options_.limits;
    auto limit = [](double x, double lo, double hi) { return std::clamp(x, lo, hi); };
    s.pitch = limit(quantize(limit(s.pitch, -l.pitch, l.pitch), options_.angle_quantum), -l.pitch,
                    l.pitch);
    s.yaw = limit(quantize(limit(s.yaw, -l.yaw, l.yaw), options_.angle_quantum), -l.yaw, l.yaw);
    s.insertion = limit(
        quantize(limit(s.insertion, l.insertion_min, l.insertion_max), options_.insertion_quantum),
        l.insertion_min, l.insertion_max);
    s.roll = quantize(s.roll, options_.angle_quantum);
    s.time = t;
    out = s;
    ++next_;
    return true;
}

void SimulatedDevice::command_force(const Point3& force) {
    last_force_ = force;
    max_force_ = std::max(max_force_, std::sqrt(dot(force, force)));
}

}  // namespace cautery::sim
