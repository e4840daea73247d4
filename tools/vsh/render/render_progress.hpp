// render_progress.hpp - a progress bar for long work on stderr: redrawn in place on a terminal, one closing line otherwise.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace vsh {

class ProgressBar {
public:
    // total steps (at least 1).  Nothing is drawn until the first step.
    ProgressBar(std::string label, uint64_t total);
    ~ProgressBar();
    ProgressBar(const ProgressBar &) = delete;
    ProgressBar &operator=(const ProgressBar &) = delete;

    void step(uint64_t n = 1);
    // Completes the bar: "[vsh] label: done in 0.42 s" (also what a non-terminal gets).
    void done();
    double seconds() const;

private:
    void draw();
    std::string label_;
    uint64_t total_, count_ = 0;
    int shown_ = -1; // last percentage drawn
    bool tty_, finished_ = false;
    std::chrono::steady_clock::time_point start_;
};

} // namespace vsh
