// panel_check.cpp - make view-check's helper: is a screenshot pixel for pixel one panel of another image (vsh render --compare's heat map)?
//
// Usage: panel_check SHOT.png COMPOSITE.png X Y
// Exit 0 when every pixel of SHOT equals COMPOSITE's pixel at (X + x, Y + y); else 1, with the
// count of differing pixels on stdout.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace {

bool read_rgb(const char *path, int &w, int &h, std::vector<unsigned char> &rgb)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::printf("panel_check: %s: cannot open\n", path);
        return false;
    }
    const OIIO::ImageSpec &spec = in->spec();
    w = spec.width;
    h = spec.height;
    rgb.resize(static_cast<size_t>(w) * h * 3);
    const bool ok = spec.nchannels == 3 && in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data());
    if (!ok)
        std::printf("panel_check: %s: not an RGB image\n", path);
    in->close();
    return ok;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 5) {
        std::printf("usage: panel_check SHOT.png COMPOSITE.png X Y\n");
        return 2;
    }
    int sw = 0, sh = 0, cw = 0, ch = 0;
    std::vector<unsigned char> shot, composite;
    if (!read_rgb(argv[1], sw, sh, shot) || !read_rgb(argv[2], cw, ch, composite))
        return 2;
    const int x0 = std::atoi(argv[3]), y0 = std::atoi(argv[4]);
    if (x0 < 0 || y0 < 0 || x0 + sw > cw || y0 + sh > ch) {
        std::printf("panel_check: a %dx%d panel at (%d, %d) does not fit the %dx%d image\n", sw, sh, x0, y0, cw, ch);
        return 1;
    }
    long differing = 0;
    for (int y = 0; y < sh; ++y)
        for (int x = 0; x < sw; ++x)
            for (int c = 0; c < 3; ++c)
                if (shot[(static_cast<size_t>(y) * sw + x) * 3 + c]
                    != composite[(static_cast<size_t>(y0 + y) * cw + x0 + x) * 3 + c]) {
                    ++differing;
                    c = 3;
                }
    if (differing) {
        std::printf("panel_check: %ld of %d pixels differ\n", differing, sw * sh);
        return 1;
    }
    return 0;
}
