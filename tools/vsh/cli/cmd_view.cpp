// cmd_view.cpp - `vsh view`: the event loop (input coalesced per frame), frames rendered by render_volume, title, screenshots and drag timing.
#include "cli/cmd_view.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>

#include <SDL2/SDL.h>

#include "base/error.hpp"
#include "base/text_table.hpp"
#include "image/heatmap.hpp"
#include "view/view_script.hpp"
#include "view/view_state.hpp"
#include "view/view_window.hpp"

namespace vsh {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

// One frame on the screen: the image, what rendered it, and its cost.
struct Frame {
    RgbImage image;
    RenderSettings settings;
    ViewState state;        // what it shows (a later change that fails to render returns to it)
    std::string trad_key;   // the settings the trad image of the difference view was rendered with
    RgbImage trad;          //   and that image (kept while only the method changes)
    double render_ms = 0;   // the render calls alone
    double frame_ms = 0;    // settings, render, heat map and showing it
    uint64_t shaded = 0;    // voxels shaded (run-length path) or samples composited (slice path)
};

// The flags of `vsh render` that render this frame (a difference frame: its --compare).
std::string render_flags(const ViewState &state, const Frame &f, int gain)
{
    std::string flags = state.difference ? "--compare trad," + std::string(method_name(state.method)) + " --gain " + std::to_string(gain)
                                         : "--method " + std::string(method_name(state.method));
    return flags + " --light=" + state.light + " --view=" + state.view + " --up=" + state.up + " --size "
           + std::to_string(f.settings.width) + "x" + std::to_string(f.settings.height);
}

// What a script drag line cost: its frames, their times.
struct DragTiming {
    const ScriptLine *line = nullptr;
    Clock::time_point start;
    std::vector<double> frame_ms, render_ms;
    int motions = 0;
};

void report_drag(const DragTiming &d)
{
    if (!d.line || d.frame_ms.empty())
        return;
    const double total = ms_since(d.start);
    std::cout << "vsh view: script line " << d.line->line << ": drag " << d.line->button << ", " << d.motions
              << " motion events, " << d.frame_ms.size() << " frames in " << fixed(total, 1) << " ms: "
              << fixed(1e3 * double(d.frame_ms.size()) / total, 1) << " frames/s (frame median "
              << fixed(median(d.frame_ms), 2) << " ms, render call median " << fixed(median(d.render_ms), 2) << " ms)\n";
}

class Viewer {
public:
    Viewer(ViewOptions &o, PreparedRender &p, ViewWindow &w)
        : o_(o), p_(p), window_(w), base_(p.settings), initial_(initial_view_state(p.settings, o.render.light)),
          state_(initial_)
    {
        base_.progress = false;
        if (!o.script.empty())
            player_.emplace(read_view_script(o.script), window_.id());
    }

    void run();

private:
    void handle(const SDL_Event &e);
    void apply_input();
    void draw();
    void write_shots();
    bool idle() const;

    ViewOptions &o_;
    PreparedRender &p_;
    ViewWindow &window_;
    RenderSettings base_;
    const ViewState initial_;
    ViewState state_;
    std::optional<ScriptPlayer> player_;
    std::optional<Frame> frame_;
    bool dirty_ = true, quit_ = false, light_drag_ = false, view_drag_ = false, warned_lights_ = false;
    int light_dx_ = 0, light_dy_ = 0, view_dx_ = 0, view_dy_ = 0, wheel_ = 0;
    int motions_ = 0;                  // motion events since the last frame (coalesced into it)
    std::vector<std::string> shots_;   // to write once the frame is drawn
    int shot_count_ = 0;
    std::array<uint32_t, 2> resize_to_{0, 0}; // a script resize not yet seen by the window
    Clock::time_point resize_start_;
    DragTiming drag_;
    uint64_t frames_ = 0;
};

void Viewer::handle(const SDL_Event &e)
{
    switch (e.type) {
    case SDL_QUIT:
        quit_ = true;
        break;
    case SDL_WINDOWEVENT:
        if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED || e.window.event == SDL_WINDOWEVENT_EXPOSED)
            dirty_ = true;
        break;
    case SDL_MOUSEBUTTONDOWN:
        if (e.button.button == SDL_BUTTON_RIGHT || (e.button.button == SDL_BUTTON_LEFT && (SDL_GetModState() & KMOD_SHIFT)))
            view_drag_ = true;
        else if (e.button.button == SDL_BUTTON_LEFT)
            light_drag_ = true;
        break;
    case SDL_MOUSEBUTTONUP:
        light_drag_ = view_drag_ = false;
        break;
    case SDL_MOUSEMOTION:
        ++motions_;
        if (view_drag_) {
            view_dx_ += e.motion.xrel;
            view_dy_ += e.motion.yrel;
        } else if (light_drag_) {
            light_dx_ += e.motion.xrel;
            light_dy_ += e.motion.yrel;
        }
        break;
    case SDL_MOUSEWHEEL:
        wheel_ += e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.y : e.wheel.y;
        break;
    case SDL_KEYDOWN:
        switch (e.key.keysym.sym) {
        case SDLK_m: state_.method = next_method(state_.method); dirty_ = true; break;
        case SDLK_d: state_.difference = !state_.difference; dirty_ = true; break;
        case SDLK_r: {
            const auto size = window_.size();
            state_ = initial_;
            state_.width = size[0];
            state_.height = size[1];
            dirty_ = true;
            break;
        }
        case SDLK_s: {
            char name[16];
            std::snprintf(name, sizeof name, "%03d.png", shot_count_++);
            shots_.push_back(o_.shots + name);
            break;
        }
        case SDLK_q:
        case SDLK_ESCAPE: quit_ = true; break;
        default: break;
        }
        break;
    default:
        if (player_ && e.type == script_shot_event())
            shots_.push_back(player_->shot_paths().at(static_cast<size_t>(e.user.code)));
        break;
    }
}

// The input of one batch of events, coalesced: one light turn, one view turn, one zoom.
void Viewer::apply_input()
{
    const auto size = window_.size();
    if (size[0] != state_.width || size[1] != state_.height) {
        state_.width = size[0];
        state_.height = size[1];
        dirty_ = true;
    }
    if (!frame_)
        return;
    if (light_dx_ || light_dy_) {
        if (!base_.lights.empty()) {
            if (!warned_lights_)
                std::cout << "vsh view: the scene file's own lights do not move; a left drag moves --light's one light\n";
            warned_lights_ = true;
        } else {
            drag_light(state_, frame_->settings, light_dx_, light_dy_);
            dirty_ = true;
        }
    }
    if (view_dx_ || view_dy_) {
        rotate_view(state_, frame_->settings, view_dx_, view_dy_);
        dirty_ = true;
    }
    if (wheel_) {
        state_.zoom_steps = std::clamp(state_.zoom_steps + wheel_, -20, 20);
        dirty_ = true;
    }
    light_dx_ = light_dy_ = view_dx_ = view_dy_ = wheel_ = 0;
}

void Viewer::draw()
{
    const auto start = Clock::now();
    Frame f;
    RenderResult r;
    try {
        f.settings = frame_settings_of(state_, base_, p_.scene.preset);
        try {
            r = render_volume(p_.input(), f.settings);
        } catch (const Error &e) {
            // m reached a method this scene's lighting does not allow (lut): on to the next one
            if (!frame_ || state_.method == frame_->state.method || next_method(state_.method) == frame_->state.method)
                throw;
            std::cout << "vsh view: " << method_name(state_.method) << ": " << e.what() << "; next method\n";
            state_.method = next_method(state_.method);
            f.settings.method = state_.method;
            r = render_volume(p_.input(), f.settings);
        }
        f.render_ms = r.seconds * 1e3;
        if (state_.difference) {
            RenderSettings t = f.settings;
            t.method = RenderMethod::trad;
            f.trad_key = state_.light + " " + state_.view + " " + state_.up + " " + std::to_string(t.width) + "x"
                         + std::to_string(t.height);
            if (frame_ && frame_->trad_key == f.trad_key) {
                f.trad = frame_->trad;
            } else {
                const RenderResult tr = render_volume(p_.input(), t);
                f.render_ms += tr.seconds * 1e3;
                f.trad = tr.image;
            }
            f.image = heat_map(f.trad, r.image, o_.gain);
        } else {
            f.image = std::move(r.image);
        }
    } catch (const Error &e) {
        // A method the scene's lighting does not allow, or a degenerate view: say so, keep the last frame.
        std::cout << "vsh view: " << e.subject() << ": " << e.what() << "; staying with the last frame\n";
        if (frame_) {
            const auto size = window_.size();
            state_ = frame_->state;
            state_.width = size[0];
            state_.height = size[1];
        }
        dirty_ = false;
        return;
    }
    f.shaded = r.runs ? r.rle_stats.shaded : r.stats.samples;
    f.state = state_;
    window_.show(f.image);
    f.frame_ms = ms_since(start);
    const glm::dvec3 &l = f.settings.light.requested;
    window_.set_title("vsh view - " + std::string(method_name(state_.method)) + (state_.difference ? " vs trad (difference)" : "")
                      + " - " + fixed(f.frame_ms, 1) + " ms/frame - " + std::to_string(f.shaded)
                      + (r.runs ? " voxels shaded" : " samples") + " - light (" + fixed(l.x, 2) + ", " + fixed(l.y, 2)
                      + ", " + fixed(l.z, 2) + ") - view (" + fixed(f.settings.view.dir[0], 2) + ", "
                      + fixed(f.settings.view.dir[1], 2) + ", " + fixed(f.settings.view.dir[2], 2) + ")");
    if (drag_.line) {
        drag_.frame_ms.push_back(f.frame_ms);
        drag_.render_ms.push_back(f.render_ms);
        drag_.motions += motions_;
    }
    motions_ = 0;
    frame_ = std::move(f);
    dirty_ = false;
    ++frames_;
}

void Viewer::write_shots()
{
    for (const std::string &path : shots_) {
        write_png(window_.read_back(), path);
        std::cout << "vsh view: wrote " << path << ": " << render_flags(state_, *frame_, o_.gain) << "\n";
    }
    shots_.clear();
}

bool Viewer::idle() const
{
    if (resize_to_[0] != 0)
        return false;
    SDL_PumpEvents();
    return SDL_PeepEvents(nullptr, 0, SDL_PEEKEVENT, SDL_FIRSTEVENT, SDL_LASTEVENT) == 0 && !dirty_;
}

void Viewer::run()
{
    while (!quit_) {
        SDL_Event e;
        if (!player_ && !dirty_ && shots_.empty()) {
            if (SDL_WaitEvent(&e)) // nothing to draw: sleep until the user does something
                handle(e);
        }
        while (!quit_ && SDL_PollEvent(&e)) // everything queued while the last frame rendered
            handle(e);
        if (quit_)
            break;
        apply_input();
        if (dirty_)
            draw();
        if (!shots_.empty() && frame_)
            write_shots();
        if (!player_)
            continue;
        if (resize_to_[0] != 0) { // a script resize: wait for the window to take it
            if (window_.size() == resize_to_)
                resize_to_ = {0, 0};
            else if (ms_since(resize_start_) > 5000)
                throw Error("--script", "the window did not take the size " + std::to_string(resize_to_[0]) + "x"
                                            + std::to_string(resize_to_[1]) + " within 5 s");
            else
                SDL_Delay(5);
            continue;
        }
        if (!idle())
            continue;
        const ScriptLine *before = player_->current();
        if (!player_->push_next_step()) {
            report_drag(drag_);
            break;
        }
        const ScriptLine *now = player_->current();
        if (now != before) {
            report_drag(drag_);
            drag_ = DragTiming{};
            if (now->kind == ScriptLine::Kind::drag) {
                drag_.line = now;
                drag_.start = Clock::now();
            }
        }
        if (now->kind == ScriptLine::Kind::resize) {
            resize_to_ = {static_cast<uint32_t>(now->width), static_cast<uint32_t>(now->height)};
            resize_start_ = Clock::now();
        }
    }
    std::cout << "vsh view: " << frames_ << " frames drawn\n";
}

} // namespace

CLI::App *add_view_command(CLI::App &app, ViewOptions &o)
{
    CLI::App *v = app.add_subcommand(
        "view", "Look at a volume in a window (SDL2) with vsh render's options: left drag moves the light, right or "
                "shift drag turns the view, the wheel zooms; keys m (method: table, lut, trad), d (difference heat "
                "map against trad), s (screenshot), r (reset), q or Esc (quit)");
    add_render_options(v, o.render);
    v->add_option("--script", o.script,
                  "FILE: replay its input events through SDL's queue, one step per frame, then quit; lines: drag "
                  "left|right|shift X0 Y0 X1 Y1 STEPS [burst], wheel N, key NAME, resize W H, shot PATH "
                  "(docs/viewer.md); prints frames/s of every drag");
    v->add_option("--shots", o.shots, "key s writes the window as PREFIXNNN.png (atomically)")->capture_default_str();
    v->add_option("--gain", o.gain, "the difference view's amplification (levels x gain), 1 .. 255")->capture_default_str();
    return v;
}

void run_view(ViewOptions &o)
{
    // The options and the script are checked before a window opens or the volume is read.
    parse_method(o.render.method, "--method");
    parse_size(o.render.size, "--size");
    if (o.gain < 1 || o.gain > 255)
        throw Error("--gain", "must be 1 .. 255");
    if (o.shots.empty())
        throw Error("--shots", "needs a file name prefix");
    if (!o.script.empty())
        read_view_script(o.script);
    const auto size = parse_size(o.render.size, "--size");
    ViewWindow window("vsh view", size[0], size[1]);
    PreparedRender prepared;
    prepare_render(o.render, prepared, "vsh view");
    Viewer viewer(o, prepared, window);
    viewer.run();
}

} // namespace vsh
