// crosscheck_json.hpp - a small streaming JSON writer for the cross-check's --json output (objects, arrays, scalars).
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace vsh {

// Writes one JSON document, indented two spaces.  Keys only inside objects; the writer checks
// the nesting and throws std::logic_error on misuse.  Non-finite numbers are written as null.
class JsonWriter {
public:
    explicit JsonWriter(std::ostream &out) : out_(out) {}
    ~JsonWriter() = default;

    JsonWriter &begin_object();
    JsonWriter &end_object();
    JsonWriter &begin_array();
    JsonWriter &end_array();
    JsonWriter &key(const std::string &k);
    JsonWriter &value(double v);
    JsonWriter &value(uint64_t v);
    JsonWriter &value(uint32_t v) { return value(static_cast<uint64_t>(v)); }
    JsonWriter &value(int v) { return value(static_cast<double>(v)); }
    JsonWriter &value(const std::string &v);
    JsonWriter &value(const char *v) { return value(std::string(v)); }
    JsonWriter &value(bool v);
    JsonWriter &null();
    template <class T>
    JsonWriter &value(const std::optional<T> &v)
    {
        return v ? value(*v) : null();
    }
    // key(k).value(v) in one call.
    template <class T>
    JsonWriter &field(const std::string &k, const T &v)
    {
        key(k);
        return value(v);
    }
    // Ends the document with a newline; throws if something is still open.
    void finish();

    static std::string escape(const std::string &s);

private:
    void before_value();
    void newline();
    std::ostream &out_;
    struct Level {
        bool object;
        bool empty = true;
        bool key_pending = false;
    };
    std::vector<Level> stack_;
    bool done_ = false;
};

} // namespace vsh
