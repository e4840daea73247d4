// mips_trace.cpp - streaming parser of qemu's in_asm/exec log, per-TB counts and the cost model in execution order.
#include "mips/mips_trace.hpp"

#include <cctype>
#include <cstdio>

#include "base/error.hpp"

namespace vsh {
namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

std::string hex32(uint32_t v)
{
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%08x", v);
    return buf;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

// Parses hex digits (an optional 0x first); returns false if there are none or too many.
bool parse_hex(std::string_view s, uint64_t &out)
{
    if (starts_with(s, "0x"))
        s.remove_prefix(2);
    if (s.empty() || s.size() > 16)
        return false;
    uint64_t v = 0;
    for (char c : s) {
        unsigned d;
        if (c >= '0' && c <= '9')
            d = unsigned(c - '0');
        else if (c >= 'a' && c <= 'f')
            d = unsigned(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F')
            d = unsigned(c - 'A' + 10);
        else
            return false;
        v = v << 4 | d;
    }
    out = v;
    return true;
}

} // namespace

TraceAnalyzer::TraceAnalyzer(const r3000::CostModel &model, std::string begin_marker, std::string end_marker)
    : pipeline_(model), begin_(std::move(begin_marker)), end_(std::move(end_marker))
{
}

void TraceAnalyzer::feed(std::string_view chunk)
{
    while (!chunk.empty()) {
        const size_t nl = chunk.find('\n');
        if (nl == std::string_view::npos) {
            partial_.append(chunk);
            return;
        }
        if (partial_.empty()) {
            line(chunk.substr(0, nl));
        } else {
            partial_.append(chunk.substr(0, nl));
            line(partial_);
            partial_.clear();
        }
        chunk.remove_prefix(nl + 1);
    }
}

void TraceAnalyzer::close_block()
{
    if (!in_block_)
        return;
    in_block_ = false;
    blocks_.push_back(std::move(current_));
    current_ = Block{};
    pending_[block_pc_] = blocks_.size() - 1;
    ++counts_.translations;
}

void TraceAnalyzer::line(std::string_view text)
{
    ++line_number_;
    if (starts_with(text, "Trace ")) {
        close_block();
        const size_t open = text.find('['), close = text.find(']');
        if (open == std::string_view::npos || close == std::string_view::npos || close < open)
            throw Error("qemu log", "line " + std::to_string(line_number_) + ": malformed Trace record");
        std::string_view fields = text.substr(open + 1, close - open - 1);
        uint64_t v[4] = {};
        for (int f = 0; f < 4; ++f) {
            const size_t slash = fields.find('/');
            const std::string_view field = fields.substr(0, slash);
            if (!parse_hex(field, v[f]) || (f < 3 && slash == std::string_view::npos))
                throw Error("qemu log", "line " + std::to_string(line_number_) + ": malformed Trace fields");
            fields = slash == std::string_view::npos ? std::string_view{} : fields.substr(slash + 1);
        }
        execute(Key{uint32_t(v[1]), uint32_t(v[2]), uint32_t(v[3])}, trim(text.substr(close + 1)));
        return;
    }
    if (starts_with(text, "IN:")) {
        close_block();
        in_block_ = true;
        current_ = Block{};
        current_.symbol = std::string(trim(text.substr(3)));
        block_pc_ = 0;
        return;
    }
    if (in_block_ && starts_with(text, "0x")) {
        // "0x00401b98:  addu\tt1,a0,a3"
        const size_t colon = text.find(':');
        uint64_t pc = 0;
        if (colon == std::string_view::npos || !parse_hex(text.substr(0, colon), pc))
            throw Error("qemu log", "line " + std::to_string(line_number_) + ": malformed instruction line");
        const std::string_view rest = trim(text.substr(colon + 1));
        const size_t gap = rest.find_first_of(" \t");
        const std::string_view mnemonic = rest.substr(0, gap);
        const std::string_view operands = gap == std::string_view::npos ? std::string_view{} : trim(rest.substr(gap));
        if (current_.insns.empty())
            block_pc_ = uint32_t(pc);
        const r3000::Insn insn = r3000::decode(mnemonic, operands);
        Block &b = current_;
        b.insns.push_back(insn);
        ++b.instructions;
        b.nops += insn.kind == r3000::Kind::nop;
        b.loads += r3000::is_load(insn);
        b.stores += r3000::is_store(insn);
        b.branches += insn.kind == r3000::Kind::branch || insn.kind == r3000::Kind::fp_branch;
        b.int_mults += insn.kind == r3000::Kind::mult;
        b.fp_mults += insn.kind == r3000::Kind::fp_mul;
        b.divides += r3000::is_divide(insn);
        b.hilo += insn.kind == r3000::Kind::mfhilo;
        b.interlocks = b.interlocks || r3000::interlocks(insn);
        return;
    }
    const std::string_view t = trim(text);
    if (t.empty()) {
        close_block();
        return;
    }
    if (starts_with(t, "----------------"))
        return;
    ++strange_count_;
    if (strange_.size() < 5)
        strange_.emplace_back(t.substr(0, 200));
}

void TraceAnalyzer::execute(const Key &key, std::string_view symbol)
{
    size_t index;
    if (auto p = pending_.find(key.pc); p != pending_.end()) {
        index = p->second;
        pending_.erase(p);
        auto [it, fresh] = bound_.insert_or_assign(key, index);
        (void)it;
        if (!fresh)
            ++counts_.retranslations;
    } else if (auto b = bound_.find(key); b != bound_.end()) {
        index = b->second;
    } else {
        throw Error("qemu log", "line " + std::to_string(line_number_) + ": TB at pc " + hex32(key.pc)
                                    + " executed but never translated in the log (was -d in_asm given?)");
    }
    if (symbol == begin_) {
        if (in_scope_)
            throw Error("qemu log", begin_ + " reached twice without " + end_);
        in_scope_ = true;
        return;
    }
    if (symbol == end_) {
        if (!in_scope_)
            throw Error("qemu log", end_ + " reached without " + begin_);
        in_scope_ = false;
        ++counts_.scopes;
        return;
    }
    if (!in_scope_)
        return;
    // Counts are per block times its executions (summed in finish()); only the cost model needs
    // the order.
    Block &b = blocks_[index];
    ++b.executions;
    const uint64_t before = pipeline_.cycles();
    if (b.interlocks) {
        for (const r3000::Insn &insn : b.insns)
            pipeline_.execute(insn);
    } else {
        pipeline_.execute_plain(b.instructions);
    }
    b.cycles += pipeline_.cycles() - before;
}

TraceCounts TraceAnalyzer::finish()
{
    if (!partial_.empty()) {
        const std::string last = std::move(partial_);
        partial_.clear();
        line(last);
    }
    close_block();
    if (strange_count_) {
        std::string what = std::to_string(strange_count_) + " line(s) that are not qemu log records, e.g.:";
        for (const std::string &s : strange_)
            what += "\n    " + s;
        throw Error("qemu log", what);
    }
    if (in_scope_)
        throw Error("qemu log", "ended inside " + begin_ + " .. " + end_ + " (the program stopped early?)");
    if (counts_.scopes == 0)
        throw Error("qemu log", "no " + begin_ + " .. " + end_ + " pair: nothing was measured "
                                "(markers outside -dfilter, or the runner failed before them)");
    TraceCounts &c = counts_;
    for (const Block &b : blocks_) {
        const uint64_t n = b.executions;
        if (n == 0)
            continue;
        c.tb_executions += n;
        c.instructions += n * b.instructions;
        c.nops += n * b.nops;
        c.loads += n * b.loads;
        c.stores += n * b.stores;
        c.branches += n * b.branches;
        c.int_multiplies += n * b.int_mults;
        c.fp_multiplies += n * b.fp_mults;
        c.multiplies += n * (b.int_mults + b.fp_mults);
        c.divides += n * b.divides;
        c.hilo_moves += n * b.hilo;
        SymbolCounts &s = c.per_symbol[b.symbol];
        s.executions += n;
        s.instructions += n * b.instructions;
        s.multiplies += n * (b.int_mults + b.fp_mults);
        s.cycles += b.cycles;
    }
    c.cycles = pipeline_.cycles();
    c.stall_cycles = pipeline_.stall_cycles();
    return c;
}

TraceCounts analyze_trace(std::string_view log, const r3000::CostModel &model)
{
    TraceAnalyzer a(model);
    a.feed(log);
    return a.finish();
}

} // namespace vsh
