// view_script.cpp - reads a viewer script and pushes its steps into SDL's event queue as mouse, wheel, key and window events (view_script.hpp).
#include "view/view_script.hpp"

#include <fstream>
#include <sstream>

#include <SDL2/SDL.h>

#include "base/error.hpp"

namespace vsh {
namespace {

// The next whole number of the line, or Error(where, ...).
int read_int(std::istringstream &in, const std::string &where, const char *what)
{
    long long v = 0;
    if (!(in >> v) || v < -100000 || v > 100000)
        throw Error(where, std::string("expected ") + what + ", a whole number -100000 .. 100000");
    return static_cast<int>(v);
}

SDL_Keycode key_code(const std::string &name)
{
    if (name == "escape")
        return SDLK_ESCAPE;
    if (name.size() == 1 && ((name[0] >= 'a' && name[0] <= 'z') || (name[0] >= '0' && name[0] <= '9')))
        return static_cast<SDL_Keycode>(name[0]);
    return SDLK_UNKNOWN;
}

void push(SDL_Event &e)
{
    if (SDL_PushEvent(&e) < 0)
        throw Error("--script", std::string("cannot queue an event: ") + SDL_GetError());
}

} // namespace

uint32_t script_shot_event()
{
    static uint32_t type = 0;
    if (type == 0) {
        type = SDL_RegisterEvents(1);
        if (type == static_cast<uint32_t>(-1))
            throw Error("--script", "SDL has no user event left to register");
    }
    return type;
}

std::vector<ScriptLine> read_view_script(const std::string &path)
{
    std::ifstream file(path);
    if (!file)
        throw Error(path, "cannot open the script");
    std::vector<ScriptLine> lines;
    std::string text;
    int number = 0;
    while (std::getline(file, text)) {
        ++number;
        const size_t hash = text.find('#');
        if (hash != std::string::npos)
            text.erase(hash);
        std::istringstream in(text);
        std::string word;
        if (!(in >> word))
            continue;
        const std::string where = path + ":" + std::to_string(number);
        ScriptLine l;
        l.line = number;
        if (word == "drag") {
            l.kind = ScriptLine::Kind::drag;
            in >> l.button;
            if (l.button != "left" && l.button != "right" && l.button != "shift")
                throw Error(where, "drag: expected left, right or shift, got '" + l.button + "'");
            l.x0 = read_int(in, where, "X0");
            l.y0 = read_int(in, where, "Y0");
            l.x1 = read_int(in, where, "X1");
            l.y1 = read_int(in, where, "Y1");
            l.steps = read_int(in, where, "STEPS");
            if (l.steps < 1 || l.steps > 10000)
                throw Error(where, "drag: STEPS must be 1 .. 10000");
            std::string burst;
            if (in >> burst) {
                if (burst != "burst")
                    throw Error(where, "drag: expected burst or the end of the line, got '" + burst + "'");
                l.burst = true;
            }
        } else if (word == "wheel") {
            l.kind = ScriptLine::Kind::wheel;
            l.notches = read_int(in, where, "N");
        } else if (word == "key") {
            l.kind = ScriptLine::Kind::key;
            in >> l.key;
            if (key_code(l.key) == SDLK_UNKNOWN)
                throw Error(where, "key: expected a letter, a digit or escape, got '" + l.key + "'");
        } else if (word == "resize") {
            l.kind = ScriptLine::Kind::resize;
            l.width = read_int(in, where, "W");
            l.height = read_int(in, where, "H");
            if (l.width < 16 || l.height < 16 || l.width > 4096 || l.height > 4096)
                throw Error(where, "resize: W and H must be 16 .. 4096");
        } else if (word == "shot") {
            l.kind = ScriptLine::Kind::shot;
            in >> l.path;
            if (l.path.empty())
                throw Error(where, "shot: expected a PNG path");
        } else {
            throw Error(where, "unknown step '" + word + "' (known: drag, wheel, key, resize, shot)");
        }
        std::string extra;
        if (in >> extra)
            throw Error(where, "unexpected '" + extra + "' at the end of the line");
        lines.push_back(l);
    }
    if (file.bad())
        throw Error(path, "cannot read the script");
    return lines;
}

ScriptPlayer::ScriptPlayer(std::vector<ScriptLine> lines, uint32_t window_id) : lines_(std::move(lines)), window_(window_id)
{
}

bool ScriptPlayer::push_next_step()
{
    if (next_line_ >= lines_.size())
        return false;
    const ScriptLine &l = lines_[next_line_];
    current_ = &l;
    SDL_Event e;
    SDL_zero(e);
    auto done_with_line = [&] {
        ++next_line_;
        next_step_ = 0;
    };
    switch (l.kind) {
    case ScriptLine::Kind::drag: {
        const Uint8 button = l.button == "right" ? SDL_BUTTON_RIGHT : SDL_BUTTON_LEFT;
        auto position = [&](int step) {
            return std::make_pair(l.x0 + (l.x1 - l.x0) * step / l.steps, l.y0 + (l.y1 - l.y0) * step / l.steps);
        };
        auto motion = [&](int step) {
            const auto [px, py] = position(step - 1);
            const auto [x, y] = position(step);
            SDL_Event m;
            SDL_zero(m);
            m.type = SDL_MOUSEMOTION;
            m.motion.windowID = window_;
            m.motion.state = SDL_BUTTON(button);
            m.motion.x = x;
            m.motion.y = y;
            m.motion.xrel = x - px;
            m.motion.yrel = y - py;
            push(m);
        };
        if (next_step_ == 0) { // the press (shift held from here to the release)
            SDL_SetModState(l.button == "shift" ? KMOD_LSHIFT : KMOD_NONE);
            e.type = SDL_MOUSEBUTTONDOWN;
            e.button.windowID = window_;
            e.button.button = button;
            e.button.state = SDL_PRESSED;
            e.button.clicks = 1;
            e.button.x = l.x0;
            e.button.y = l.y0;
            push(e);
            next_step_ = 1;
        } else if (next_step_ <= l.steps) {
            if (l.burst) {
                for (int step = 1; step <= l.steps; ++step)
                    motion(step);
                next_step_ = l.steps + 1;
            } else {
                motion(next_step_++);
            }
        } else {
            e.type = SDL_MOUSEBUTTONUP;
            e.button.windowID = window_;
            e.button.button = button;
            e.button.state = SDL_RELEASED;
            e.button.x = l.x1;
            e.button.y = l.y1;
            push(e);
            SDL_SetModState(KMOD_NONE);
            done_with_line();
        }
        return true;
    }
    case ScriptLine::Kind::wheel:
        e.type = SDL_MOUSEWHEEL;
        e.wheel.windowID = window_;
        e.wheel.y = l.notches;
        e.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
        push(e);
        break;
    case ScriptLine::Kind::key:
        e.type = SDL_KEYDOWN;
        e.key.windowID = window_;
        e.key.state = SDL_PRESSED;
        e.key.keysym.sym = key_code(l.key);
        e.key.keysym.scancode = SDL_GetScancodeFromKey(e.key.keysym.sym);
        push(e);
        break;
    case ScriptLine::Kind::resize: {
        SDL_Window *window = SDL_GetWindowFromID(window_);
        if (!window)
            throw Error("--script", "the viewer's window is gone");
        SDL_SetWindowSize(window, l.width, l.height);
        break;
    }
    case ScriptLine::Kind::shot:
        e.type = script_shot_event();
        e.user.windowID = window_;
        e.user.code = static_cast<Sint32>(shots_.size());
        shots_.push_back(l.path);
        push(e);
        break;
    }
    done_with_line();
    return true;
}

} // namespace vsh
