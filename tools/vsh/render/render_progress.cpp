// render_progress.cpp - the progress bar: percentage redraws with \r on a terminal, a summary line at the end.
#include "render/render_progress.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include <unistd.h>

#include "base/text_table.hpp"

namespace vsh {

ProgressBar::ProgressBar(std::string label, uint64_t total)
    : label_(std::move(label)), total_(std::max<uint64_t>(total, 1)), tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now())
{
}

ProgressBar::~ProgressBar()
{
    if (tty_ && shown_ >= 0 && !finished_)
        std::cerr << "\n"; // interrupted by an exception: leave the terminal on a fresh line
}

double ProgressBar::seconds() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::step(uint64_t n)
{
    count_ = std::min(total_, count_ + n);
    if (tty_)
        draw();
}

void ProgressBar::draw()
{
    const int percent = static_cast<int>(100 * count_ / total_);
    if (percent == shown_)
        return;
    shown_ = percent;
    constexpr int width = 30;
    const int filled = percent * width / 100;
    std::cerr << "\r[vsh] " << label_ << " [" << std::string(static_cast<size_t>(filled), '#')
              << std::string(static_cast<size_t>(width - filled), '.') << "] " << percent << "%" << std::flush;
}

void ProgressBar::done()
{
    if (finished_)
        return;
    finished_ = true;
    count_ = total_;
    if (tty_) {
        draw();
        std::cerr << "\r\033[K";
    }
    std::cerr << "[vsh] " << label_ << ": done in " << fixed(seconds(), 2) << " s" << std::endl;
}

} // namespace vsh
