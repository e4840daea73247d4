// method.hpp - one shading method as the benchmark drives it: move the light, shade the whole volume, report its N.L.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bench_volume.hpp"
#include "shading/layout_tables.hpp"
#include "shading/light_setup.hpp"

namespace vsh::bench {

enum class Family {
    floor,        // moves the bytes, shades nothing
    lookup_floor, // the bytes plus the two dependent table loads every table kernel needs, nothing else
    traditional, // a dot product per voxel, nothing to rebuild
    table,       // the paper's tables: a light move shifts indices, nothing is rebuilt
    per_light,   // a per-light table rebuilt at every light move (lut, VolPack)
};

class Method {
public:
    virtual ~Method() = default;
    Method(const Method &) = delete;
    Method &operator=(const Method &) = delete;

    const std::string &name() const { return name_; }
    Family family() const { return family_; }
    // What one voxel of shade() does, in a sentence (printed and written to the JSON).
    const std::string &timed() const { return timed_; }

    // Everything a light move costs this method (for per_light methods: the table rebuild).
    virtual void set_light(const LightSetup &light) = 0;
    // Shades every voxel of the volume into rgba (one RGBA8 word per voxel).
    virtual void shade(uint32_t *rgba) = 0;
    // The N.L each voxel is shaded with at the current light, as a double; false when the method
    // computes none (the floor).
    virtual bool nl(std::vector<double> &out) = 0;

protected:
    Method(std::string name, Family family, std::string timed)
        : name_(std::move(name)), family_(family), timed_(std::move(timed)) {}

private:
    std::string name_;
    Family family_;
    std::string timed_;
};

// floor, lookup_floor, trad_float, trad_fixed, paper768, paper128, quarter, lut, lut_levels, the *_ref loops, then on
// x86-64 the SIMD loops (lut_sse2, lut_levels_sse2, and with AVX2 lut_avx2, lut_levels_avx2; lut_x86: the pick), in that order.  The volume and
// the tables must outlive the methods.
std::vector<std::unique_ptr<Method>> make_volshade_methods(const BenchVolume &volume, const LayoutTables &tables);

// The table kernels built from the same tables give the same N.L bits by design; the LUT is built
// from this layout's tables.
constexpr vsh_layout lut_source_layout = VSH_LAYOUT_QUARTER;

} // namespace vsh::bench
