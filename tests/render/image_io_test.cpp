// The transparent film on disk: straight alpha in PNG/TIFF (un-premultiplied in linear light, then
// sRGB-encoded), premultiplied RGBA in EXR, and JPEG refused.
#include "core/render/image_io.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

float Srgb(float v) {
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

// Pixels as stored in the file, alpha left unassociated.
std::vector<float> ReadRaw(const std::string &path, int *channels) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    const OIIO::ImageSpec &spec = in->spec();
    *channels = spec.nchannels;
    std::vector<float> v(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, v.data()));
    return v;
}

// Three pixels of a premultiplied film: covered, half covered, background.
Image Film() {
    Image img(3, 1, 4);
    const float px[3][4] = {{0.5f, 0.25f, 1.f, 1.f}, {0.2f, 0.1f, 0.05f, 0.5f}, {0, 0, 0, 0}};
    for (int x = 0; x < 3; ++x)
        for (int c = 0; c < 4; ++c) img.At(x, 0)[c] = px[x][c];
    return img;
}

fs::path Dir() { return TestOutputDir("image_io"); }

TEST(ImageIo, TransparentPngAndTiffHaveStraightAlpha) {
    for (const char *name : {"film.png", "film.tif"})
        for (int bits : {8, 16}) {
            std::string path = (Dir() / name).string();
            ImageWriteOptions o;
            o.bits = bits;
            ASSERT_EQ(WriteImage(path, Film(), o), "");
            int nc = 0;
            std::vector<float> v = ReadRaw(path, &nc);
            ASSERT_EQ(nc, 4) << name;
            const float tol = bits == 8 ? 0.51f / 255 : 0.51f / 65535;  // one rounding step
            SCOPED_TRACE(std::string(name) + " " + std::to_string(bits));
            EXPECT_NEAR(v[0], Srgb(0.5f), tol);
            EXPECT_NEAR(v[2], 1.f, tol);
            EXPECT_NEAR(v[3], 1.f, tol);
            // Half covered: the colour is 0.2 / 0.5 = 0.4 straight, encoded after dividing.
            EXPECT_NEAR(v[4], Srgb(0.4f), tol);
            EXPECT_NEAR(v[5], Srgb(0.2f), tol);
            EXPECT_NEAR(v[7], 0.5f, tol);
            for (int c = 8; c < 12; ++c) EXPECT_EQ(v[c], 0.f);
        }
}

TEST(ImageIo, TransparentExrIsPremultiplied) {
    std::string path = (Dir() / "film.exr").string();
    ASSERT_EQ(WriteImage(path, Film(), {}), "");
    int nc = 0;
    std::vector<float> v = ReadRaw(path, &nc);
    ASSERT_EQ(nc, 4);
    Image f = Film();
    for (size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], f.pixels[i], 1e-3) << i;
}

TEST(ImageIo, JpegRefusesAlpha) {
    fs::path path = Dir() / "film.jpg";
    fs::remove(path);
    EXPECT_NE(WriteImage(path.string(), Film(), {}).find("alpha"), std::string::npos);
    EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace zs
