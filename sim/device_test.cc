// Trocar kinematics and the simulated device: the tip and the pose are inverse to each other;
// readings are on the encoder grid and inside the workspace; noise is seeded; and readings fed
// back as a gesture come back unchanged (what exact replay rests on).
#include "sim/simulated_device.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/random.h"
#include "sim/trocar.h"

namespace cautery::sim {
namespace {

TEST(Trocar, PoseForIsTheInverseOfTip) {
    const std::uint64_t seed = 99;
    SCOPED_TRACE("seed " + std::to_string(seed));
    Random rng(seed);
    Trocar t;
    t.origin = {0.5, -1.0, 4.0};
    for (int i = 0; i < 1000; ++i) {
        const Point3 p{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-3, 2)};
        const DeviceState s = t.pose_for(p);
        const Point3 q = t.tip(s);
        EXPECT_NEAR(q.x, p.x, 1e-12);
        EXPECT_NEAR(q.y, p.y, 1e-12);
        EXPECT_NEAR(q.z, p.z, 1e-12);
        const Point3 d = t.direction(s.pitch, s.yaw);
        EXPECT_NEAR(dot(d, d), 1.0, 1e-12);
    }
    // At rest the shaft points along w; yaw turns it toward u, pitch toward v.
    EXPECT_NEAR(t.direction(0, 0).z, -1.0, 1e-15);
    EXPECT_GT(t.direction(0, 0.1).x, 0);
    EXPECT_GT(t.direction(0.1, 0).y, 0);
}

Gesture ramp() {
    Gesture g;
    g.name = "ramp";
    g.samples = {{0.0, -2.0, -0.3, -1.0, 0.0, true}, {0.999, 2.0, 0.3, 5.0, 3.0, false}};
    return g;
}

DeviceOptions options() {
    DeviceOptions o;
    o.angle_quantum = 1e-3;
    o.insertion_quantum = 1e-2;
    o.limits.pitch = 1.0;
    o.limits.yaw = 1.0;
    o.limits.insertion_max = 4.0;
    return o;
}

TEST(SimulatedDevice, ReadingsAreOnTheGridInsideTheLimitsAtTheRate) {
    SimulatedDevice dev(ramp(), options());
    EXPECT_EQ(dev.session_length(), 1000u);
    DeviceState s;
    std::size_t n = 0;
    while (dev.read(s)) {
        EXPECT_DOUBLE_EQ(s.time, static_cast<double>(n) / 1000.0);
        EXPECT_LE(std::abs(s.pitch), 1.0);
        EXPECT_LE(std::abs(s.yaw), 1.0);
        EXPECT_GE(s.insertion, 0.0);
        EXPECT_LE(s.insertion, 4.0);
        EXPECT_NEAR(s.pitch / 1e-3, std::round(s.pitch / 1e-3), 1e-6);
        EXPECT_NEAR(s.insertion / 1e-2, std::round(s.insertion / 1e-2), 1e-6);
        ++n;
    }
    EXPECT_EQ(n, 1000u);
    EXPECT_FALSE(dev.read(s));  // the session is over
}

std::vector<DeviceState> all_readings(SimulatedDevice& dev) {
    std::vector<DeviceState> out;
    DeviceState s;
    while (dev.read(s)) out.push_back(s);
    return out;
}

TEST(SimulatedDevice, NoiseIsSeeded) {
    DeviceOptions o = options();
    o.noise_counts = 3;
    o.seed = 5;
    SimulatedDevice a(ramp(), o), b(ramp(), o);
    o.seed = 6;
    SimulatedDevice c(ramp(), o);
    SimulatedDevice quiet(ramp(), options());
    const auto ra = all_readings(a), rb = all_readings(b), rc = all_readings(c),
               rq = all_readings(quiet);
    EXPECT_EQ(ra, rb);
    EXPECT_NE(ra, rc);
    EXPECT_NE(ra, rq);
}

TEST(SimulatedDevice, ReadingsPlayedBackComeBackUnchanged) {
    DeviceOptions o = options();
    o.noise_counts = 2;
    SimulatedDevice first(ramp(), o);
    Gesture recorded;
    recorded.samples = all_readings(first);
    SimulatedDevice again(recorded, options());  // replay: same grid and limits, no noise
    EXPECT_EQ(all_readings(again), recorded.samples);
}

TEST(SimulatedDevice, KeepsTheForceCommands) {
    SimulatedDevice dev(ramp(), options());
    dev.command_force({0, 0, 3});
    dev.command_force({0, 4, 0});
    EXPECT_EQ(dev.last_force(), (Point3{0, 4, 0}));
    EXPECT_DOUBLE_EQ(dev.max_force(), 4.0);
}

}  // namespace
}  // namespace cautery::sim
