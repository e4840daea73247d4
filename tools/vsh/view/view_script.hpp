// view_script.hpp - `vsh view --script FILE`: a text file of input events, read and replayed one step at a time through SDL's event queue.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vsh {

// One line of a script (a '#' starts a comment; blank lines are skipped):
//   drag left|right|shift X0 Y0 X1 Y1 STEPS [burst]
//       button down at (X0, Y0), STEPS motion events along the line to (X1, Y1), button up;
//       each motion is its own step (one frame each), or with burst all in one step, so the
//       viewer coalesces them into one frame.  shift: a left drag with the shift key held.
//   wheel N              N wheel notches (negative: away)
//   key NAME             a key press: a letter or digit, or escape
//   resize W H           asks for a W x H window
//   shot PATH            writes the window's pixels to PATH (PNG, atomically)
struct ScriptLine {
    enum class Kind { drag, wheel, key, resize, shot } kind = Kind::key;
    int line = 0;                    // in the file, for messages
    std::string button;              // drag: left, right or shift
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0, steps = 1;
    bool burst = false;
    int notches = 0;                 // wheel
    std::string key;                 // key: the name
    int width = 0, height = 0;       // resize
    std::string path;                // shot
};

// Throws Error("<path>:<line>", ...) for a line it cannot read.
std::vector<ScriptLine> read_view_script(const std::string &path);

// Replays a script: each call to push_next_step() pushes the next step's events into SDL's
// queue (for window_id) and returns true, or returns false when the script is done.
class ScriptPlayer {
public:
    ScriptPlayer(std::vector<ScriptLine> lines, uint32_t window_id);
    // The step pushed last: its script line, and its index of that line's steps.
    const ScriptLine *current() const { return current_; }
    bool push_next_step();
    // A script `shot` arrives as an SDL user event whose code is an index into this list.
    const std::vector<std::string> &shot_paths() const { return shots_; }

private:
    std::vector<ScriptLine> lines_;
    uint32_t window_ = 0;
    size_t next_line_ = 0;
    int next_step_ = 0;               // within a drag: 0 press, 1 .. steps motion, steps + 1 release
    const ScriptLine *current_ = nullptr;
    std::vector<std::string> shots_;
};

// The SDL user event type of a script shot (registered on first use); 0 before SDL starts.
uint32_t script_shot_event();

} // namespace vsh
