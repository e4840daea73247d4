// r3000_model.cpp - instruction classes and cycle accounting of the R3000 + R3010 cost model (r3000_model.hpp).
#include "mips/r3000_model.hpp"

#include <algorithm>
#include <array>

namespace vsh::r3000 {
namespace {

bool one_of(std::string_view m, std::initializer_list<std::string_view> set)
{
    return std::find(set.begin(), set.end(), m) != set.end();
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends_with(std::string_view s, std::string_view p)
{
    return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

// The FP registers named in the operands, in order ("$f12" or "f12").
std::array<uint8_t, 3> fp_operands(std::string_view ops, int &count)
{
    std::array<uint8_t, 3> regs{no_reg, no_reg, no_reg};
    count = 0;
    for (size_t i = 0; i < ops.size() && count < 3; ++i) {
        const bool at_token = i == 0 || ops[i - 1] == ',' || ops[i - 1] == '$' || ops[i - 1] == ' ' || ops[i - 1] == '(';
        if (ops[i] != 'f' || !at_token || i + 1 >= ops.size() || ops[i + 1] < '0' || ops[i + 1] > '9')
            continue;
        unsigned v = 0;
        size_t j = i + 1;
        while (j < ops.size() && ops[j] >= '0' && ops[j] <= '9')
            v = v * 10 + unsigned(ops[j++] - '0');
        if (v < 32)
            regs[size_t(count++)] = uint8_t(v);
        i = j - 1;
    }
    return regs;
}

} // namespace

Insn decode(std::string_view m, std::string_view ops)
{
    Insn i;
    if (m == "nop" || m == "ssnop")
        i.kind = Kind::nop;
    else if (one_of(m, {"lb", "lbu", "lh", "lhu", "lw", "lwl", "lwr"}))
        i.kind = Kind::load;
    else if (one_of(m, {"sb", "sh", "sw", "swl", "swr"}))
        i.kind = Kind::store;
    else if (one_of(m, {"mult", "multu", "mul", "madd", "maddu", "msub", "msubu"}))
        i.kind = Kind::mult;
    else if (one_of(m, {"div", "divu"}))
        i.kind = Kind::div;
    else if (one_of(m, {"mfhi", "mflo"}))
        i.kind = Kind::mfhilo;
    else if (one_of(m, {"mthi", "mtlo"}))
        i.kind = Kind::mthilo;
    else if (one_of(m, {"bc1t", "bc1f", "bc1tl", "bc1fl"}))
        i.kind = Kind::fp_branch;
    else if (one_of(m, {"b", "bal", "j", "jal", "jr", "jalr", "beq", "bne", "beqz", "bnez", "bgez", "bgtz", "blez",
                        "bltz", "bltzal", "bgezal", "beqzl", "bnezl", "beql", "bnel"}))
        i.kind = Kind::branch;
    else if (one_of(m, {"lwc1", "ldc1"}))
        i.kind = Kind::fp_load;
    else if (one_of(m, {"swc1", "sdc1"}))
        i.kind = Kind::fp_store;
    else if (one_of(m, {"mfc1", "mtc1", "cfc1", "ctc1"}))
        i.kind = Kind::fp_xfer;
    else if (starts_with(m, "c.") && (ends_with(m, ".s") || ends_with(m, ".d")))
        i.kind = Kind::fp_cmp;
    else if (starts_with(m, "cvt."))
        i.kind = Kind::fp_cvt;
    else if (one_of(m, {"add.s", "add.d", "sub.s", "sub.d"}))
        i.kind = Kind::fp_add;
    else if (one_of(m, {"mul.s", "mul.d"}))
        i.kind = Kind::fp_mul;
    else if (one_of(m, {"div.s", "div.d"}))
        i.kind = Kind::fp_div;
    else if (one_of(m, {"mov.s", "mov.d", "neg.s", "neg.d", "abs.s", "abs.d"}))
        i.kind = Kind::fp_move;
    i.double_precision = ends_with(m, ".d");

    int n = 0;
    const auto regs = fp_operands(ops, n);
    switch (i.kind) {
    case Kind::fp_add:
    case Kind::fp_mul:
    case Kind::fp_div:
    case Kind::fp_move:
    case Kind::fp_cvt: // fd, fs[, ft]
        i.fp_dst = regs[0];
        i.fp_src[0] = regs[1];
        i.fp_src[1] = regs[2];
        break;
    case Kind::fp_cmp: // fs, ft
    case Kind::fp_store: // ft, offset(base)
        i.fp_src[0] = regs[0];
        i.fp_src[1] = regs[1];
        break;
    case Kind::fp_load:
        i.fp_dst = regs[0];
        break;
    case Kind::fp_xfer: // mfc1 rt, fs reads fs; mtc1 rt, fs writes it (cfc1/ctc1 name no FP register)
        if (m == "mfc1")
            i.fp_src[0] = regs[0];
        else if (m == "mtc1")
            i.fp_dst = regs[0];
        break;
    default:
        break;
    }
    return i;
}

bool interlocks(const Insn &i)
{
    switch (i.kind) {
    case Kind::alu:
    case Kind::nop:
    case Kind::load:
    case Kind::store:
    case Kind::branch:
        return false;
    default:
        return true;
    }
}

void Pipeline::wait_until(uint64_t t)
{
    if (t > now_) {
        stalls_ += t - now_;
        now_ = t;
    }
}

int Pipeline::fp_latency(const Insn &i) const
{
    switch (i.kind) {
    case Kind::fp_add:
    case Kind::fp_cmp: return m_.fp_add_latency;
    case Kind::fp_mul: return i.double_precision ? m_.fp_mul_double_latency : m_.fp_mul_single_latency;
    case Kind::fp_div: return i.double_precision ? m_.fp_div_double_latency : m_.fp_div_single_latency;
    case Kind::fp_move: return m_.fp_move_latency;
    case Kind::fp_cvt: return m_.fp_cvt_latency;
    default: return 1; // loads and transfers: ready for the next instruction
    }
}

void Pipeline::execute(const Insn &i)
{
    switch (i.kind) {
    case Kind::mult:
    case Kind::div:
        wait_until(mdu_free_);
        hilo_ready_ = mdu_free_ = now_ + uint64_t(i.kind == Kind::mult ? m_.mult_latency : m_.div_latency);
        break;
    case Kind::mfhilo:
        wait_until(hilo_ready_);
        break;
    case Kind::mthilo:
        wait_until(mdu_free_);
        break;
    case Kind::fp_branch:
        wait_until(fcc_ready_);
        break;
    default:
        break;
    }
    for (uint8_t r : i.fp_src)
        if (r != no_reg)
            wait_until(fp_ready_[r]);
    if (i.kind == Kind::fp_cmp)
        fcc_ready_ = now_ + uint64_t(fp_latency(i));
    if (i.fp_dst != no_reg)
        fp_ready_[i.fp_dst] = now_ + uint64_t(fp_latency(i));
    now_ += 1;
}

const char *const *assumptions()
{
    static const char *const list[] = {
        "one cycle per instruction issued, nops and delay-slot instructions included",
        "MIPS I load delay slots are filled by the compiler and never interlock",
        "MULT/MULTU: HI/LO ready 12 cycles after issue, MFLO/MFHI interlock; DIV/DIVU 35; the unit is busy meanwhile",
        "R3010: add/sub/compare 2, mul.s 4, mul.d 5, div.s 12, div.d 19, mov/neg/abs 1, cvt 1 cycles, interlocked",
        "instruction fetch never misses; stores never stall the 4-entry write buffer",
        "'core' cycles charge no data-cache miss; '+misses' adds the miss penalty per miss of the cache simulator "
        "(64 KiB direct-mapped, 4 B lines, write-through no-allocate, cold, naive placement); '+stream' instead "
        "assumes one miss per streamed input word and none for tables",
        nullptr};
    return list;
}

} // namespace vsh::r3000
