#include "sim/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace cautery::sim {

Progress::Progress(std::string label, std::size_t total, std::string unit)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done, std::size_t operations) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
        return;
    last_ = now;
    constexpr int kWidth = 30;
    char bar[kWidth + 1];
    const double f = total_ > 0 ? std::min(1.0, static_cast<double>(done) / total_) : 0.0;
    const int filled = static_cast<int>(f * kWidth);
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    const double s = std::chrono::duration<double>(now - start_).count();
    if (total_ > 0)
        std::fprintf(stderr, "\r%s [%s] %3.0f%%  %zu/%zu %s  %zu ops  %.0f s ", label_.c_str(), bar,
                     100 * f, done, total_, unit_.c_str(), operations, s);
    else
        std::fprintf(stderr, "\r%s %zu %s  %zu ops  %.0f s ", label_.c_str(), done, unit_.c_str(),
                     operations, s);
    std::fflush(stderr);
    drawn_ = true;
}

void Progress::finish() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace cautery::sim
