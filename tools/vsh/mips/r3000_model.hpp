// r3000_model.hpp - the R3000 (+ R3010 FPU) cost model: which instruction is what, what it costs, in one place.
//
// The model, applied to the dynamic instruction stream of a qemu trace in execution order:
//
//   issue      every instruction takes one cycle, nops and branch-delay-slot instructions included.
//              MIPS I loads have one delay slot that is NOT interlocked: the compiler fills it (often
//              with a nop), so a load never stalls here and the nop is already in the count.
//   MULT/MULTU HI/LO ready 12 cycles after issue (gcc config/mips/3000.md, r3k_imul); MFLO/MFHI
//              interlock (stall) until then; the multiply/divide unit is busy for those 12 cycles,
//              so a second MULT or DIV waits for it.
//   DIV/DIVU   the same with 35 cycles (r3k_idiv).  (MIPS32's MUL, MADD... are counted as
//              multiplications and costed like MULT; MIPS I code has none.)
//   R3010 FPU  result latency, interlocked on the consumer (3000.md): add/sub/compare 2, mul.s 4,
//              mul.d 5, div.s 12, div.d 19, mov/neg/abs 1, cvt 1 (generic.md: 3000.md sets none);
//              bc1t/bc1f wait for the last compare.  FP loads and moves to/from the FPU are ready
//              for the next instruction (their delay slot is compiler-filled like integer loads).
//   caches     instruction fetch never misses (every kernel is well under 1 KiB).  Every data-cache
//              miss costs `miss_penalty` cycles (a stated parameter: R3000 boards took a few to ~10).
//              The misses per voxel come from issue 8's cache simulator (cacheprof.hpp), replaying
//              each kernel's exact loads and stores through the R3000 port's cache (64 KiB direct-
//              mapped, 4-byte lines, write-through, no write-allocate), cold at the start; "naive"
//              placement (regions back to back) is the headline, "aligned" is reported beside it,
//              and "shipped", the R3000 demo firmware's own carving by port/vsh_placement.h (the
//              aligned rule translated in set space, so its misses equal aligned's).
//              Without the simulator (--no-cache-sim) the estimate is one miss per word of voxel
//              input streamed in (one-word lines: each new input word misses once), table and
//              material lookups assumed to hit.  Stores go through the write buffer (4 entries) and
//              are assumed never to stall it: a store that misses a no-allocate cache costs nothing.
//   core       "core" cycles are the trace through this model with no miss at all.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace vsh::r3000 {

// What the model and the counters need to know about one instruction.
enum class Kind : uint8_t {
    alu,       // anything else: one cycle
    nop,
    load,      // lb lbu lh lhu lw lwl lwr
    store,     // sb sh sw swl swr
    branch,    // conditional and unconditional branches and jumps, calls, returns
    mult,      // mult multu (MIPS I); mul madd maddu msub msubu (MIPS32, counted the same)
    div,       // div divu
    mfhilo,    // mfhi mflo: wait for HI/LO
    mthilo,    // mthi mtlo
    fp_load,   // lwc1 ldc1
    fp_store,  // swc1 sdc1
    fp_xfer,   // mfc1 mtc1 cfc1 ctc1
    fp_add,    // add sub (.s .d)
    fp_mul,    // mul.s mul.d
    fp_div,    // div.s div.d
    fp_cmp,    // c.cond.fmt
    fp_move,   // mov neg abs
    fp_cvt,    // cvt.*.*
    fp_branch, // bc1t bc1f
};

constexpr uint8_t no_reg = 0xFF;

struct Insn {
    Kind kind = Kind::alu;
    bool double_precision = false;
    uint8_t fp_dst = no_reg;              // FP register written (even register of a pair for .d)
    uint8_t fp_src[2] = {no_reg, no_reg}; // FP registers read
};

// Decodes a disassembled instruction (objdump's or qemu's spelling: "mult", "mul.s", operands
// "$f2,$f10,$f0" or "f2,f10,f0").
Insn decode(std::string_view mnemonic, std::string_view operands);

// A multiplication for the counts: integer (mult, multu, mul, madd...) or FP (mul.s, mul.d).
inline bool is_multiply(const Insn &i) { return i.kind == Kind::mult || i.kind == Kind::fp_mul; }
inline bool is_divide(const Insn &i) { return i.kind == Kind::div || i.kind == Kind::fp_div; }
inline bool is_load(const Insn &i) { return i.kind == Kind::load || i.kind == Kind::fp_load; }
inline bool is_store(const Insn &i) { return i.kind == Kind::store || i.kind == Kind::fp_store; }
// True if the instruction can stall or make a later one stall: blocks without any are costed in bulk.
bool interlocks(const Insn &i);

// The documented constants above; the miss penalty is a parameter of the run.
struct CostModel {
    int mult_latency = 12;
    int div_latency = 35;
    int fp_add_latency = 2;
    int fp_mul_single_latency = 4;
    int fp_mul_double_latency = 5;
    int fp_div_single_latency = 12;
    int fp_div_double_latency = 19;
    int fp_move_latency = 1;
    int fp_cvt_latency = 1;
    int miss_penalty = 6; // cycles per data-cache miss (a stated assumption; see above)
    int refill_word = 1;  // further cycles per word of a multi-word block refill (also an assumption)
    double clock_mhz = 40.0;
};

// Cycle accounting over an instruction stream, in order; keeps the HI/LO and FPU scoreboard across
// calls, so a MULT at the end of one translation block and its MFLO in the next cost what they cost.
class Pipeline {
public:
    explicit Pipeline(const CostModel &model) : m_(model) {}
    void execute(const Insn &insn);
    // n instructions that cannot stall (see interlocks()).
    void execute_plain(uint64_t n) { now_ += n; }
    uint64_t cycles() const { return now_; }
    uint64_t stall_cycles() const { return stalls_; }

private:
    void wait_until(uint64_t t);
    int fp_latency(const Insn &i) const;
    const CostModel &m_;
    uint64_t now_ = 0;       // the cycle the next instruction would issue in
    uint64_t stalls_ = 0;
    uint64_t hilo_ready_ = 0; // MFLO/MFHI may issue from this cycle
    uint64_t mdu_free_ = 0;   // the next MULT/DIV may issue from this cycle
    uint64_t fcc_ready_ = 0;
    uint64_t fp_ready_[32] = {};
};

// Core cycles per voxel plus its data-cache misses per voxel at the model's penalty.
inline double with_misses(double core_cycles_per_voxel, double misses_per_voxel, const CostModel &m)
{
    return core_cycles_per_voxel + misses_per_voxel * m.miss_penalty;
}

// Cycles of one line fill of `line_bytes`: the first word after miss_penalty, each further word
// refill_word later (16-byte lines: miss_penalty + 3 x refill_word).
inline double fill_penalty(uint32_t line_bytes, const CostModel &m)
{
    return m.miss_penalty + (line_bytes > 4 ? double(line_bytes / 4 - 1) * m.refill_word : 0.0);
}

// The model's assumptions, one sentence each, for the printed notes and the JSON.
const char *const *assumptions();

} // namespace vsh::r3000
