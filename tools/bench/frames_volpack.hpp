// frames_volpack.hpp - VolPack's frame: vpClassifyVolume once, then vpShadeTable + vpRenderClassifiedVolume per frame.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "frames_view.hpp"
#include "frames_volume.hpp"
#include "image/render_png.hpp"

namespace vsh::bench {

// The frame colour and lighting both renderers use: one ivory material, Ka 0.15, Kd 0.85, one white light.
constexpr uint8_t frame_colour[3] = {255, 236, 200};
constexpr double frame_ka = 0.15, frame_kd = 0.85;

class VolpackFrames {
public:
    // Builds VolPack's raw voxels {normal, value, magnitude code}, its classifier tables and runs
    // vpClassifyVolume (all three run-length copies).
    explicit VolpackFrames(const FrameVolume &v);
    ~VolpackFrames();
    VolpackFrames(const VolpackFrames &) = delete;
    VolpackFrames &operator=(const VolpackFrames &) = delete;

    void set_camera(const FrameCamera &c); // the VP_VIEW matrix that gives render.h's screen map
    void set_light(const LightSetup &l);   // vpSetLight (no table work)
    void shade_table();                    // vpShadeTable
    void render();                         // vpRenderClassifiedVolume into the RGB image

    RgbImage image() const;                // the last frame, row 0 at the top
    size_t classified_bytes() const;       // VP_VIEW_X_SIZE + VP_VIEW_Y_SIZE + VP_VIEW_Z_SIZE
    size_t raw_bytes() const { return raw_.size() * 4; }
    double classify_seconds() const { return classify_s_; }

    static std::string setup_note();

private:
    struct Voxel;
    const FrameVolume &v_;
    void *vpc_ = nullptr; // vpContext
    std::vector<uint32_t> raw_;        // 4-byte VolPack voxels (struct Voxel), as words for alignment
    std::vector<float> value_table_, grad_table_, shade_table_;
    std::vector<uint8_t> image_;       // VolPack's RGB image, its row 0 at the bottom
    double classify_s_ = 0;
};

} // namespace vsh::bench
