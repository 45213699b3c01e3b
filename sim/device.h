// The haptic device as the simulator sees it, shaped like a Laparoscopic Impulse Engine driver:
// the instrument pivots about a fixed insertion point (the trocar) and the driver reports
// pitch, yaw, insertion depth, roll and the cautery pedal at a fixed rate, and takes a force
// command. A hardware driver implements Device; SimulatedDevice plays gestures.
#pragma once

#include "core/geometry.h"

namespace cautery::sim {

//! \brief One reading of the device.
struct DeviceState {
    double time = 0;       //!< seconds since the session started
    double pitch = 0;      //!< radians, rotation of the shaft about the trocar (toward +v)
    double yaw = 0;        //!< radians, rotation of the shaft about the trocar (toward +u)
    double insertion = 0;  //!< distance from the trocar to the tip, in mesh units
    double roll = 0;       //!< radians, rotation of the instrument about its shaft
    bool pedal = false;    //!< the cautery pedal is pressed

    friend bool operator==(const DeviceState&, const DeviceState&) = default;
};

//! \brief A force-feedback laparoscopic instrument (Laparoscopic Impulse Engine-like).
class Device {
   public:
    virtual ~Device() = default;

    //! \brief The rate at which the device reports, in Hz (the LIE: 1000).
    [[nodiscard]] virtual double rate_hz() const = 0;
    //! \brief The next reading, one sample period after the previous one. Returns false (and
    //! leaves `out` alone) when the session is over (a recording has ended).
    virtual bool read(DeviceState& out) = 0;
    //! \brief The force the device should render at the tip, in the mesh's frame.
    virtual void command_force(const Point3& force) = 0;
};

}  // namespace cautery::sim
