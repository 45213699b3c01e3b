// Gestures: what the surgeon's hand does, as timed device states. Built-in gestures (sweep,
// plunge, scrape, repeated small strokes, random from a seed) are aimed at a scene; a CSV file
// of timed states replays a recorded session, and a run's readings can be written as such a
// file so that it replays exactly.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/device.h"
#include "sim/scene.h"

namespace cautery::sim {

//! \brief Timed device states. Between two samples the angles, insertion and roll are
//! interpolated linearly and the pedal is the earlier sample's; outside the samples the first
//! or the last one holds.
struct Gesture {
    std::string name;
    std::vector<DeviceState> samples;  //!< times strictly increasing; at least one sample

    [[nodiscard]] double duration() const { return samples.empty() ? 0 : samples.back().time; }
    //! \brief The state at time t (a sample's time gives exactly that sample).
    [[nodiscard]] DeviceState at(double t) const;
};

//! \brief The built-in gestures: sweep, plunge, scrape, strokes, random.
[[nodiscard]] const std::vector<std::string>& gesture_names();
[[nodiscard]] bool is_builtin_gesture(const std::string& name);

//! \brief A built-in gesture over `steps` readings at `rate_hz`, aimed at `scene`:
//!  - sweep: one straight pass across the surface through the work centre, half a radius deep;
//!  - plunge: straight down through the work centre, from above the surface to beyond the far
//!    side of the organ (it pierces it);
//!  - scrape: a zigzag over a square patch around the work centre, a third of a radius deep;
//!  - strokes: the paper's repeated small incisions: short strokes (3 to 6 radii, 150 ms,
//!    pedal down, within 30 degrees of the line, seeded) around points along an incision line, the
//!    pedal up and the tip lifted between strokes; each pass along the line goes 0.4 radii deeper,
//!    and after 3 to 8 passes (enough to pierce an organ a few radii thick) a new line is started
//!    beside the others, so the groove widens; after 8 lines a side it starts again, deeper. The
//!    line is half the organ's width long, 24 radii at most;
//!  - random: seeded segments of random aim, depth (-1 to 3 radii) and pedal.
//! Depths are measured along the shaft from where it enters the surface of the scene.
//! \throws std::invalid_argument for an unknown name.
[[nodiscard]] Gesture make_gesture(const std::string& name, const Scene& scene, std::size_t steps,
                                   double rate_hz, std::uint64_t seed);

//! The header line of a gesture CSV file.
inline constexpr std::string_view kGestureCsvHeader = "time,pitch,yaw,insertion,roll,pedal";

//! \brief Parses a gesture CSV: the header line, then one line per sample: time (s), pitch,
//! yaw (rad), insertion (mesh units), roll (rad), pedal (0 or 1). Blank lines and lines starting
//! with '#' are skipped; CRLF is accepted. Times must increase strictly; values must be finite.
//! \throws cautery::ParseError "NAME:LINE: problem".
[[nodiscard]] Gesture parse_gesture_csv(std::string_view text, const std::string& name);
//! \brief Reads and parses a gesture CSV file. \throws cautery::ParseError (line 0 when the
//! file cannot be read).
[[nodiscard]] Gesture read_gesture_csv(const std::string& path);
//! \brief The samples as gesture CSV text, every double written so it reads back exactly.
[[nodiscard]] std::string to_gesture_csv(std::span<const DeviceState> samples);
//! \brief Writes to_gesture_csv(samples) to `path`. \throws std::runtime_error on failure.
void write_gesture_csv(const std::string& path, std::span<const DeviceState> samples);

}  // namespace cautery::sim
