// mips_static.hpp - the static count: multiply instructions in a MIPS object's functions, and per loop iteration.
//
// Input is `objdump -t -d -z -r` of one object.  Per function symbol it counts the multiply
// instructions (r3000_model.hpp: mult, multu, mul..., mul.s, mul.d), divides and calls that leave
// the object.  That is the count "per symbol": a loop body counts once however often it runs,
// and a kernel compiled in two specialised copies (one- and two-sided lighting) counts twice.
//
// So it also derives a count per iteration of each outermost loop, which for a kernel is per
// voxel.  Basic blocks end at a branch and its delay slot; loops are nested strongly connected
// components of the blocks, a back edge being one that retreats to an entry (gcc's rotated loops,
// entered past their top on the first iteration, are loops too).  An inner loop's trip count is
// read from its code when it has the shape gcc gives a counted loop: `bne iv, bound` closing it,
// one `addiu iv, iv, step` inside, iv and bound set by `li` / `move .., zero` on every way in; the
// inner body's count is multiplied by it.  The count over one iteration is the fewest and the
// most along any path from a back-edge target round to a back edge (inner loops collapsed), so a
// multiply on only some paths shows up as a range.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vsh {

struct StaticLoop {
    std::string function;
    uint32_t head = 0, last = 0; // lowest and highest instruction address in the body
    int depth = 0;               // 0 = outermost
    int parent = -1;             // index of the enclosing loop in StaticObject::loops
    bool known = false;          // min/max derivable (every inner trip count found)
    uint64_t min_mults = 0, max_mults = 0; // per iteration, inner loops included
    uint64_t own_mults = 0;      // multiply instructions in the body outside inner loops
    std::optional<uint64_t> trips; // this loop's trip count, when read from the code
};

struct StaticFunction {
    std::string name;
    uint32_t address = 0, size = 0;
    uint64_t instructions = 0, multiplies = 0, divides = 0;
    std::vector<std::string> calls_out; // callees outside the object ("indirect" for jalr)
};

struct StaticObject {
    std::string path;
    std::vector<StaticFunction> functions;
    std::vector<StaticLoop> loops; // every loop, outermost first within a function
    uint64_t multiplies = 0, divides = 0;

    // The per-iteration count of the outermost loops when all agree and are exact.
    std::optional<uint64_t> per_iteration() const;
    std::vector<std::string> calls_out() const;
    // "8 multiply instructions in 1 symbol; 2 outer loops, each 3 + 1 x 3 (inner loop) = 6 per iteration".
    std::string explain() const;
};

// Parses objdump text (tests feed it directly).
StaticObject analyze_objdump(const std::string &text, const std::string &path);

// Runs `<cross>objdump -t -d -z -r object` and analyzes it; throws Error if objdump fails.
StaticObject analyze_object(const std::filesystem::path &object, const std::string &cross_prefix);

} // namespace vsh
