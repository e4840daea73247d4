// plan_reference.hpp - the float reference of a plan with the same effects (GLM, double) and the plan's derived error bound.
//
// The reference shades plan.h's formula in double, written here independently of the C code:
//
//   out_c = min(255, round( Ka A col_c + sum_l I_l c_lc (Kd col_c n_l + Ks 255 h_l^shininess) ))
//
// with n_l = N.L_l and h_l = N.H_l after the sides rule, N the unit normal of the exact gradient
// (-grad f, central differences times the scene's weights, as normalize.h), zero gradient -> 0;
// L_l the grid direction of the light's codes (every kernel shades with exactly that direction,
// light.h), H_l = normalize(L_l + V), V the grid direction towards the eye; each term only when
// the plan uses its effect.  Classification is the scene's own: the material from its ranges on
// the scalar value, opacity a * ramp(magnitude code) from the voxel's code (plan.h defines the
// ramp on the code), and a voxel the ramp makes transparent is 0.
//
// The bound, derived: the same formula with the quantized directions the plan must use (the
// voxel's normal codes, the plan's light and half-vector codes) is the "code oracle" o.  Per
// channel the plan is within B = floor(1 + sum of term bounds) of round(o): a diffuse term is off
// by at most 255 (2^-(B+1) + 1.0002 2^-14) from the N.L level rounding after the F/G sum's own
// LSB, a specular term by 255 s (2^-(S+1) + 1.0002 2^-14), and lane kernels round each term
// (and the ambient one) to Q2, 1/8 level.  Against the exact reference r, by Minkowski's
// inequality over the visible voxels, RMSE(plan, r) <= RMSE(round(o), r) + RMS(B): the "floor"
// that the 8+8-bit codes allow plus the kernel's own bound.  Both are checked.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plan/plan_scene.hpp"

namespace vsh {

struct PlanErrors {
    size_t voxels = 0, visible = 0;  // visible: exact gradient non-zero and reference alpha > 0
    double rmse = 0.0;               // plan against the exact reference, RGB levels (of 255)
    double floor_rmse = 0.0;         // round(code oracle) against the exact reference
    double bound_rms = 0.0;          // RMS of B over the visible voxels
    double rmse_bound = 0.0;         // floor_rmse + bound_rms
    uint32_t max_code_error = 0;     // max |plan - round(o)| over every voxel and channel
    uint32_t max_bound = 0;          // the largest B
    size_t over_bound = 0;           // channels with |plan - round(o)| > B
    size_t alpha_mismatches = 0;     // alpha other than the reference's
    size_t material_mismatches = 0;  // voxel material field other than the scene's ranges give
    std::vector<std::string> failures;
    bool ok() const { return failures.empty(); }
};

// Compares the plan's output over the whole volume with the reference and the code oracle.
PlanErrors compare_with_reference(const SceneFile &scene, const PlanVolume &volume, const vsh_plan &plan,
                                  const std::vector<uint32_t> &rgba);

} // namespace vsh
