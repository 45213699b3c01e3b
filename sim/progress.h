// A one-line progress bar on stderr for runs longer than a second. Drawn only when stderr is a
// terminal (logs and CI output stay clean), at most ten times a second, and erased at the end.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace cautery::sim {

class Progress {
   public:
    //! \brief `total` units of work expected (0: unknown); `label` starts the line; `unit`
    //! names what is counted ("steps", "operations").
    Progress(std::string label, std::size_t total, std::string unit = "steps");
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    //! \brief Redraws the bar if it is due: `done` units, `operations` counted so far.
    void update(std::size_t done, std::size_t operations);
    //! \brief Erases the bar (also done by the destructor).
    void finish();

   private:
    std::string label_;
    std::size_t total_;
    std::string unit_;
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace cautery::sim
