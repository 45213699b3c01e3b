// PhaseProgress: a ticker thread that redraws the current phase and the elapsed time.
#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

namespace cautery::app {

PhaseProgress::PhaseProgress(std::string label, std::size_t phases)
    : label_(std::move(label)),
      phases_(phases),
      enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {
    if (enabled_) thread_ = std::thread([this] { run(); });
}

PhaseProgress::~PhaseProgress() { finish(); }

void PhaseProgress::phase(const std::string& name) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!name_.empty()) ++done_;
    name_ = name;
}

void PhaseProgress::finish() {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (stop_) return;
        stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (drawn_) {
        std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
    }
}

void PhaseProgress::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
        wake_.wait_for(lock, std::chrono::milliseconds(250));
        if (stop_) break;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (s >= 1.0) draw(s);
    }
}

void PhaseProgress::draw(double seconds) {
    if (phases_ > 0)
        std::fprintf(stderr, "\r\033[K%s: %s (%zu of %zu), %.0f s", label_.c_str(), name_.c_str(),
                     done_ + 1, phases_, seconds);
    else
        std::fprintf(stderr, "\r\033[K%s: %s, %.0f s", label_.c_str(), name_.c_str(), seconds);
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace cautery::app
