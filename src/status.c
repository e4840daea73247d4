/* status.c - names of the status codes. */
#include "volshade/types.h"

const char *vsh_status_name(vsh_status status)
{
    switch (status) {
    case VSH_OK: return "VSH_OK";
    case VSH_ERR_NULL: return "VSH_ERR_NULL";
    case VSH_ERR_RANGE: return "VSH_ERR_RANGE";
    case VSH_ERR_SIZE: return "VSH_ERR_SIZE";
    case VSH_ERR_ALIGN: return "VSH_ERR_ALIGN";
    case VSH_ERR_LAYOUT: return "VSH_ERR_LAYOUT";
    case VSH_ERR_OVERFLOW: return "VSH_ERR_OVERFLOW";
    case VSH_ERR_ZERO: return "VSH_ERR_ZERO";
    }
    return "VSH_ERR_UNKNOWN";
}
