// view_window.cpp - the SDL2 window of `vsh view`: opened on the display, frames copied into its surface, read back (view_window.hpp).
#include "view/view_window.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <SDL2/SDL.h>

#include "base/error.hpp"

namespace vsh {
namespace {

// The window's surface, or Error("view", ...) naming SDL's reason.
SDL_Surface *surface_of(SDL_Window *window)
{
    SDL_Surface *surface = SDL_GetWindowSurface(window);
    if (!surface)
        throw Error("view", std::string("cannot draw into the window: ") + SDL_GetError());
    return surface;
}

bool set(const char *name)
{
    const char *value = std::getenv(name);
    return value && *value;
}

const char *const no_display_advice =
    "run it on a desktop or under xvfb-run -a; without a window, vsh render --orbit light:N -o orbit.gif animates the light";

} // namespace

ViewWindow::ViewWindow(const std::string &title, uint32_t width, uint32_t height)
{
    // Without an X or Wayland display SDL would fall back to its invisible "offscreen" driver
    // (and probing Wayland prints to stderr): say so instead, unless SDL_VIDEODRIVER asks for one.
    if (!set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("SDL_VIDEODRIVER"))
        throw Error("view", std::string("no display (neither DISPLAY nor WAYLAND_DISPLAY is set): ") + no_display_advice);
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        const std::string why = SDL_GetError();
        SDL_Quit();
        throw Error("view", "no display (SDL: " + why + "): " + no_display_advice);
    }
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, static_cast<int>(width),
                               static_cast<int>(height), SDL_WINDOW_RESIZABLE);
    if (!window_) {
        const std::string why = SDL_GetError();
        SDL_Quit();
        throw Error("view", "no display (SDL cannot open a window: " + why + "): run it on a desktop or under xvfb-run -a");
    }
}

ViewWindow::~ViewWindow()
{
    SDL_DestroyWindow(window_);
    SDL_Quit();
}

uint32_t ViewWindow::id() const { return SDL_GetWindowID(window_); }

std::array<uint32_t, 2> ViewWindow::size() const
{
    int w = 0, h = 0;
    SDL_GetWindowSize(window_, &w, &h);
    return {static_cast<uint32_t>(std::max(w, 1)), static_cast<uint32_t>(std::max(h, 1))};
}

void ViewWindow::request_size(uint32_t width, uint32_t height)
{
    SDL_SetWindowSize(window_, static_cast<int>(width), static_cast<int>(height));
}

void ViewWindow::set_title(const std::string &title) { SDL_SetWindowTitle(window_, title.c_str()); }

void ViewWindow::show(const RgbImage &frame)
{
    SDL_Surface *surface = surface_of(window_);
    SDL_FillRect(surface, nullptr, SDL_MapRGB(surface->format, 24, 24, 24));
    // The frame's centre on the window's centre; whatever falls outside is cropped.
    const int w = surface->w, h = surface->h;
    const int left = (w - static_cast<int>(frame.width)) / 2, top = (h - static_cast<int>(frame.height)) / 2;
    if (SDL_MUSTLOCK(surface))
        SDL_LockSurface(surface);
    for (int y = std::max(0, top); y < std::min(h, top + static_cast<int>(frame.height)); ++y) {
        auto *row = static_cast<uint8_t *>(surface->pixels) + static_cast<size_t>(y) * surface->pitch;
        for (int x = std::max(0, left); x < std::min(w, left + static_cast<int>(frame.width)); ++x) {
            const uint8_t *p = frame.at(static_cast<uint32_t>(x - left), static_cast<uint32_t>(y - top));
            const Uint32 pixel = SDL_MapRGB(surface->format, p[0], p[1], p[2]);
            std::memcpy(row + static_cast<size_t>(x) * surface->format->BytesPerPixel, &pixel,
                        surface->format->BytesPerPixel);
        }
    }
    if (SDL_MUSTLOCK(surface))
        SDL_UnlockSurface(surface);
    if (SDL_UpdateWindowSurface(window_) != 0)
        throw Error("view", std::string("cannot show the frame: ") + SDL_GetError());
}

RgbImage ViewWindow::read_back() const
{
    SDL_Surface *surface = surface_of(window_);
    RgbImage image(static_cast<uint32_t>(surface->w), static_cast<uint32_t>(surface->h));
    if (SDL_MUSTLOCK(surface))
        SDL_LockSurface(surface);
    for (int y = 0; y < surface->h; ++y) {
        const auto *row = static_cast<const uint8_t *>(surface->pixels) + static_cast<size_t>(y) * surface->pitch;
        for (int x = 0; x < surface->w; ++x) {
            Uint32 pixel = 0;
            std::memcpy(&pixel, row + static_cast<size_t>(x) * surface->format->BytesPerPixel,
                        surface->format->BytesPerPixel);
            uint8_t *out = image.at(static_cast<uint32_t>(x), static_cast<uint32_t>(y));
            SDL_GetRGB(pixel, surface->format, &out[0], &out[1], &out[2]);
        }
    }
    if (SDL_MUSTLOCK(surface))
        SDL_UnlockSurface(surface);
    return image;
}

} // namespace vsh
