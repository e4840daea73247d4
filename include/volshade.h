/* volshade.h - the whole firmware API of volshade (fixed-point volume shading
 * without multiplications, after Leitao et al., LSI-EPUSP).  Host-only float
 * paths are in volshade/host.h. */
#ifndef VOLSHADE_H
#define VOLSHADE_H

#include "volshade/options.h"
#include "volshade/types.h"
#include "volshade/voxel.h"
#include "volshade/tables.h"
#include "volshade/light.h"
#include "volshade/material.h"
#include "volshade/normalize.h"
#include "volshade/shade.h"
#include "volshade/trad.h"
#include "volshade/rom.h"
#include "volshade/nvol.h"
#include "volshade/plan.h"
#include "volshade/budget.h"
#include "volshade/render.h"
#include "volshade/rle.h"
#include "volshade/octa.h"
#include "volshade/transfer.h"

#define VSH_VERSION_MAJOR 0
#define VSH_VERSION_MINOR 1
#define VSH_VERSION_PATCH 0
#define VSH_VERSION_STRING "0.1.0"

#endif /* VOLSHADE_H */
