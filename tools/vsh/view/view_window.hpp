// view_window.hpp - the viewer's SDL2 window: opened (or one clear no-display error), a frame shown, its pixels read back.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "image/render_png.hpp"

struct SDL_Window;

namespace vsh {

class ViewWindow {
public:
    // Initialises SDL's video and opens a resizable width x height window; throws
    // Error("view", "no display (...): ...") when there is no display to open it on.
    ViewWindow(const std::string &title, uint32_t width, uint32_t height);
    ~ViewWindow();
    ViewWindow(const ViewWindow &) = delete;
    ViewWindow &operator=(const ViewWindow &) = delete;

    uint32_t id() const;                       // SDL's window id (for synthesized events)
    std::array<uint32_t, 2> size() const;      // the window's current size
    void request_size(uint32_t width, uint32_t height);
    void set_title(const std::string &title);

    // Shows the frame centred in the window (cropped when larger, a dark border when smaller).
    void show(const RgbImage &frame);

    // The window's pixels as last shown (its surface), RGB8.
    RgbImage read_back() const;

private:
    SDL_Window *window_ = nullptr;
};

} // namespace vsh
