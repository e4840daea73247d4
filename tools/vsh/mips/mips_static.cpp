// mips_static.cpp - objdump parsing, basic blocks, loops as nested strongly connected components, per-iteration multiply counts.
#include "mips/mips_static.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "base/error.hpp"
#include "mips/crosscheck_process.hpp"
#include "mips/r3000_model.hpp"

namespace vsh {
namespace {

struct Ins {
    uint32_t addr = 0;
    std::string mnemonic, operands;
    std::string reloc; // symbol of an R_MIPS_26 relocation on this instruction
    r3000::Insn insn;
};

enum class Flow { none, conditional, jump, call, exit };

Flow flow_of(const std::string &m)
{
    static const std::set<std::string> cond = {"beq", "bne", "beqz", "bnez", "bgez", "bgtz", "blez", "bltz",
                                                "bc1t", "bc1f", "beql", "bnel", "beqzl", "bnezl"};
    if (cond.count(m))
        return Flow::conditional;
    if (m == "b" || m == "j")
        return Flow::jump;
    if (m == "jal" || m == "bal" || m == "jalr" || m == "bgezal" || m == "bltzal")
        return Flow::call;
    if (m == "jr")
        return Flow::exit;
    return Flow::none;
}

std::vector<std::string> split_operands(const std::string &ops)
{
    std::vector<std::string> out;
    std::string cur;
    for (char c : ops) {
        if (c == ',') {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty())
        out.push_back(cur);
    for (std::string &s : out) {
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
            s.erase(s.begin());
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
            s.pop_back();
    }
    return out;
}

// The branch target address: the hex number before " <sym+off>" in the last operand.
std::optional<uint32_t> branch_target(const std::string &ops)
{
    const auto parts = split_operands(ops);
    if (parts.empty())
        return std::nullopt;
    const std::string &last = parts.back();
    const size_t lt = last.find(' ');
    const std::string num = last.substr(0, lt);
    if (num.empty() || !std::all_of(num.begin(), num.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); }))
        return std::nullopt;
    return uint32_t(std::stoul(num, nullptr, 16));
}

// The general register an instruction writes, if it is the kind whose first operand is one.
std::optional<std::string> gpr_written(const Ins &i)
{
    using r3000::Kind;
    switch (i.insn.kind) {
    case Kind::alu:
    case Kind::load:
    case Kind::mfhilo:
        break;
    case Kind::fp_xfer:
        if (i.mnemonic == "mfc1" || i.mnemonic == "cfc1")
            break;
        return std::nullopt;
    default:
        return std::nullopt;
    }
    const auto parts = split_operands(i.operands);
    if (parts.empty())
        return std::nullopt;
    return parts[0];
}

std::optional<int64_t> parse_int(const std::string &s)
{
    if (s.empty())
        return std::nullopt;
    try {
        size_t used = 0;
        const long long v = std::stoll(s, &used, 0);
        if (used != s.size())
            return std::nullopt;
        return int64_t(v);
    } catch (const std::exception &) {
        return std::nullopt;
    }
}

// The constant an instruction loads into its destination, if it is `li r,imm`, `move r,zero`,
// `addiu r,zero,imm` or `ori r,zero,imm`.
std::optional<int64_t> constant_loaded(const Ins &i)
{
    const auto p = split_operands(i.operands);
    if (i.mnemonic == "li" && p.size() == 2)
        return parse_int(p[1]);
    if (i.mnemonic == "move" && p.size() == 2 && p[1] == "zero")
        return 0;
    if ((i.mnemonic == "addiu" || i.mnemonic == "ori" || i.mnemonic == "addi") && p.size() == 3 && p[1] == "zero")
        return parse_int(p[2]);
    return std::nullopt;
}

struct Block {
    size_t first = 0, end = 0; // instruction indices [first, end)
    std::vector<size_t> succ, pred;
    uint64_t mults = 0;
};

// A loop is a strongly connected set of blocks.  Its entries are the blocks entered from outside
// it; its back edges lead from inside to an entry.  gcc's rotated loops can have two entries (the
// first iteration jumps past the top), so this is not only the natural loop of a dominating header.
struct Loop {
    std::set<size_t> body, entries;
    std::set<std::pair<size_t, size_t>> back_edges;
    int parent = -1;
    int depth = 0;
};

class FunctionAnalysis {
public:
    FunctionAnalysis(const std::string &name, const std::vector<Ins> &ins) : name_(name), ins_(ins)
    {
        build_blocks();
        dominators();
        find_loops();
    }

    std::vector<StaticLoop> loops()
    {
        std::vector<StaticLoop> out;
        std::vector<size_t> order(loops_.size());
        for (size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
            if (loops_[a].depth != loops_[b].depth)
                return loops_[a].depth < loops_[b].depth;
            return *loops_[a].body.begin() < *loops_[b].body.begin();
        });
        std::map<int, int> position; // loops_ index -> index in `out`
        for (size_t i = 0; i < order.size(); ++i)
            position[int(order[i])] = int(i);
        for (size_t li : order) {
            StaticLoop s;
            s.function = name_;
            s.depth = loops_[li].depth;
            s.parent = loops_[li].parent < 0 ? -1 : position[loops_[li].parent];
            uint32_t lo = UINT32_MAX, hi = 0;
            for (size_t b : loops_[li].body) {
                lo = std::min(lo, ins_[blocks_[b].first].addr);
                hi = std::max(hi, ins_[blocks_[b].end - 1].addr);
            }
            s.head = lo;
            s.last = hi;
            s.own_mults = own_mults(li);
            s.trips = trip_count(li);
            const auto range = per_iteration(li);
            s.known = range.has_value();
            if (range) {
                s.min_mults = range->first;
                s.max_mults = range->second;
            }
            out.push_back(s);
        }
        return out;
    }

private:
    using Range = std::pair<uint64_t, uint64_t>;

    void build_blocks()
    {
        std::map<uint32_t, size_t> index_of;
        for (size_t i = 0; i < ins_.size(); ++i)
            index_of[ins_[i].addr] = i;
        std::set<size_t> leaders = {0};
        for (size_t i = 0; i < ins_.size(); ++i) {
            const Flow f = flow_of(ins_[i].mnemonic);
            if (f == Flow::none)
                continue;
            if (i + 2 < ins_.size())
                leaders.insert(i + 2);
            if (f == Flow::conditional || f == Flow::jump) {
                const auto t = branch_target(ins_[i].operands);
                if (t && index_of.count(*t))
                    leaders.insert(index_of[*t]);
            }
        }
        std::vector<size_t> starts(leaders.begin(), leaders.end());
        for (size_t k = 0; k < starts.size(); ++k) {
            Block b;
            b.first = starts[k];
            b.end = k + 1 < starts.size() ? starts[k + 1] : ins_.size();
            for (size_t i = b.first; i < b.end; ++i)
                b.mults += r3000::is_multiply(ins_[i].insn);
            block_of_[b.first] = blocks_.size();
            blocks_.push_back(b);
        }
        for (size_t k = 0; k < blocks_.size(); ++k) {
            Block &b = blocks_[k];
            const size_t last_branch = b.end >= b.first + 2 ? b.end - 2 : b.first;
            const Flow f = b.end >= b.first + 2 ? flow_of(ins_[last_branch].mnemonic) : Flow::none;
            auto add = [&](size_t to) {
                if (std::find(b.succ.begin(), b.succ.end(), to) == b.succ.end())
                    b.succ.push_back(to);
            };
            const bool has_next = k + 1 < blocks_.size();
            if (f == Flow::conditional || f == Flow::jump) {
                const auto t = branch_target(ins_[last_branch].operands);
                if (t && index_of.count(*t) && block_of_.count(index_of[*t]))
                    add(block_of_[index_of[*t]]);
                if (f == Flow::conditional && has_next)
                    add(k + 1);
            } else if (f == Flow::call || f == Flow::none) {
                if (has_next)
                    add(k + 1);
            }
        }
        for (size_t k = 0; k < blocks_.size(); ++k)
            for (size_t s : blocks_[k].succ)
                blocks_[s].pred.push_back(k);
    }

    void dominators()
    {
        const size_t n = blocks_.size();
        reachable_.assign(n, false);
        std::vector<size_t> stack = {0};
        while (!stack.empty()) {
            const size_t b = stack.back();
            stack.pop_back();
            if (reachable_[b])
                continue;
            reachable_[b] = true;
            for (size_t s : blocks_[b].succ)
                stack.push_back(s);
        }
        std::set<size_t> all;
        for (size_t b = 0; b < n; ++b)
            if (reachable_[b])
                all.insert(b);
        dom_.assign(n, all);
        dom_[0] = {0};
        for (bool changed = true; changed;) {
            changed = false;
            for (size_t b = 1; b < n; ++b) {
                if (!reachable_[b])
                    continue;
                std::set<size_t> d;
                bool first = true;
                for (size_t p : blocks_[b].pred) {
                    if (!reachable_[p])
                        continue;
                    if (first) {
                        d = dom_[p];
                        first = false;
                    } else {
                        std::set<size_t> meet;
                        std::set_intersection(d.begin(), d.end(), dom_[p].begin(), dom_[p].end(),
                                              std::inserter(meet, meet.begin()));
                        d = std::move(meet);
                    }
                }
                d.insert(b);
                if (d != dom_[b]) {
                    dom_[b] = std::move(d);
                    changed = true;
                }
            }
        }
    }

    bool dominates(size_t a, size_t b) const { return reachable_[b] && dom_[b].count(a) != 0; }

    // The immediate dominator: the dominator (other than b) that every other dominator dominates.
    std::optional<size_t> idom(size_t b) const
    {
        for (size_t d : dom_[b]) {
            if (d == b)
                continue;
            bool ok = true;
            for (size_t e : dom_[b])
                if (e != b && e != d && !dominates(e, d))
                    ok = false;
            if (ok)
                return d;
        }
        return std::nullopt;
    }

    using EdgeSet = std::set<std::pair<size_t, size_t>>;

    // Tarjan's strongly connected components of the blocks in `nodes`, ignoring `removed` edges.
    std::vector<std::vector<size_t>> components(const std::set<size_t> &nodes, const EdgeSet &removed) const
    {
        std::map<size_t, size_t> index, low;
        std::vector<size_t> stack;
        std::set<size_t> on_stack;
        std::vector<std::vector<size_t>> out;
        size_t counter = 0;
        // Iterative DFS: (node, next successor position).
        for (size_t root : nodes) {
            if (index.count(root))
                continue;
            std::vector<std::pair<size_t, size_t>> work = {{root, 0}};
            index[root] = low[root] = counter++;
            stack.push_back(root);
            on_stack.insert(root);
            while (!work.empty()) {
                auto &[v, pos] = work.back();
                const auto &succ = blocks_[v].succ;
                if (pos < succ.size()) {
                    const size_t w = succ[pos++];
                    if (!nodes.count(w) || removed.count({v, w}))
                        continue;
                    if (!index.count(w)) {
                        index[w] = low[w] = counter++;
                        stack.push_back(w);
                        on_stack.insert(w);
                        work.push_back({w, 0});
                    } else if (on_stack.count(w)) {
                        low[v] = std::min(low[v], index[w]);
                    }
                    continue;
                }
                const size_t done = v;
                work.pop_back();
                if (!work.empty())
                    low[work.back().first] = std::min(low[work.back().first], low[done]);
                if (low[done] == index[done]) {
                    std::vector<size_t> comp;
                    size_t x;
                    do {
                        x = stack.back();
                        stack.pop_back();
                        on_stack.erase(x);
                        comp.push_back(x);
                    } while (x != done);
                    out.push_back(comp);
                }
            }
        }
        return out;
    }

    void decompose(const std::set<size_t> &nodes, const EdgeSet &removed, int parent, int depth)
    {
        for (const auto &comp : components(nodes, removed)) {
            Loop l;
            l.body.insert(comp.begin(), comp.end());
            const bool self_loop = comp.size() == 1
                && std::find(blocks_[comp[0]].succ.begin(), blocks_[comp[0]].succ.end(), comp[0]) != blocks_[comp[0]].succ.end()
                && !removed.count({comp[0], comp[0]});
            if (comp.size() == 1 && !self_loop)
                continue;
            for (size_t v : l.body) {
                if (v == 0)
                    l.entries.insert(v);
                for (size_t p : blocks_[v].pred)
                    if (reachable_[p] && !l.body.count(p))
                        l.entries.insert(v);
            }
            if (l.entries.empty()) // entered only through edges removed at an outer level
                l.entries.insert(*l.body.begin());
            // Back edges retreat (in address) to an entry; a forward edge from one entry into
            // another (the rotated loop's first-iteration shortcut) is not one.
            for (int pass = 0; pass < 2 && l.back_edges.empty(); ++pass)
                for (size_t u : l.body)
                    for (size_t v : blocks_[u].succ)
                        if (l.entries.count(v) && l.body.count(v) && !removed.count({u, v})
                            && (pass == 1 || blocks_[v].first <= blocks_[u].first))
                            l.back_edges.insert({u, v});
            l.parent = parent;
            l.depth = depth;
            const size_t me = loops_.size();
            loops_.push_back(l);
            EdgeSet inner = removed;
            inner.insert(l.back_edges.begin(), l.back_edges.end());
            decompose(loops_[me].body, inner, int(me), depth + 1);
        }
    }

    void find_loops()
    {
        std::set<size_t> all;
        for (size_t b = 0; b < blocks_.size(); ++b)
            if (reachable_[b])
                all.insert(b);
        decompose(all, {}, -1, 0);
    }

    std::vector<size_t> children(size_t li) const
    {
        std::vector<size_t> out;
        for (size_t c = 0; c < loops_.size(); ++c)
            if (loops_[c].parent == int(li))
                out.push_back(c);
        return out;
    }

    uint64_t own_mults(size_t li) const
    {
        std::set<size_t> inner;
        for (size_t c : children(li))
            inner.insert(loops_[c].body.begin(), loops_[c].body.end());
        uint64_t m = 0;
        for (size_t b : loops_[li].body)
            if (!inner.count(b))
                m += blocks_[b].mults;
        return m;
    }

    // The constant reg holds on entering the loop: along every edge into it from outside, the
    // last write before it (in that predecessor, else up its dominator tree) must load the same
    // constant.
    std::optional<int64_t> entry_constant(size_t li, const std::string &reg) const
    {
        if (reg == "zero")
            return 0;
        const Loop &l = loops_[li];
        std::optional<int64_t> value;
        for (size_t e : l.entries)
            for (size_t p : blocks_[e].pred) {
                if (!reachable_[p] || l.body.count(p))
                    continue;
                const Ins *def = nullptr;
                for (std::optional<size_t> b = p; b && !def; b = idom(*b)) {
                    const Block &blk = blocks_[*b];
                    for (size_t i = blk.end; i-- > blk.first;) {
                        const auto w = gpr_written(ins_[i]);
                        if (w && *w == reg) {
                            def = &ins_[i];
                            break;
                        }
                    }
                }
                const auto c = def ? constant_loaded(*def) : std::nullopt;
                if (!c || (value && *value != *c))
                    return std::nullopt;
                value = c;
            }
        return value;
    }

    std::optional<uint64_t> trip_count(size_t li) const
    {
        const Loop &l = loops_[li];
        if (l.back_edges.size() != 1)
            return std::nullopt;
        const Block &latch = blocks_[l.back_edges.begin()->first];
        if (latch.end < latch.first + 2)
            return std::nullopt;
        const Ins &br = ins_[latch.end - 2];
        const Ins &slot = ins_[latch.end - 1];
        if (br.mnemonic != "bne")
            return std::nullopt;
        const auto regs = split_operands(br.operands);
        if (regs.size() != 3)
            return std::nullopt;
        for (int swap = 0; swap < 2; ++swap) {
            const std::string &iv = regs[size_t(swap)], &bound = regs[size_t(1 - swap)];
            const Ins *step_ins = nullptr;
            int writes_iv = 0, writes_bound = 0;
            for (size_t b : l.body)
                for (size_t i = blocks_[b].first; i < blocks_[b].end; ++i) {
                    const auto w = gpr_written(ins_[i]);
                    if (w && *w == iv) {
                        ++writes_iv;
                        step_ins = &ins_[i];
                    }
                    if (w && *w == bound)
                        ++writes_bound;
                }
            if (writes_iv != 1 || writes_bound != 0 || step_ins->mnemonic != "addiu")
                continue;
            const auto sp = split_operands(step_ins->operands);
            if (sp.size() != 3 || sp[1] != iv)
                continue;
            const auto step = parse_int(sp[2]);
            const std::optional<int64_t> init = entry_constant(li, iv);
            const std::optional<int64_t> limit = entry_constant(li, bound);
            if (!step || *step == 0 || !init || !limit)
                continue;
            const int64_t span = limit.value_or(0) - init.value_or(0);
            if (span % *step != 0 || span / *step < 1)
                continue;
            // An increment in the branch's delay slot runs after the comparison.
            const bool in_slot = &slot == step_ins;
            return uint64_t(span / *step) + (in_slot ? 1u : 0u);
        }
        return std::nullopt;
    }

    // [min, max] multiplies over one iteration: paths from a back-edge target to a back-edge source
    // (the first iteration may enter elsewhere), inner loops collapsed to one node weighing
    // trips x their own per-iteration range.
    std::optional<Range> per_iteration(size_t li) const
    {
        const Loop &l = loops_[li];
        std::map<size_t, size_t> unit_of; // block -> unit index
        std::vector<std::optional<Range>> weight;
        for (size_t c : children(li)) {
            const auto inner = per_iteration(c);
            const auto trips = trip_count(c);
            const size_t u = weight.size();
            weight.push_back(inner && trips ? std::optional<Range>(Range{inner->first * *trips, inner->second * *trips})
                                            : std::nullopt);
            for (size_t b : loops_[c].body)
                if (!unit_of.count(b))
                    unit_of[b] = u;
        }
        for (size_t b : l.body)
            if (!unit_of.count(b)) {
                unit_of[b] = weight.size();
                weight.push_back(Range{blocks_[b].mults, blocks_[b].mults});
            }
        const size_t n = weight.size();
        const size_t end = n; // the virtual "around again" node
        std::vector<std::set<size_t>> edges(n + 1);
        std::set<size_t> starts;
        for (const auto &[u, v] : l.back_edges) {
            edges[unit_of[u]].insert(end);
            starts.insert(unit_of[v]);
        }
        for (size_t b : l.body)
            for (size_t s : blocks_[b].succ)
                if (l.body.count(s) && !l.back_edges.count({b, s}) && unit_of[s] != unit_of[b])
                    edges[unit_of[b]].insert(unit_of[s]);
        // Topological order (Kahn); a cycle left after collapsing means a shape this cannot read.
        std::vector<size_t> indeg(n + 1, 0);
        for (size_t u = 0; u <= n; ++u)
            for (size_t v : edges[u])
                ++indeg[v];
        std::vector<size_t> ready, order;
        for (size_t u = 0; u <= n; ++u)
            if (indeg[u] == 0)
                ready.push_back(u);
        while (!ready.empty()) {
            const size_t u = ready.back();
            ready.pop_back();
            order.push_back(u);
            for (size_t v : edges[u])
                if (--indeg[v] == 0)
                    ready.push_back(v);
        }
        if (order.size() != n + 1)
            return std::nullopt;
        std::vector<uint64_t> lo(n + 1, UINT64_MAX), hi(n + 1, 0);
        std::vector<bool> seen(n + 1, false);
        for (size_t u : order) {
            if (starts.count(u)) {
                if (!weight[u])
                    return std::nullopt;
                lo[u] = std::min(lo[u], weight[u]->first);
                hi[u] = seen[u] ? std::max(hi[u], weight[u]->second) : weight[u]->second;
                seen[u] = true;
            }
            if (!seen[u])
                continue;
            for (size_t v : edges[u]) {
                uint64_t wl = 0, wh = 0;
                if (v != end) {
                    if (!weight[v])
                        return std::nullopt;
                    wl = weight[v]->first;
                    wh = weight[v]->second;
                }
                lo[v] = std::min(lo[v], lo[u] + wl);
                hi[v] = seen[v] ? std::max(hi[v], hi[u] + wh) : hi[u] + wh;
                seen[v] = true;
            }
        }
        if (!seen[end])
            return std::nullopt;
        return Range{lo[end], hi[end]};
    }

    std::string name_;
    const std::vector<Ins> &ins_;
    std::vector<Block> blocks_;
    std::map<size_t, size_t> block_of_; // first instruction index -> block
    std::vector<bool> reachable_;
    std::vector<std::set<size_t>> dom_;
    std::vector<Loop> loops_;
};

struct Symbol {
    std::string name;
    uint32_t address = 0, size = 0;
    bool function = false;
};

// "00000000 l     F .text\t000001e0 vsh_kernel_quarter_run"
std::optional<Symbol> parse_symbol_line(const std::string &line)
{
    if (line.size() < 17 || !std::isxdigit(static_cast<unsigned char>(line[0])))
        return std::nullopt;
    const size_t tab = line.find('\t');
    if (tab == std::string::npos || line.size() < tab + 10)
        return std::nullopt;
    const std::string head = line.substr(0, tab); // value, flags, section
    if (head.find(".text") == std::string::npos)
        return std::nullopt;
    Symbol s;
    try {
        s.address = uint32_t(std::stoul(line.substr(0, 8), nullptr, 16));
        s.size = uint32_t(std::stoul(line.substr(tab + 1, 8), nullptr, 16));
    } catch (const std::exception &) {
        return std::nullopt;
    }
    s.function = head.size() > 15 && head.substr(9, 7).find('F') != std::string::npos;
    s.name = line.substr(tab + 10);
    while (!s.name.empty() && std::isspace(static_cast<unsigned char>(s.name.back())))
        s.name.pop_back();
    return s;
}

} // namespace

StaticObject analyze_objdump(const std::string &text, const std::string &path)
{
    StaticObject obj;
    obj.path = path;
    std::vector<Symbol> symbols;
    std::vector<Ins> all;
    std::istringstream in(text);
    std::string line;
    bool in_symbols = false, in_text = false;
    while (std::getline(in, line)) {
        if (line.rfind("SYMBOL TABLE:", 0) == 0) {
            in_symbols = true;
            continue;
        }
        if (line.rfind("Disassembly of section ", 0) == 0) {
            in_symbols = false;
            in_text = line.find(".text") != std::string::npos;
            continue;
        }
        if (in_symbols) {
            if (const auto s = parse_symbol_line(line); s && s->function)
                symbols.push_back(*s);
            continue;
        }
        if (!in_text)
            continue;
        // "  6c:\t00480018 \tmult\tv0,t0" or "\t\t\t1f4: R_MIPS_26\t.text"
        const size_t colon = line.find(':');
        if (colon == std::string::npos)
            continue;
        std::string addr = line.substr(0, colon);
        addr.erase(0, addr.find_first_not_of(" \t"));
        if (addr.empty() || !std::all_of(addr.begin(), addr.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); }))
            continue;
        const std::string rest = line.substr(colon + 1);
        if (const size_t r = rest.find("R_MIPS_"); r != std::string::npos) {
            const size_t tab = rest.find('\t', r);
            if (rest.compare(r, 10, "R_MIPS_26\t") == 0 && tab != std::string::npos && !all.empty())
                all.back().reloc = rest.substr(tab + 1);
            continue;
        }
        std::vector<std::string> f;
        std::string cur;
        for (char c : rest) {
            if (c == '\t') {
                f.push_back(cur);
                cur.clear();
            } else {
                cur += c;
            }
        }
        f.push_back(cur);
        // f: "", "00480018 ", "mult", "v0,t0"
        if (f.size() < 3)
            continue;
        Ins i;
        i.addr = uint32_t(std::stoul(addr, nullptr, 16));
        i.mnemonic = f[2];
        i.operands = f.size() > 3 ? f[3] : std::string();
        i.insn = r3000::decode(i.mnemonic, i.operands);
        all.push_back(i);
    }
    std::sort(symbols.begin(), symbols.end(), [](const Symbol &a, const Symbol &b) { return a.address < b.address; });
    std::set<std::string> local;
    for (const Symbol &s : symbols)
        local.insert(s.name);
    for (const Symbol &s : symbols) {
        std::vector<Ins> body;
        for (const Ins &i : all)
            if (i.addr >= s.address && i.addr < s.address + s.size)
                body.push_back(i);
        StaticFunction fn;
        fn.name = s.name;
        fn.address = s.address;
        fn.size = s.size;
        for (const Ins &i : body) {
            ++fn.instructions;
            fn.multiplies += r3000::is_multiply(i.insn);
            fn.divides += r3000::is_divide(i.insn);
            const Flow fl = flow_of(i.mnemonic);
            if (i.mnemonic == "jalr") {
                fn.calls_out.push_back("indirect (jalr)");
            } else if ((fl == Flow::call || fl == Flow::jump) && !i.reloc.empty() && i.reloc != ".text"
                       && !local.count(i.reloc)) {
                fn.calls_out.push_back(i.reloc);
            }
        }
        obj.multiplies += fn.multiplies;
        obj.divides += fn.divides;
        if (!body.empty()) {
            FunctionAnalysis fa(s.name, body);
            const int base = int(obj.loops.size());
            for (StaticLoop &l : fa.loops()) {
                if (l.parent >= 0)
                    l.parent += base;
                obj.loops.push_back(l);
            }
        }
        obj.functions.push_back(fn);
    }
    if (obj.functions.empty())
        throw Error(path, "objdump shows no function symbol in .text");
    return obj;
}

std::optional<uint64_t> StaticObject::per_iteration() const
{
    std::optional<uint64_t> v;
    for (const StaticLoop &l : loops) {
        if (l.depth != 0)
            continue;
        if (!l.known || l.min_mults != l.max_mults)
            return std::nullopt;
        if (v && *v != l.min_mults)
            return std::nullopt;
        v = l.min_mults;
    }
    return v;
}

std::vector<std::string> StaticObject::calls_out() const
{
    std::vector<std::string> out;
    for (const StaticFunction &f : functions)
        for (const std::string &c : f.calls_out)
            if (std::find(out.begin(), out.end(), c) == out.end())
                out.push_back(c);
    return out;
}

std::string StaticObject::explain() const
{
    std::ostringstream s;
    s << multiplies << " multiply instruction" << (multiplies == 1 ? "" : "s") << " in " << functions.size()
      << (functions.size() == 1 ? " symbol" : " symbols");
    // Each outer loop as "own + inner x trips ... = total".
    std::vector<std::string> shapes;
    for (size_t i = 0; i < loops.size(); ++i) {
        const StaticLoop &l = loops[i];
        if (l.depth != 0)
            continue;
        std::ostringstream d;
        d << l.own_mults;
        bool inner = false;
        for (const StaticLoop &c : loops)
            if (c.parent == int(i) && c.max_mults > 0) {
                inner = true;
                d << " + " << c.max_mults << " x " << (c.trips ? std::to_string(*c.trips) : std::string("?"))
                  << " (inner loop)";
            }
        if (inner || !l.known)
            d << " = " << (l.known ? std::to_string(l.max_mults) : std::string("?"));
        if (l.known && l.min_mults != l.max_mults)
            d << " (" << l.min_mults << " .. " << l.max_mults << " by path)";
        shapes.push_back(d.str());
    }
    if (shapes.empty())
        return s.str() + "; no loop";
    const bool same = std::all_of(shapes.begin(), shapes.end(), [&](const std::string &x) { return x == shapes[0]; });
    if (shapes.size() == 1)
        s << "; 1 outer loop: " << shapes[0] << " per iteration";
    else if (same)
        s << "; " << shapes.size() << " outer loops (specialised copies), each " << shapes[0] << " per iteration";
    else
        for (size_t i = 0; i < shapes.size(); ++i)
            s << (i ? ", " : "; outer loops: ") << shapes[i];
    return s.str();
}

StaticObject analyze_object(const std::filesystem::path &object, const std::string &cross_prefix)
{
    const std::vector<std::string> argv = {cross_prefix + "objdump", "-t", "-d", "-z", "-r", object.string()};
    const ProcessResult r = run_capture(argv);
    if (r.status != 0)
        throw Error(object.string(), "objdump failed (status " + std::to_string(r.status) + "): " + command_line(argv));
    return analyze_objdump(r.out, object.string());
}

} // namespace vsh
