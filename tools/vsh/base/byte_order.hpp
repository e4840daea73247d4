// byte_order.hpp - byte orders of raw files, the host's own, and their names.
#pragma once

namespace vsh {

enum class ByteOrder { little, big };

inline ByteOrder native_byte_order()
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    return ByteOrder::big;
#else
    return ByteOrder::little;
#endif
}

inline const char *byte_order_name(ByteOrder order) { return order == ByteOrder::big ? "big" : "little"; }

} // namespace vsh
