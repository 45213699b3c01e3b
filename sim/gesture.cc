#include "sim/gesture.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "io/parse_error.h"
#include "sim/random.h"

namespace cautery::sim {

DeviceState Gesture::at(double t) const {
    if (samples.empty()) return DeviceState{t, 0, 0, 0, 0, false};
    // The last sample at or before t.
    auto it = std::upper_bound(samples.begin(), samples.end(), t,
                               [](double x, const DeviceState& s) { return x < s.time; });
    if (it == samples.begin()) {
        DeviceState s = samples.front();
        s.time = t;
        return s;
    }
    const DeviceState& a = *(it - 1);
    if (a.time == t || it == samples.end()) {
        DeviceState s = a;
        s.time = t;
        return s;
    }
    const DeviceState& b = *it;
    const double f = (t - a.time) / (b.time - a.time);
    auto lerp = [f](double x, double y) { return x + f * (y - x); };
    return DeviceState{t,
                       lerp(a.pitch, b.pitch),
                       lerp(a.yaw, b.yaw),
                       lerp(a.insertion, b.insertion),
                       lerp(a.roll, b.roll),
                       a.pedal};
}

const std::vector<std::string>& gesture_names() {
    static const std::vector<std::string> names{"sweep", "plunge", "scrape", "strokes", "random"};
    return names;
}

bool is_builtin_gesture(const std::string& name) {
    const auto& n = gesture_names();
    return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {

//! Built-in gestures are sampled every 10 ms; the device interpolates in between.
constexpr double kKeyframeSeconds = 0.010;

//! Where the hand wants the tip: above (x, y), `depth` below where the shaft enters the surface.
struct Aim {
    double x = 0, y = 0;
    double depth = 0;
    bool pedal = false;
};

//! Distance along `dir` from the trocar to where it enters the tissue; when the ray misses the
//! organ, to the plane of the box's top (the tip then moves in free space).
double entry_distance(const Scene& s, const Point3& dir) {
    if (auto hits = s.ray_hits(dir)) return (*hits)[0];
    return dir.z < 0 ? (s.hi.z - s.trocar.origin.z) / dir.z : 0.0;
}

DeviceState state_for(const Scene& s, const Aim& a, double t) {
    const Point3 dir = s.aim(a.x, a.y);
    DeviceState st = s.trocar.pose_for(s.trocar.origin + dir);
    st.time = t;
    st.insertion = std::max(0.0, entry_distance(s, dir) + a.depth);
    st.pedal = a.pedal;
    return st;
}

//! Keyframes every kKeyframeSeconds from 0 to the time of the last reading, from aim(t).
Gesture sample(const std::string& name, std::size_t steps, double rate_hz,
               const std::function<DeviceState(double)>& state_at) {
    Gesture g;
    g.name = name;
    const double end = static_cast<double>(steps > 0 ? steps - 1 : 0) / rate_hz;
    const auto n = static_cast<std::size_t>(std::ceil(end / kKeyframeSeconds - 1e-9));
    for (std::size_t j = 0; j <= n; ++j) {
        const double t = j == n ? end : static_cast<double>(j) * kKeyframeSeconds;
        if (!g.samples.empty() && t <= g.samples.back().time) continue;
        g.samples.push_back(state_at(t));
    }
    if (g.samples.empty()) g.samples.push_back(state_at(0));
    return g;
}

double lateral_size(const Scene& s) { return std::min(s.hi.x - s.lo.x, s.hi.y - s.lo.y); }

Gesture sweep(const Scene& s, std::size_t steps, double rate_hz) {
    const double half = 0.3 * (s.hi.x - s.lo.x);
    const double end = std::max(1e-9, static_cast<double>(steps) / rate_hz);
    return sample("sweep", steps, rate_hz, [&](double t) {
        const double f = std::clamp(t / end, 0.0, 1.0);
        return state_for(
            s, {s.work_centre.x - half + 2 * half * f, s.work_centre.y, 0.5 * s.radius, true}, t);
    });
}

Gesture plunge(const Scene& s, std::size_t steps, double rate_hz) {
    const Point3 dir = s.aim(s.work_centre.x, s.work_centre.y);
    const auto hits = s.ray_hits(dir);
    const double entry = hits ? (*hits)[0] : entry_distance(s, dir);
    const double exit = hits ? (*hits)[1] : entry + (s.hi.z - s.lo.z);
    const double from = std::max(0.0, entry - 2 * s.radius), to = exit + 2 * s.radius;
    const double end = std::max(1e-9, static_cast<double>(steps) / rate_hz);
    DeviceState base = s.trocar.pose_for(s.trocar.origin + dir);
    return sample("plunge", steps, rate_hz, [&](double t) {
        DeviceState st = base;
        st.time = t;
        st.insertion = from + (to - from) * std::clamp(t / end, 0.0, 1.0);
        st.pedal = true;
        return st;
    });
}

Gesture scrape(const Scene& s, std::size_t steps, double rate_hz) {
    const double side = std::max(2 * s.radius, 0.4 * lateral_size(s));
    const int rows = std::max(2, static_cast<int>(std::round(side / s.radius)));
    const double end = std::max(1e-9, static_cast<double>(steps) / rate_hz);
    const double x0 = s.work_centre.x - side / 2, y0 = s.work_centre.y - side / 2;
    return sample("scrape", steps, rate_hz, [&](double t) {
        // Zigzag: row r goes left to right when r is even; the whole patch once over the run.
        const double f = std::clamp(t / end, 0.0, 1.0) * rows;
        const int r = std::min(rows - 1, static_cast<int>(f));
        const double along = f - r;
        const double x = x0 + side * (r % 2 == 0 ? along : 1 - along);
        const double y = y0 + side * (rows == 1 ? 0.5 : static_cast<double>(r) / (rows - 1));
        return state_for(s, {x, y, s.radius / 3, true}, t);
    });
}

//! The paper's "repeated small incisions": see make_gesture(). Strokes are grouped in passes
//! along an incision line, each pass deeper; after kPasses passes the next line, beside the
//! previous ones (alternately on either side of the first), so the groove widens.
class Strokes {
   public:
    static constexpr double kStroke = 0.150, kGap = 0.050;

    Strokes(const Scene& s, std::uint64_t seed) : s_(s), seed_(seed) {
        length_ = std::min(0.5 * lateral_size(s), 24 * s.radius);
        per_pass_ = std::max(1, static_cast<int>(std::round(length_ / (2 * s.radius))));
        // Enough passes to reach through an organ about as thick as the ball is wide (a thin
        // sheet is pierced), at most eight.
        const Point3 dir = s.aim(s.work_centre.x, s.work_centre.y);
        const auto hits = s.ray_hits(dir);
        const double thickness = hits ? (*hits)[1] - (*hits)[0] : 8 * s.radius;
        passes_ =
            std::clamp(static_cast<int>(std::ceil(thickness / (kDepthStep * s.radius))), 3, 8);
    }

    DeviceState at(double t) const {
        const double period = kStroke + kGap;
        const auto k = static_cast<std::uint64_t>(std::floor(t / period));
        const double local = t - static_cast<double>(k) * period;
        const Stroke a = stroke(k);
        if (local <= kStroke) {
            const double f = local / kStroke;
            return state_for(
                s_, {a.x0 + f * (a.x1 - a.x0), a.y0 + f * (a.y1 - a.y0), a.depth, true}, t);
        }
        // Pedal up: lift the tip and move it to the next stroke's start.
        const Stroke b = stroke(k + 1);
        const double f = (local - kStroke) / kGap;
        const double lift = -2 * s_.radius;
        const double depth =
            f < 0.5 ? a.depth + (lift - a.depth) * 2 * f : lift + (b.depth - lift) * (2 * f - 1);
        return state_for(s_, {a.x1 + f * (b.x0 - a.x1), a.y1 + f * (b.y0 - a.y1), depth, false}, t);
    }

   private:
    static constexpr double kDepthStep = 0.4;  //!< radii deeper at each pass

    struct Stroke {
        double x0, y0, x1, y1, depth;
    };

    Stroke stroke(std::uint64_t k) const {
        // Each stroke draws from its own stream, so any stroke can be computed on its own.
        Random rng(seed_ ^ (0x5851f42d4c957f2dULL * (k + 1)));
        const auto per_line =
            static_cast<std::uint64_t>(per_pass_) * static_cast<std::uint64_t>(passes_);
        const std::uint64_t line = k / per_line;
        const auto pass = static_cast<int>((k % per_line) / static_cast<std::uint64_t>(per_pass_));
        int idx = static_cast<int>(k % static_cast<std::uint64_t>(per_pass_));
        if (pass % 2 == 1) idx = per_pass_ - 1 - idx;  // back and forth along the line
        // Lines 0, +1, -1, +2, -2, ... times 2.5 radii beside the first; after 8 a side, the
        // same lines again, one set of passes deeper.
        const auto cycle = static_cast<int>(line / 17);
        const auto side = static_cast<double>((line % 17 + 1) / 2) * (line % 2 == 1 ? 1.0 : -1.0);
        const double cx = s_.work_centre.x - length_ / 2 + (idx + 0.5) / per_pass_ * length_;
        const double cy = s_.work_centre.y + 2.5 * s_.radius * side;
        // Around the point, half a radius at most; roughly along the line (within 30 degrees).
        const double rho = 0.5 * s_.radius * std::sqrt(rng.uniform());
        const double phi = rng.uniform(0, 2 * std::numbers::pi);
        const double theta =
            rng.uniform(-1, 1) * std::numbers::pi / 6 + (rng.chance(0.5) ? std::numbers::pi : 0.0);
        const double half = 0.5 * s_.radius * rng.uniform(3, 6);
        const double mx = cx + rho * std::cos(phi), my = cy + rho * std::sin(phi);
        return {mx - half * std::cos(theta), my - half * std::sin(theta),
                mx + half * std::cos(theta), my + half * std::sin(theta),
                s_.radius * (0.3 + kDepthStep * (pass + passes_ * cycle))};
    }

    const Scene& s_;
    std::uint64_t seed_;
    double length_ = 0;
    int per_pass_ = 1;
    int passes_ = 3;
};

Gesture random_gesture(const Scene& s, std::size_t steps, double rate_hz, std::uint64_t seed) {
    struct Segment {
        double end;  // time the segment ends
        Aim to;      // where it ends; its pedal holds over the segment
    };
    Random rng(seed);
    const double reach = 0.3 * lateral_size(s);
    auto random_aim = [&] {
        const double rho = reach * std::sqrt(rng.uniform()),
                     phi = rng.uniform(0, 2 * std::numbers::pi);
        return Aim{s.work_centre.x + rho * std::cos(phi), s.work_centre.y + rho * std::sin(phi),
                   rng.uniform(-1, 3) * s.radius, rng.chance(0.8)};
    };
    const double total = static_cast<double>(steps) / rate_hz;
    Aim start = random_aim();
    std::vector<Segment> segments;
    for (double t = 0; t <= total;) {
        t += rng.uniform(0.05, 0.3);
        segments.push_back({t, random_aim()});
    }
    return sample("random", steps, rate_hz, [&](double t) {
        auto it = std::lower_bound(segments.begin(), segments.end(), t,
                                   [](const Segment& g, double x) { return g.end < x; });
        if (it == segments.end()) --it;
        const Aim& from = it == segments.begin() ? start : (it - 1)->to;
        const double t0 = it == segments.begin() ? 0 : (it - 1)->end;
        const double f = std::clamp((t - t0) / (it->end - t0), 0.0, 1.0);
        return state_for(s,
                         {from.x + f * (it->to.x - from.x), from.y + f * (it->to.y - from.y),
                          from.depth + f * (it->to.depth - from.depth), it->to.pedal},
                         t);
    });
}

}  // namespace

Gesture make_gesture(const std::string& name, const Scene& scene, std::size_t steps, double rate_hz,
                     std::uint64_t seed) {
    if (!(rate_hz > 0)) throw std::invalid_argument("the device rate must be positive");
    if (name == "sweep") return sweep(scene, steps, rate_hz);
    if (name == "plunge") return plunge(scene, steps, rate_hz);
    if (name == "scrape") return scrape(scene, steps, rate_hz);
    if (name == "strokes") {
        const Strokes strokes(scene, seed);
        return sample("strokes", steps, rate_hz, [&](double t) { return strokes.at(t); });
    }
    if (name == "random") return random_gesture(scene, steps, rate_hz, seed);
    std::string known;
    for (const auto& n : gesture_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown gesture '" + name + "' (built-in gestures: " + known +
                                "; or a CSV file)");
}

// --- CSV ---

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

std::string shown(std::string_view s) {
    constexpr std::size_t kMax = 40;
    std::string out(s.substr(0, kMax));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    if (s.size() > kMax) out += "...";
    return "'" + out + "'";
}

constexpr std::array<const char*, 6> kColumns{"time", "pitch", "yaw", "insertion", "roll", "pedal"};

}  // namespace

Gesture parse_gesture_csv(std::string_view text, const std::string& name) {
    Gesture g;
    g.name = name;
    bool header = false;
    std::size_t line_no = 0, last_line = 0;
    for (std::size_t pos = 0; pos <= text.size();) {
        const std::size_t nl = text.find('\n', pos);
        const std::string_view raw =
            text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
        ++line_no;
        const std::string_view line = trim(raw);
        if (line.find('\0') != std::string_view::npos)
            throw ParseError(name, line_no, "a NUL byte: not a text file");
        if (line.empty() || line.front() == '#') continue;
        last_line = line_no;
        if (!header) {
            std::string compact;
            for (char c : line)
                if (c != ' ' && c != '\t') compact += c;
            if (compact != kGestureCsvHeader)
                throw ParseError(name, line_no,
                                 "expected the header '" + std::string(kGestureCsvHeader) +
                                     "', found " + shown(line));
            header = true;
            continue;
        }
        std::array<std::string_view, 6> fields;
        std::size_t n = 0;
        for (std::string_view rest = line;;) {
            const std::size_t comma = rest.find(',');
            if (n < fields.size()) fields[n] = trim(rest.substr(0, comma));
            ++n;
            if (comma == std::string_view::npos) break;
            rest = rest.substr(comma + 1);
        }
        if (n != fields.size())
            throw ParseError(name, line_no,
                             "expected 6 comma-separated values (" +
                                 std::string(kGestureCsvHeader) + "), found " + std::to_string(n));
        std::array<double, 5> v{};
        for (std::size_t i = 0; i < 5; ++i) {
            const std::string_view f = fields[i];
            const auto r = std::from_chars(f.data(), f.data() + f.size(), v[i]);
            if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
                throw ParseError(name, line_no,
                                 std::string(kColumns[i]) + ": " + shown(f) + " is not a number");
            if (!std::isfinite(v[i]))
                throw ParseError(name, line_no, std::string(kColumns[i]) + " is not finite");
        }
        if (fields[5] != "0" && fields[5] != "1")
            throw ParseError(name, line_no, "pedal must be 0 or 1, found " + shown(fields[5]));
        if (v[0] < 0) throw ParseError(name, line_no, "time must not be negative");
        if (v[3] < 0) throw ParseError(name, line_no, "insertion must not be negative");
        if (!g.samples.empty() && !(v[0] > g.samples.back().time))
            throw ParseError(name, line_no,
                             "time " + std::string(fields[0]) +
                                 " does not increase (times must increase strictly)");
        g.samples.push_back({v[0], v[1], v[2], v[3], v[4], fields[5] == "1"});
    }
    if (!header)
        throw ParseError(name, std::max<std::size_t>(1, last_line),
                         "empty: expected the header '" + std::string(kGestureCsvHeader) + "'");
    if (g.samples.empty()) throw ParseError(name, last_line, "no samples after the header");
    return g;
}

Gesture read_gesture_csv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ParseError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw ParseError(path, 0, "read error");
    return parse_gesture_csv(ss.str(), path);
}

std::string to_gesture_csv(std::span<const DeviceState> samples) {
    std::string out(kGestureCsvHeader);
    out += '\n';
    char buf[40];
    auto put = [&](double d) {
        const auto r = std::to_chars(buf, buf + sizeof buf, d);
        out.append(buf, r.ptr);
        out += ',';
    };
    for (const DeviceState& s : samples) {
        put(s.time);
        put(s.pitch);
        put(s.yaw);
        put(s.insertion);
        put(s.roll);
        out += s.pedal ? "1\n" : "0\n";
    }
    return out;
}

void write_gesture_csv(const std::string& path, std::span<const DeviceState> samples) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    out << to_gesture_csv(samples);
    if (!out) throw std::runtime_error(path + ": write error");
}

}  // namespace cautery::sim
