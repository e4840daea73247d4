/* kernel_quarter.c - table shading kernel over one table Q[129][129], phi folded about pi/2 with
 * the sign applied and delta-theta folded about pi (33,282 bytes).
 *
 * in: packed voxels (voxel.h); tables: Q1.14 entries, |E| <= 2^14;
 * accumulator: F + G in int32 (cannot wrap: |F + G| <= 2^15), clamped to
 * [-2^14, 2^14]; out: RGBA8 words from the material table.  No
 * multiplication per voxel: VSH_MUL appears nowhere in the kernel.
 * vsh_kernel_quarter_ref is the reference loop (shade_word.h, table_index.h);
 * vsh_kernel_quarter is the tuned loop (tuned_kernel.h, tuned_index.h: the
 * row folds read from the constant 767-word table below, the column fold
 * branch-free) when VSH_OPT_TUNED is 1, the reference loop again when it is
 * 0: same bits.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"
#include "tuned_index.h"
#include "tuned_kernel.h"

/* The reference loop: one voxel at a time, table_index.h's F + G and shade_word.h's tail. */
static VSH_ALWAYS_INLINE void quarter_ref(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const vsh_q14 *tables = s->tables;
    const uint32_t pl = s->light.phi;
    const uint32_t tl = s->light.theta;
    size_t i;
    for (i = 0; i < n; ++i) {
        const uint32_t w = VSH_LD(&in[i]);
        const int32_t raw = vshi_nl_quarter(tables, pl, tl, vsh_voxel_phi(w), vsh_voxel_theta(w));
        VSH_ST(&out[i], vshi_shade_word(vshi_voxel_nl(raw, w, two_sided), w, materials, mask));
    }
}

void VSH_VARIANT(vsh_kernel_quarter_ref)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->sides == VSH_TWO_SIDED)
        quarter_ref(s, in, out, n, 1);
    else
        quarter_ref(s, in, out, n, 0);
}

#if VSH_OPT_TUNED
/* The tuned loop's row folds (tuned_index.h), constant for every light and table.  Entry i of
 * folds_f (F, i = pl - p + 255) folds row distance a = 128 - |i - 255|, entry i of folds_g
 * (G, i = pl + p) a = |255 - i| - 128; each is the byte offset of row 128 - |a| (stride 129
 * entries of 2 bytes, 258 bytes) in bits 0..15, at most 128 * 258 = 33,024, and bit 31 when
 * a < 0.  folds_g[i] = folds_f[i + 256] for i <= 254, so one table holds both: folds_f is
 * entries 0..510, folds_g entries 256..766 (its last 256, a = 0 - 128 .. 127 - 128, follow F's).
 * A plain const table: 767 words, 3,068 bytes of .rodata (an init step would move it to RAM and
 * add a test per call).  tests/test_tuned.c reads every entry (its lights at phi 0 and 255 take
 * i over 0..510 in both) and compares the kernel's words with the reference loop's. */
static const uint32_t quarter_fold_table[2u * VSHI_QUARTER_FOLD_ENTRIES - 255u] = {
    0x80000102u, 0x80000204u, 0x80000306u, 0x80000408u, 0x8000050Au, 0x8000060Cu, 0x8000070Eu, 0x80000810u,
    0x80000912u, 0x80000A14u, 0x80000B16u, 0x80000C18u, 0x80000D1Au, 0x80000E1Cu, 0x80000F1Eu, 0x80001020u,
    0x80001122u, 0x80001224u, 0x80001326u, 0x80001428u, 0x8000152Au, 0x8000162Cu, 0x8000172Eu, 0x80001830u,
    0x80001932u, 0x80001A34u, 0x80001B36u, 0x80001C38u, 0x80001D3Au, 0x80001E3Cu, 0x80001F3Eu, 0x80002040u,
    0x80002142u, 0x80002244u, 0x80002346u, 0x80002448u, 0x8000254Au, 0x8000264Cu, 0x8000274Eu, 0x80002850u,
    0x80002952u, 0x80002A54u, 0x80002B56u, 0x80002C58u, 0x80002D5Au, 0x80002E5Cu, 0x80002F5Eu, 0x80003060u,
    0x80003162u, 0x80003264u, 0x80003366u, 0x80003468u, 0x8000356Au, 0x8000366Cu, 0x8000376Eu, 0x80003870u,
    0x80003972u, 0x80003A74u, 0x80003B76u, 0x80003C78u, 0x80003D7Au, 0x80003E7Cu, 0x80003F7Eu, 0x80004080u,
    0x80004182u, 0x80004284u, 0x80004386u, 0x80004488u, 0x8000458Au, 0x8000468Cu, 0x8000478Eu, 0x80004890u,
    0x80004992u, 0x80004A94u, 0x80004B96u, 0x80004C98u, 0x80004D9Au, 0x80004E9Cu, 0x80004F9Eu, 0x800050A0u,
    0x800051A2u, 0x800052A4u, 0x800053A6u, 0x800054A8u, 0x800055AAu, 0x800056ACu, 0x800057AEu, 0x800058B0u,
    0x800059B2u, 0x80005AB4u, 0x80005BB6u, 0x80005CB8u, 0x80005DBAu, 0x80005EBCu, 0x80005FBEu, 0x800060C0u,
    0x800061C2u, 0x800062C4u, 0x800063C6u, 0x800064C8u, 0x800065CAu, 0x800066CCu, 0x800067CEu, 0x800068D0u,
    0x800069D2u, 0x80006AD4u, 0x80006BD6u, 0x80006CD8u, 0x80006DDAu, 0x80006EDCu, 0x80006FDEu, 0x800070E0u,
    0x800071E2u, 0x800072E4u, 0x800073E6u, 0x800074E8u, 0x800075EAu, 0x800076ECu, 0x800077EEu, 0x800078F0u,
    0x800079F2u, 0x80007AF4u, 0x80007BF6u, 0x80007CF8u, 0x80007DFAu, 0x80007EFCu, 0x80007FFEu, 0x00008100u,
    0x00007FFEu, 0x00007EFCu, 0x00007DFAu, 0x00007CF8u, 0x00007BF6u, 0x00007AF4u, 0x000079F2u, 0x000078F0u,
    0x000077EEu, 0x000076ECu, 0x000075EAu, 0x000074E8u, 0x000073E6u, 0x000072E4u, 0x000071E2u, 0x000070E0u,
    0x00006FDEu, 0x00006EDCu, 0x00006DDAu, 0x00006CD8u, 0x00006BD6u, 0x00006AD4u, 0x000069D2u, 0x000068D0u,
    0x000067CEu, 0x000066CCu, 0x000065CAu, 0x000064C8u, 0x000063C6u, 0x000062C4u, 0x000061C2u, 0x000060C0u,
    0x00005FBEu, 0x00005EBCu, 0x00005DBAu, 0x00005CB8u, 0x00005BB6u, 0x00005AB4u, 0x000059B2u, 0x000058B0u,
    0x000057AEu, 0x000056ACu, 0x000055AAu, 0x000054A8u, 0x000053A6u, 0x000052A4u, 0x000051A2u, 0x000050A0u,
    0x00004F9Eu, 0x00004E9Cu, 0x00004D9Au, 0x00004C98u, 0x00004B96u, 0x00004A94u, 0x00004992u, 0x00004890u,
    0x0000478Eu, 0x0000468Cu, 0x0000458Au, 0x00004488u, 0x00004386u, 0x00004284u, 0x00004182u, 0x00004080u,
    0x00003F7Eu, 0x00003E7Cu, 0x00003D7Au, 0x00003C78u, 0x00003B76u, 0x00003A74u, 0x00003972u, 0x00003870u,
    0x0000376Eu, 0x0000366Cu, 0x0000356Au, 0x00003468u, 0x00003366u, 0x00003264u, 0x00003162u, 0x00003060u,
    0x00002F5Eu, 0x00002E5Cu, 0x00002D5Au, 0x00002C58u, 0x00002B56u, 0x00002A54u, 0x00002952u, 0x00002850u,
    0x0000274Eu, 0x0000264Cu, 0x0000254Au, 0x00002448u, 0x00002346u, 0x00002244u, 0x00002142u, 0x00002040u,
    0x00001F3Eu, 0x00001E3Cu, 0x00001D3Au, 0x00001C38u, 0x00001B36u, 0x00001A34u, 0x00001932u, 0x00001830u,
    0x0000172Eu, 0x0000162Cu, 0x0000152Au, 0x00001428u, 0x00001326u, 0x00001224u, 0x00001122u, 0x00001020u,
    0x00000F1Eu, 0x00000E1Cu, 0x00000D1Au, 0x00000C18u, 0x00000B16u, 0x00000A14u, 0x00000912u, 0x00000810u,
    0x0000070Eu, 0x0000060Cu, 0x0000050Au, 0x00000408u, 0x00000306u, 0x00000204u, 0x00000102u, 0x00000000u,
    0x00000102u, 0x00000204u, 0x00000306u, 0x00000408u, 0x0000050Au, 0x0000060Cu, 0x0000070Eu, 0x00000810u,
    0x00000912u, 0x00000A14u, 0x00000B16u, 0x00000C18u, 0x00000D1Au, 0x00000E1Cu, 0x00000F1Eu, 0x00001020u,
    0x00001122u, 0x00001224u, 0x00001326u, 0x00001428u, 0x0000152Au, 0x0000162Cu, 0x0000172Eu, 0x00001830u,
    0x00001932u, 0x00001A34u, 0x00001B36u, 0x00001C38u, 0x00001D3Au, 0x00001E3Cu, 0x00001F3Eu, 0x00002040u,
    0x00002142u, 0x00002244u, 0x00002346u, 0x00002448u, 0x0000254Au, 0x0000264Cu, 0x0000274Eu, 0x00002850u,
    0x00002952u, 0x00002A54u, 0x00002B56u, 0x00002C58u, 0x00002D5Au, 0x00002E5Cu, 0x00002F5Eu, 0x00003060u,
    0x00003162u, 0x00003264u, 0x00003366u, 0x00003468u, 0x0000356Au, 0x0000366Cu, 0x0000376Eu, 0x00003870u,
    0x00003972u, 0x00003A74u, 0x00003B76u, 0x00003C78u, 0x00003D7Au, 0x00003E7Cu, 0x00003F7Eu, 0x00004080u,
    0x00004182u, 0x00004284u, 0x00004386u, 0x00004488u, 0x0000458Au, 0x0000468Cu, 0x0000478Eu, 0x00004890u,
    0x00004992u, 0x00004A94u, 0x00004B96u, 0x00004C98u, 0x00004D9Au, 0x00004E9Cu, 0x00004F9Eu, 0x000050A0u,
    0x000051A2u, 0x000052A4u, 0x000053A6u, 0x000054A8u, 0x000055AAu, 0x000056ACu, 0x000057AEu, 0x000058B0u,
    0x000059B2u, 0x00005AB4u, 0x00005BB6u, 0x00005CB8u, 0x00005DBAu, 0x00005EBCu, 0x00005FBEu, 0x000060C0u,
    0x000061C2u, 0x000062C4u, 0x000063C6u, 0x000064C8u, 0x000065CAu, 0x000066CCu, 0x000067CEu, 0x000068D0u,
    0x000069D2u, 0x00006AD4u, 0x00006BD6u, 0x00006CD8u, 0x00006DDAu, 0x00006EDCu, 0x00006FDEu, 0x000070E0u,
    0x000071E2u, 0x000072E4u, 0x000073E6u, 0x000074E8u, 0x000075EAu, 0x000076ECu, 0x000077EEu, 0x000078F0u,
    0x000079F2u, 0x00007AF4u, 0x00007BF6u, 0x00007CF8u, 0x00007DFAu, 0x00007EFCu, 0x00007FFEu, 0x00008100u,
    0x80007FFEu, 0x80007EFCu, 0x80007DFAu, 0x80007CF8u, 0x80007BF6u, 0x80007AF4u, 0x800079F2u, 0x800078F0u,
    0x800077EEu, 0x800076ECu, 0x800075EAu, 0x800074E8u, 0x800073E6u, 0x800072E4u, 0x800071E2u, 0x800070E0u,
    0x80006FDEu, 0x80006EDCu, 0x80006DDAu, 0x80006CD8u, 0x80006BD6u, 0x80006AD4u, 0x800069D2u, 0x800068D0u,
    0x800067CEu, 0x800066CCu, 0x800065CAu, 0x800064C8u, 0x800063C6u, 0x800062C4u, 0x800061C2u, 0x800060C0u,
    0x80005FBEu, 0x80005EBCu, 0x80005DBAu, 0x80005CB8u, 0x80005BB6u, 0x80005AB4u, 0x800059B2u, 0x800058B0u,
    0x800057AEu, 0x800056ACu, 0x800055AAu, 0x800054A8u, 0x800053A6u, 0x800052A4u, 0x800051A2u, 0x800050A0u,
    0x80004F9Eu, 0x80004E9Cu, 0x80004D9Au, 0x80004C98u, 0x80004B96u, 0x80004A94u, 0x80004992u, 0x80004890u,
    0x8000478Eu, 0x8000468Cu, 0x8000458Au, 0x80004488u, 0x80004386u, 0x80004284u, 0x80004182u, 0x80004080u,
    0x80003F7Eu, 0x80003E7Cu, 0x80003D7Au, 0x80003C78u, 0x80003B76u, 0x80003A74u, 0x80003972u, 0x80003870u,
    0x8000376Eu, 0x8000366Cu, 0x8000356Au, 0x80003468u, 0x80003366u, 0x80003264u, 0x80003162u, 0x80003060u,
    0x80002F5Eu, 0x80002E5Cu, 0x80002D5Au, 0x80002C58u, 0x80002B56u, 0x80002A54u, 0x80002952u, 0x80002850u,
    0x8000274Eu, 0x8000264Cu, 0x8000254Au, 0x80002448u, 0x80002346u, 0x80002244u, 0x80002142u, 0x80002040u,
    0x80001F3Eu, 0x80001E3Cu, 0x80001D3Au, 0x80001C38u, 0x80001B36u, 0x80001A34u, 0x80001932u, 0x80001830u,
    0x8000172Eu, 0x8000162Cu, 0x8000152Au, 0x80001428u, 0x80001326u, 0x80001224u, 0x80001122u, 0x80001020u,
    0x80000F1Eu, 0x80000E1Cu, 0x80000D1Au, 0x80000C18u, 0x80000B16u, 0x80000A14u, 0x80000912u, 0x80000810u,
    0x8000070Eu, 0x8000060Cu, 0x8000050Au, 0x80000408u, 0x80000306u, 0x80000204u, 0x80000102u, 0x80000000u,
    0x80000102u, 0x80000204u, 0x80000306u, 0x80000408u, 0x8000050Au, 0x8000060Cu, 0x8000070Eu, 0x80000810u,
    0x80000912u, 0x80000A14u, 0x80000B16u, 0x80000C18u, 0x80000D1Au, 0x80000E1Cu, 0x80000F1Eu, 0x80001020u,
    0x80001122u, 0x80001224u, 0x80001326u, 0x80001428u, 0x8000152Au, 0x8000162Cu, 0x8000172Eu, 0x80001830u,
    0x80001932u, 0x80001A34u, 0x80001B36u, 0x80001C38u, 0x80001D3Au, 0x80001E3Cu, 0x80001F3Eu, 0x80002040u,
    0x80002142u, 0x80002244u, 0x80002346u, 0x80002448u, 0x8000254Au, 0x8000264Cu, 0x8000274Eu, 0x80002850u,
    0x80002952u, 0x80002A54u, 0x80002B56u, 0x80002C58u, 0x80002D5Au, 0x80002E5Cu, 0x80002F5Eu, 0x80003060u,
    0x80003162u, 0x80003264u, 0x80003366u, 0x80003468u, 0x8000356Au, 0x8000366Cu, 0x8000376Eu, 0x80003870u,
    0x80003972u, 0x80003A74u, 0x80003B76u, 0x80003C78u, 0x80003D7Au, 0x80003E7Cu, 0x80003F7Eu, 0x80004080u,
    0x80004182u, 0x80004284u, 0x80004386u, 0x80004488u, 0x8000458Au, 0x8000468Cu, 0x8000478Eu, 0x80004890u,
    0x80004992u, 0x80004A94u, 0x80004B96u, 0x80004C98u, 0x80004D9Au, 0x80004E9Cu, 0x80004F9Eu, 0x800050A0u,
    0x800051A2u, 0x800052A4u, 0x800053A6u, 0x800054A8u, 0x800055AAu, 0x800056ACu, 0x800057AEu, 0x800058B0u,
    0x800059B2u, 0x80005AB4u, 0x80005BB6u, 0x80005CB8u, 0x80005DBAu, 0x80005EBCu, 0x80005FBEu, 0x800060C0u,
    0x800061C2u, 0x800062C4u, 0x800063C6u, 0x800064C8u, 0x800065CAu, 0x800066CCu, 0x800067CEu, 0x800068D0u,
    0x800069D2u, 0x80006AD4u, 0x80006BD6u, 0x80006CD8u, 0x80006DDAu, 0x80006EDCu, 0x80006FDEu, 0x800070E0u,
    0x800071E2u, 0x800072E4u, 0x800073E6u, 0x800074E8u, 0x800075EAu, 0x800076ECu, 0x800077EEu, 0x800078F0u,
    0x800079F2u, 0x80007AF4u, 0x80007BF6u, 0x80007CF8u, 0x80007DFAu, 0x80007EFCu, 0x80007FFEu, 0x00008100u,
    0x00007FFEu, 0x00007EFCu, 0x00007DFAu, 0x00007CF8u, 0x00007BF6u, 0x00007AF4u, 0x000079F2u, 0x000078F0u,
    0x000077EEu, 0x000076ECu, 0x000075EAu, 0x000074E8u, 0x000073E6u, 0x000072E4u, 0x000071E2u, 0x000070E0u,
    0x00006FDEu, 0x00006EDCu, 0x00006DDAu, 0x00006CD8u, 0x00006BD6u, 0x00006AD4u, 0x000069D2u, 0x000068D0u,
    0x000067CEu, 0x000066CCu, 0x000065CAu, 0x000064C8u, 0x000063C6u, 0x000062C4u, 0x000061C2u, 0x000060C0u,
    0x00005FBEu, 0x00005EBCu, 0x00005DBAu, 0x00005CB8u, 0x00005BB6u, 0x00005AB4u, 0x000059B2u, 0x000058B0u,
    0x000057AEu, 0x000056ACu, 0x000055AAu, 0x000054A8u, 0x000053A6u, 0x000052A4u, 0x000051A2u, 0x000050A0u,
    0x00004F9Eu, 0x00004E9Cu, 0x00004D9Au, 0x00004C98u, 0x00004B96u, 0x00004A94u, 0x00004992u, 0x00004890u,
    0x0000478Eu, 0x0000468Cu, 0x0000458Au, 0x00004488u, 0x00004386u, 0x00004284u, 0x00004182u, 0x00004080u,
    0x00003F7Eu, 0x00003E7Cu, 0x00003D7Au, 0x00003C78u, 0x00003B76u, 0x00003A74u, 0x00003972u, 0x00003870u,
    0x0000376Eu, 0x0000366Cu, 0x0000356Au, 0x00003468u, 0x00003366u, 0x00003264u, 0x00003162u, 0x00003060u,
    0x00002F5Eu, 0x00002E5Cu, 0x00002D5Au, 0x00002C58u, 0x00002B56u, 0x00002A54u, 0x00002952u, 0x00002850u,
    0x0000274Eu, 0x0000264Cu, 0x0000254Au, 0x00002448u, 0x00002346u, 0x00002244u, 0x00002142u, 0x00002040u,
    0x00001F3Eu, 0x00001E3Cu, 0x00001D3Au, 0x00001C38u, 0x00001B36u, 0x00001A34u, 0x00001932u, 0x00001830u,
    0x0000172Eu, 0x0000162Cu, 0x0000152Au, 0x00001428u, 0x00001326u, 0x00001224u, 0x00001122u, 0x00001020u,
    0x00000F1Eu, 0x00000E1Cu, 0x00000D1Au, 0x00000C18u, 0x00000B16u, 0x00000A14u, 0x00000912u, 0x00000810u,
    0x0000070Eu, 0x0000060Cu, 0x0000050Au, 0x00000408u, 0x00000306u, 0x00000204u, 0x00000102u
};

/* The kernel reads the fold table's address through this volatile pointer, once per call (one
 * load, 4 bytes of .data).  Without it gcc 12 -O2 for MIPS I keeps the table's address and each
 * per-call offset in two registers and adds them again for every fold read: the one-sided block
 * of 2 voxels is 111 instructions instead of 107 (executed, the clamp never taken: 54.5 instead
 * of 52.5 a voxel), the two-sided 109 instead of 106, the one-voxel tail 56 instead of 54. */
static const uint32_t *const volatile quarter_folds_f = quarter_fold_table;

/* VSH_OPT_QUARTER_UNROLL: the block size, set in options.h (default) or with -D */
#if VSH_OPT_QUARTER_UNROLL != 1 && VSH_OPT_QUARTER_UNROLL != 2
#error "VSH_OPT_QUARTER_UNROLL must be 2 (the default) or 1"
#endif
#define QUARTER_STEP VSHI_TUNED_UNROLL(VSH_OPT_QUARTER_UNROLL) /* 1 in the traced build */

/* One voxel of the tuned loop: its RGBA8 word. */
static VSH_ALWAYS_INLINE uint32_t quarter_voxel(const vshi_quarter_folds *folds, const uint32_t *materials, uint32_t mask,
                                                uint32_t w, int two_sided)
{
    return vshi_tuned_word(vshi_tuned_level(vshi_tuned_nl_quarter(folds, w), w, two_sided), w, materials, mask);
}

/* Blocks of two voxels, both words loaded first, then one voxel at a time;
 * each loop ends on a pointer compare. */
static VSH_ALWAYS_INLINE void quarter_tuned(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n,
                                            int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const uint32_t *const end = in + n;
    const uint32_t *const body_end = in + (n - n % QUARTER_STEP);
    const uint32_t *const folds_f = quarter_folds_f, *const folds_g = folds_f + 256;
    vshi_quarter_folds folds;
    folds.q = (const unsigned char *)(const void *)s->tables;
    folds.q256 = folds.q + 256;
    folds.f = (const unsigned char *)(const void *)(folds_f + s->light.phi + 255u);
    folds.g = (const unsigned char *)(const void *)(folds_g + s->light.phi);
    folds.tl2 = (uint32_t)s->light.theta << 1;
    if (QUARTER_STEP == 2) {
        for (; in != body_end; in += 2, out += 2) {
            const uint32_t w0 = VSH_LD(&in[0]), w1 = VSH_LD(&in[1]);
            const uint32_t c0 = quarter_voxel(&folds, materials, mask, w0, two_sided);
            const uint32_t c1 = quarter_voxel(&folds, materials, mask, w1, two_sided);
            VSH_ST(&out[0], c0);
            VSH_ST(&out[1], c1);
        }
    }
    for (; in != end; ++in, ++out)
        VSH_ST(out, quarter_voxel(&folds, materials, mask, VSH_LD(in), two_sided));
}

void VSH_VARIANT(vsh_kernel_quarter)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->sides == VSH_TWO_SIDED)
        quarter_tuned(s, in, out, n, 1);
    else
        quarter_tuned(s, in, out, n, 0);
}
#else
/* VSH_OPT_TUNED = 0: the public kernel is the reference loop. */
void VSH_VARIANT(vsh_kernel_quarter)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    VSH_VARIANT(vsh_kernel_quarter_ref)(s, in, out, n);
}
#endif
