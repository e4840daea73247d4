// mips_trace.hpp - the dynamic count: a qemu `-d in_asm,exec,nochain` log turned into executed instructions and cycles.
//
// The log has two kinds of record.  `IN: symbol` starts a translation block (TB): its guest
// instructions, one per line, until a blank line.  `Trace N: 0xHOST [cs_base/pc/flags/cflags] symbol`
// is one execution of a TB (with nochain every execution passes through the main loop and is
// logged).  qemu identifies a TB by (pc, flags, cflags); the log prints the translation, then the
// TB runs at once, so the first Trace line for that pc after an IN: block binds the key to it.
// A TB translated again (after a code-buffer flush, or the same pc with other flags) logs a new
// IN: block: the key is rebound from that point on, so every execution is costed with the code
// qemu actually ran; each rebinding is counted in `retranslations`.  TBs overlap freely (a branch
// into the middle of an earlier TB starts a new one): each is counted on its own.
//
// Counting is scoped by two marker functions (tools/crosscheck/runner_mark.c): only TB executions
// after one of `xc_mark_begin` and before the next `xc_mark_end` count; the markers themselves do
// not.  Every counted instruction also goes through the cost model (r3000_model.hpp) in execution
// order.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mips/r3000_model.hpp"

namespace vsh {

struct SymbolCounts {
    uint64_t executions = 0, instructions = 0, multiplies = 0;
    uint64_t cycles = 0; // the model's cycles while this symbol's TBs ran (stalls where they occur)
};

struct TraceCounts {
    uint64_t tb_executions = 0;
    uint64_t instructions = 0, nops = 0, loads = 0, stores = 0, branches = 0;
    uint64_t multiplies = 0, int_multiplies = 0, fp_multiplies = 0, divides = 0, hilo_moves = 0;
    uint64_t cycles = 0, stall_cycles = 0;
    uint64_t translations = 0, retranslations = 0;
    uint64_t scopes = 0; // completed begin..end pairs
    std::map<std::string, SymbolCounts> per_symbol;
};

class TraceAnalyzer {
public:
    explicit TraceAnalyzer(const r3000::CostModel &model, std::string begin_marker = "xc_mark_begin",
                           std::string end_marker = "xc_mark_end");
    // Feeds any piece of the log; lines may be split across calls.
    void feed(std::string_view chunk);
    // Ends the log; throws Error if it was malformed (execution of an unknown TB, unbalanced
    // markers, lines that are not log records).
    TraceCounts finish();

private:
    struct Block {
        std::string symbol;
        std::vector<r3000::Insn> insns;
        uint64_t instructions = 0, nops = 0, loads = 0, stores = 0, branches = 0;
        uint64_t int_mults = 0, fp_mults = 0, divides = 0, hilo = 0;
        bool interlocks = false;
        uint64_t executions = 0; // inside the markers
        uint64_t cycles = 0;     // the model's cycles over those executions
    };
    struct Key {
        uint32_t pc, flags, cflags;
        bool operator==(const Key &o) const { return pc == o.pc && flags == o.flags && cflags == o.cflags; }
    };
    struct KeyHash {
        size_t operator()(const Key &k) const
        {
            return (size_t(k.pc) * 0x9E3779B97F4A7C15ull) ^ (size_t(k.flags) << 17) ^ size_t(k.cflags);
        }
    };
    void line(std::string_view text);
    void close_block();
    void execute(const Key &key, std::string_view symbol);

    r3000::Pipeline pipeline_;
    std::string begin_, end_;
    std::string partial_;
    std::vector<Block> blocks_;
    std::unordered_map<uint32_t, size_t> pending_; // pc -> block translated, not yet executed
    std::unordered_map<Key, size_t, KeyHash> bound_;
    bool in_block_ = false;
    uint32_t block_pc_ = 0;
    Block current_;
    bool in_scope_ = false;
    TraceCounts counts_;
    uint64_t line_number_ = 0;
    std::vector<std::string> strange_; // unrecognised lines (first few), for the error
    uint64_t strange_count_ = 0;
};

// The whole log at once (tests).
TraceCounts analyze_trace(std::string_view log, const r3000::CostModel &model);

} // namespace vsh
