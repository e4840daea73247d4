// vsh_api.hpp - the volshade C API seen from C++ (C linkage), and the check that turns its status into an Error.
#pragma once

extern "C" {
#include "volshade.h"
#include "volshade/host.h"
#include "vsh_instrument/mulcount.h"
}

#include <cstddef>
#include <string>

#include "base/error.hpp"

namespace vsh {

// Throws Error(call, "<status name> (<context>)") when status is not VSH_OK.
inline void check(vsh_status status, const std::string &call, const std::string &context = {})
{
    if (status == VSH_OK)
        return;
    const char *name = vsh_status_name(status);
    std::string what = std::string("failed with ") + (name ? name : "an unknown status")
                     + " (" + std::to_string(static_cast<int>(status)) + ")";
    if (!context.empty())
        what += " for " + context;
    throw Error(call, what);
}

// The answer of a size query, query(inputs..., &bytes) (api.md, Conventions); throws as check does.
template <typename Query, typename... Inputs>
std::size_t size_of(Query query, const std::string &call, Inputs... inputs)
{
    std::size_t bytes = 0;
    check(query(inputs..., &bytes), call);
    return bytes;
}

} // namespace vsh
