// Gestures: interpolation between samples, the CSV format (exact round trip, and a clear
// "FILE:LINE: problem" for every kind of malformed file), and the built-in gestures' shape.
#include "sim/gesture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "core/tet_mesh.h"
#include "io/parse_error.h"
#include "sim/random.h"
#include "testkit/grid_mesh.h"

namespace cautery::sim {
namespace {

TEST(Gesture, SampleTimesGiveTheSamplesAndInterpolateBetween) {
    Gesture g;
    g.samples = {{0.0, 0.1, 0.2, 1.0, 0.0, false}, {1.0, 0.3, -0.2, 3.0, 1.0, true}};
    EXPECT_EQ(g.at(0.0), g.samples[0]);
    EXPECT_EQ(g.at(1.0), g.samples[1]);
    const DeviceState mid = g.at(0.25);
    EXPECT_DOUBLE_EQ(mid.time, 0.25);
    EXPECT_DOUBLE_EQ(mid.pitch, 0.15);
    EXPECT_DOUBLE_EQ(mid.yaw, 0.1);
    EXPECT_DOUBLE_EQ(mid.insertion, 1.5);
    EXPECT_DOUBLE_EQ(mid.roll, 0.25);
    EXPECT_FALSE(mid.pedal);               // the earlier sample's pedal
    EXPECT_EQ(g.at(5.0).insertion, 3.0);   // after the end: the last sample holds
    EXPECT_EQ(g.at(-1.0).insertion, 1.0);  // before the start: the first
}

TEST(GestureCsv, RoundTripIsExact) {
    const std::uint64_t seed = 20240611;
    SCOPED_TRACE("seed " + std::to_string(seed));
    Random rng(seed);
    std::vector<DeviceState> samples;
    for (int i = 0; i < 500; ++i)
        samples.push_back({i / 1000.0, rng.uniform(-1, 1), rng.uniform(-1, 1) * 1e-7,
                           rng.uniform(0, 10), rng.normal() * 1e5, rng.chance(0.5)});
    const std::string text = to_gesture_csv(samples);
    const Gesture g = parse_gesture_csv(text, "mem.csv");
    ASSERT_EQ(g.samples.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_EQ(g.samples[i], samples[i]) << i;
}

TEST(GestureCsv, AcceptsCommentsBlankLinesSpacesAndCrlf) {
    const Gesture g = parse_gesture_csv(
        "# recorded by hand\r\n time, pitch, yaw, insertion, roll, pedal\r\n\r\n0, 0.5, -0.5, 2, "
        "0, 1\r\n"
        "# pause\n0.5,0,0,1.5,0,0\n",
        "hand.csv");
    ASSERT_EQ(g.samples.size(), 2u);
    EXPECT_EQ(g.samples[0], (DeviceState{0, 0.5, -0.5, 2, 0, true}));
    EXPECT_EQ(g.samples[1], (DeviceState{0.5, 0, 0, 1.5, 0, false}));
}

struct BadCsv {
    std::string text;
    std::size_t line;
    const char* problem;  // a piece of the expected problem text
};

// gtest prints the parameter in test listings and failures: the case, not its bytes (which
// held pointers and changed from run to run).
void PrintTo(const BadCsv& c, std::ostream* os) { *os << "line " << c.line << ": " << c.problem; }

class GestureCsvErrors : public ::testing::TestWithParam<BadCsv> {};

TEST_P(GestureCsvErrors, NameTheFileTheLineAndTheProblem) {
    const BadCsv& c = GetParam();
    try {
        (void)parse_gesture_csv(c.text, "bad.csv");
        FAIL() << "accepted: " << c.text;
    } catch (const ParseError& e) {
        EXPECT_EQ(e.file(), "bad.csv");
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_NE(e.problem().find(c.problem), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("bad.csv:" + std::to_string(c.line) + ": ", 0), 0u)
            << e.what();
    }
}

// The header every valid file starts with.
const std::string kHeader = "time,pitch,yaw,insertion,roll,pedal\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, GestureCsvErrors,
    ::testing::Values(BadCsv{"", 1, "empty"}, BadCsv{"# only a comment\n\n", 1, "empty"},
                      BadCsv{"t,p,y,i,r,pedal\n0,0,0,0,0,0\n", 1, "expected the header"},
                      BadCsv{kHeader, 1, "no samples"},
                      BadCsv{kHeader + "0,0,0,1,0,0\n0.1,0,0,1,0\n", 3, "found 5"},
                      BadCsv{kHeader + "0,0,0,1,0,0,7\n", 2, "found 7"},
                      BadCsv{kHeader + "0,abc,0,1,0,0\n", 2, "pitch: 'abc' is not a number"},
                      BadCsv{kHeader + "0,0,0,1.5x,0,0\n", 2, "insertion"},
                      BadCsv{kHeader + "0,0,,1,0,0\n", 2, "yaw"},
                      BadCsv{kHeader + "0,inf,0,1,0,0\n", 2, "not finite"},
                      BadCsv{kHeader + "0,0,0,1,0,2\n", 2, "pedal must be 0 or 1"},
                      BadCsv{kHeader + "0.2,0,0,1,0,0\n0.1,0,0,1,0,0\n", 3, "does not increase"},
                      BadCsv{kHeader + "0.2,0,0,1,0,0\n0.2,0,0,1,0,0\n", 3, "does not increase"},
                      BadCsv{kHeader + "-1,0,0,1,0,0\n", 2, "time must not be negative"},
                      BadCsv{kHeader + "0,0,0,-1,0,0\n", 2, "insertion must not be negative"}));

TEST(GestureCsv, UnreadableFileIsLineZero) {
    try {
        (void)read_gesture_csv("/nonexistent/dir/g.csv");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 0u);
        EXPECT_EQ(e.file(), "/nonexistent/dir/g.csv");
        EXPECT_NE(e.problem().find("cannot open"), std::string::npos);
    }
}

// A 4x4x2 box of unit cells: the top is z = 2.
Scene box_scene() {
    static const TetMesh mesh = TetMesh::build(testkit::grid_mesh(4, 4, 2));
    return make_scene(mesh, 0.5);
}

TEST(BuiltinGestures, PlungeGoesFromAboveTheTopToBelowTheBottomAlongOneLine) {
    const Scene s = box_scene();
    const Gesture g = make_gesture("plunge", s, 1000, 1000, 1);
    ASSERT_GE(g.samples.size(), 2u);
    const Point3 first = s.trocar.tip(g.samples.front()), last = s.trocar.tip(g.samples.back());
    EXPECT_GT(first.z, 2.0);  // starts above the top (two radii)
    EXPECT_LT(last.z, 0.0);   // ends below the bottom
    EXPECT_NEAR(first.x, 2.0, 1e-9);
    EXPECT_NEAR(last.y, 2.0, 1e-9);
    for (const DeviceState& st : g.samples) EXPECT_TRUE(st.pedal);
    EXPECT_DOUBLE_EQ(g.duration(), 0.999);
}

TEST(BuiltinGestures, SweepStaysHalfARadiusUnderTheTop) {
    const Scene s = box_scene();
    const Gesture g = make_gesture("sweep", s, 2000, 1000, 1);
    double xmin = 1e9, xmax = -1e9;
    for (const DeviceState& st : g.samples) {
        const Point3 p = s.trocar.tip(st);
        EXPECT_NEAR(p.z, 2.0 - 0.25 * std::abs(s.trocar.direction(st.pitch, st.yaw).z), 1e-6);
        xmin = std::min(xmin, p.x);
        xmax = std::max(xmax, p.x);
    }
    EXPECT_LT(xmin, 1.0);
    EXPECT_GT(xmax, 3.0);
}

TEST(BuiltinGestures, SeededGesturesReplayAndDependOnTheSeed) {
    const Scene s = box_scene();
    for (const std::string name : {"strokes", "random"}) {
        const Gesture a = make_gesture(name, s, 3000, 1000, 7);
        const Gesture b = make_gesture(name, s, 3000, 1000, 7);
        const Gesture c = make_gesture(name, s, 3000, 1000, 8);
        EXPECT_EQ(a.samples, b.samples) << name;
        EXPECT_NE(a.samples, c.samples) << name;
        bool up = false, down = false;
        for (const DeviceState& st : a.samples) (st.pedal ? down : up) = true;
        EXPECT_TRUE(up && down) << name << ": the pedal should be both pressed and released";
    }
}

TEST(BuiltinGestures, UnknownNameListsTheKnownOnes) {
    try {
        (void)make_gesture("twirl", box_scene(), 10, 1000, 1);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("sweep, plunge, scrape, strokes, random"),
                  std::string::npos);
    }
}

}  // namespace
}  // namespace cautery::sim
