// A simulated Laparoscopic Impulse Engine: plays a gesture at the device rate through what a
// real driver would add: workspace limits, encoder quantization and (optional, seeded) encoder
// noise. Keeps the force commands it receives so that tests and reports can look at them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>

#include "sim/device.h"
#include "sim/gesture.h"
#include "sim/random.h"

namespace cautery::sim {

//! \brief The range each reading is clamped to.
struct DeviceLimits {
    double pitch = std::numbers::pi / 3;  //!< |pitch| <= this
    double yaw = std::numbers::pi / 3;    //!< |yaw| <= this
    double insertion_min = 0;
    double insertion_max = 1;
};

struct DeviceOptions {
    double rate_hz = 1000;  //!< the LIE reports at 1 kHz
    //! One encoder count of pitch, yaw and roll: a 16-bit encoder per turn.
    double angle_quantum = 2 * std::numbers::pi / 65536;
    //! One encoder count of insertion, in mesh units (0: no quantization).
    double insertion_quantum = 0;
    DeviceLimits limits;
    //! Standard deviation of Gaussian encoder noise, in counts (0: none).
    double noise_counts = 0;
    std::uint64_t seed = 1;  //!< seeds the noise
};

//! \brief Reading k is the gesture at time k / rate_hz, clamped to the limits, with noise added
//! in encoder counts, rounded to whole counts, then clamped again. The session ends after the
//! gesture's last sample. A reading that is already on the encoder grid and within the limits
//! comes back unchanged (without noise), so a recorded session replays exactly.
class SimulatedDevice : public Device {
   public:
    SimulatedDevice(Gesture gesture, const DeviceOptions& options);

    [[nodiscard]] double rate_hz() const override { return options_.rate_hz; }
    bool read(DeviceState& out) override;
    void command_force(const Point3& force) override;

    //! \brief The number of readings the session has in all.
    [[nodiscard]] std::size_t session_length() const { return length_; }
    [[nodiscard]] std::size_t readings() const { return next_; }
    [[nodiscard]] const Point3& last_force() const { return last_force_; }
    [[nodiscard]] double max_force() const { return max_force_; }
    [[nodiscard]] const Gesture& gesture() const { return gesture_; }

   private:
    double quantize(double x, double quantum);

    Gesture gesture_;
    DeviceOptions options_;
    Random rng_;
    std::size_t length_ = 0;
    std::size_t next_ = 0;
    Point3 last_force_;
    double max_force_ = 0;
};

}  // namespace cautery::sim
