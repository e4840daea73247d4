// crosscheck_json.cpp - JSON escaping, number formatting and nesting checks for JsonWriter.
#include "crosscheck/crosscheck_json.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vsh {

std::string JsonWriter::escape(const std::string &s)
{
    std::string o = "\"";
    for (unsigned char c : s) {
        switch (c) {
        case '"': o += "\\\""; break;
        case '\\': o += "\\\\"; break;
        case '\n': o += "\\n"; break;
        case '\t': o += "\\t"; break;
        case '\r': o += "\\r"; break;
        default:
            if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                o += buf;
            } else {
                o += char(c); // UTF-8 passes through
            }
        }
    }
    return o + "\"";
}

void JsonWriter::newline()
{
    out_ << '\n' << std::string(2 * stack_.size(), ' ');
}

void JsonWriter::before_value()
{
    if (done_)
        throw std::logic_error("JsonWriter: value after the document ended");
    if (stack_.empty())
        return;
    Level &l = stack_.back();
    if (l.object) {
        if (!l.key_pending)
            throw std::logic_error("JsonWriter: value in an object without a key");
        l.key_pending = false;
        return;
    }
    if (!l.empty)
        out_ << ',';
    l.empty = false;
    newline();
}

JsonWriter &JsonWriter::key(const std::string &k)
{
    if (stack_.empty() || !stack_.back().object || stack_.back().key_pending)
        throw std::logic_error("JsonWriter: key outside an object");
    Level &l = stack_.back();
    if (!l.empty)
        out_ << ',';
    l.empty = false;
    newline();
    out_ << escape(k) << ": ";
    l.key_pending = true;
    return *this;
}

JsonWriter &JsonWriter::begin_object()
{
    before_value();
    out_ << '{';
    stack_.push_back({true});
    return *this;
}

JsonWriter &JsonWriter::begin_array()
{
    before_value();
    out_ << '[';
    stack_.push_back({false});
    return *this;
}

JsonWriter &JsonWriter::end_object()
{
    if (stack_.empty() || !stack_.back().object || stack_.back().key_pending)
        throw std::logic_error("JsonWriter: end_object without a matching begin_object");
    const bool empty = stack_.back().empty;
    stack_.pop_back();
    if (!empty)
        newline();
    out_ << '}';
    return *this;
}

JsonWriter &JsonWriter::end_array()
{
    if (stack_.empty() || stack_.back().object)
        throw std::logic_error("JsonWriter: end_array without a matching begin_array");
    const bool empty = stack_.back().empty;
    stack_.pop_back();
    if (!empty)
        newline();
    out_ << ']';
    return *this;
}

JsonWriter &JsonWriter::value(double v)
{
    before_value();
    if (!std::isfinite(v)) {
        out_ << "null";
        return *this;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    out_ << buf;
    return *this;
}

JsonWriter &JsonWriter::value(uint64_t v)
{
    before_value();
    out_ << v;
    return *this;
}

JsonWriter &JsonWriter::value(const std::string &v)
{
    before_value();
    out_ << escape(v);
    return *this;
}

JsonWriter &JsonWriter::value(bool v)
{
    before_value();
    out_ << (v ? "true" : "false");
    return *this;
}

JsonWriter &JsonWriter::null()
{
    before_value();
    out_ << "null";
    return *this;
}

void JsonWriter::finish()
{
    if (!stack_.empty())
        throw std::logic_error("JsonWriter: document ended with open objects or arrays");
    out_ << '\n';
    done_ = true;
}

} // namespace vsh
