// A one-line progress display on stderr for work that takes long and reports only its phases
// (reading, the checks of a mesh): "cautery check: big.vtu: intersections (4 of 5), 6 s". Drawn
// only when stderr is a terminal and the work has taken more than a second, redrawn a few times
// a second by a thread of its own (the phases run for seconds without a word), and erased at the
// end. Logs and CI output stay clean.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace cautery::app {

class PhaseProgress {
   public:
    //! \brief `label` starts the line; `phases` is how many phase() calls to expect (0: unknown).
    PhaseProgress(std::string label, std::size_t phases);
    ~PhaseProgress();
    PhaseProgress(const PhaseProgress&) = delete;
    PhaseProgress& operator=(const PhaseProgress&) = delete;

    //! \brief The work moves on to `name`.
    void phase(const std::string& name);
    //! \brief Stops the display and erases the line (also done by the destructor).
    void finish();

   private:
    void run();
    void draw(double seconds);

    std::string label_;
    std::size_t phases_;
    std::size_t done_ = 0;
    std::string name_;
    bool enabled_;
    bool stop_ = false;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::thread thread_;
};

}  // namespace cautery::app
