// The lean PNG writer (image_png.cpp) against the image module's reader: what the program writes
// without OpenImageIO must read back through OpenImageIO with the pixels it was given, encoded.
#include "core/render/image_png.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/render/image_compare.h"
#include "core/render/image_io.h"
#include "core/render/image_module.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

float Srgb(float v) {
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

fs::path Dir() { return TestOutputDir("image_png"); }

// A ramp over every channel, with alpha (when present) from 0 to 1 so that straight alpha,
// zero coverage and full coverage are all exercised; colour premultiplied as the film stores it.
Image Ramp(int channels) {
    Image img(37, 5, channels);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            float *p = img.At(x, y);
            const float a = channels == 4 ? float(x) / (img.width - 1) : 1.f;
            for (int c = 0; c < std::min(channels, 3); ++c)
                p[c] = a * std::fmod(0.013f * x + 0.31f * c + 0.17f * y, 1.f);
            if (channels == 4) p[3] = a;
        }
    return img;
}

TEST(ImagePng, ReadsBackWithThePixelsWritten) {
    for (int channels : {1, 3, 4})
        for (int bits : {8, 16})
            for (bool srgb : {true, false}) {
                SCOPED_TRACE("channels " + std::to_string(channels) + ", " + std::to_string(bits) +
                             " bit, " + (srgb ? "sRGB" : "linear"));
                const Image img = Ramp(channels);
                // A name per case: the module's reader caches files by name (OIIO's ImageCache).
                const std::string path =
                    (Dir() / ("ramp" + std::to_string(channels) + "-" + std::to_string(bits) +
                              (srgb ? "s" : "l") + ".png"))
                        .string();
                ImageWriteOptions o;
                o.bits = bits;
                o.srgb = srgb;
                ASSERT_FALSE(ImageWriteNeedsModule(path));
                ASSERT_EQ(WriteImage(path, img, o), "");
                Image back;
                std::string err;
                ASSERT_TRUE(ReadImage(path, &back, &err)) << err;
                ASSERT_EQ(back.width, img.width);
                ASSERT_EQ(back.height, img.height);
                ASSERT_EQ(back.channels, channels);
                // Against the image in memory, encoded: OIIO's reader premultiplies straight alpha
                // (in its own way, through the transfer function), so the colour is checked where
                // the film is opaque and the alpha everywhere.
                const float tol = 0.5f / (bits == 8 ? 255 : 65535) + 1e-6f;
                for (size_t p = 0; p < size_t(img.width) * img.height; ++p) {
                    const float *in = &img.pixels[p * channels];
                    const float *out = &back.pixels[p * channels];
                    const float a = channels == 4 ? in[3] : 1.f;
                    if (channels == 4) {
                        ASSERT_NEAR(out[3], a, tol) << "pixel " << p;
                    }
                    if (a < 1) continue;
                    for (int c = 0; c < std::min(channels, 3); ++c) {
                        const float want = srgb ? Srgb(in[c]) : in[c];
                        ASSERT_NEAR(out[c], want, tol) << "pixel " << p << " channel " << c;
                    }
                }
                // And against OpenImageIO's own PNG writer (the module's): every value the same.
                const std::string oiioPath = path.substr(0, path.size() - 4) + "-oiio.png";
                ASSERT_EQ(ImageModule().writeImage(oiioPath, img, o), "");
                Image ref;
                ASSERT_TRUE(ReadImage(oiioPath, &ref, &err)) << err;
                ASSERT_EQ(ref.pixels.size(), back.pixels.size());
                for (size_t i = 0; i < ref.pixels.size(); ++i)
                    ASSERT_EQ(back.pixels[i], ref.pixels[i]) << "value " << i;
                EXPECT_FALSE(fs::exists(TemporaryImagePath(path)));
            }
}

TEST(ImagePng, FailureLeavesNoFile) {
    const fs::path path = Dir() / "no-such-folder" / "x.png";
    const std::string err = WriteImage(path.string(), Ramp(3), {});
    EXPECT_NE(err.find("cannot open '" + path.string() + "' for writing"), std::string::npos)
        << err;
    EXPECT_FALSE(fs::exists(path));
}

// compare reads POV-Ray's images (8- or 16-bit grey or RGB) without loading OpenImageIO: the values
// must be the module's, exactly; files with alpha or a palette are left to the module.
TEST(ImagePng, PlainPngsReadAsTheModuleReadsThem) {
    for (int channels : {1, 2, 3, 4})
        for (int bits : {8, 16})
            for (bool srgb : {true, false}) {
                SCOPED_TRACE("channels " + std::to_string(channels) + ", " + std::to_string(bits) +
                             " bit, " + (srgb ? "sRGB" : "linear"));
                const std::string path =
                    (Dir() / ("plain" + std::to_string(channels) + "-" + std::to_string(bits) +
                              (srgb ? "s" : "l") + ".png"))
                        .string();
                ImageWriteOptions o;
                o.bits = bits;
                o.srgb = srgb;
                ASSERT_EQ(WriteImage(path, Ramp(channels), o), "");
                Image ours, theirs;
                std::string err;
                bool handled = true;
                const bool ok = ReadPlainPng(path, &ours, &err, &handled);
                EXPECT_EQ(handled, channels == 1 || channels == 3);
                if (!handled) continue;
                ASSERT_TRUE(ok) << err;
                ASSERT_TRUE(ImageModule().readImage(path, &theirs, &err, false)) << err;
                ASSERT_EQ(ours.width, theirs.width);
                ASSERT_EQ(ours.height, theirs.height);
                ASSERT_EQ(ours.channels, theirs.channels);
                for (size_t k = 0; k < ours.pixels.size(); ++k)
                    ASSERT_EQ(ours.pixels[k], theirs.pixels[k]) << "sample " << k;
            }
    // Not a PNG, and a PNG cut short: the first is the module's to judge; the second fails with
    // the file's name, and no image.
    const std::string text = (Dir() / "not-a.png").string(), cut = (Dir() / "cut.png").string();
    { std::ofstream(text) << "P3 1 1 255 0 0 0"; }
    Image img;
    std::string err;
    bool handled = true;
    EXPECT_FALSE(ReadPlainPng(text, &img, &err, &handled));
    EXPECT_FALSE(handled);
    const std::string whole = (Dir() / "plain3-8s.png").string();
    const auto size = fs::file_size(whole);
    fs::copy_file(whole, cut, fs::copy_options::overwrite_existing);
    fs::resize_file(cut, size - 40);
    EXPECT_FALSE(ReadImage(cut, &img, &err));
    EXPECT_NE(err.find("cut.png"), std::string::npos) << err;
}

// compare's numbers (image_compare.cpp) are OpenImageIO's ImageBufAlgo::compare's (the module's).
TEST(ImageCompare, NumbersAreOpenImageIOs) {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<float> u(0, 1);
    for (int channels : {1, 3, 4}) {
        Image a(29, 17, channels), b(29, 17, channels);
        for (size_t k = 0; k < a.pixels.size(); ++k) {
            a.pixels[k] = u(rng);
            // Mostly close, some far: every threshold has pixels on both sides.
            b.pixels[k] = a.pixels[k] + (u(rng) < 0.8f ? 1e-3f : 0.3f) * (u(rng) - 0.5f);
        }
        for (float fail : {0.5f, 0.02f, 1e-4f}) {
            const CompareStats ours = CompareImages(a, b, fail, fail / 2);
            const CompareStats theirs = ImageModule().compareImages(a, b, fail, fail / 2);
            SCOPED_TRACE("channels " + std::to_string(channels) + ", fail " + std::to_string(fail));
            EXPECT_EQ(ours.nFail, theirs.nFail);
            EXPECT_EQ(ours.nWarn, theirs.nWarn);
            EXPECT_EQ(ours.maxError, theirs.maxError);
            EXPECT_EQ(ours.maxX, theirs.maxX);
            EXPECT_EQ(ours.maxY, theirs.maxY);
            EXPECT_EQ(ours.maxC, theirs.maxC);
            EXPECT_NEAR(ours.meanError, theirs.meanError, 1e-12 * theirs.meanError);
            EXPECT_NEAR(ours.rmsError, theirs.rmsError, 1e-12 * theirs.rmsError);
            EXPECT_NEAR(ours.psnr, theirs.psnr, 1e-9 * std::abs(theirs.psnr));
        }
    }
    EXPECT_TRUE(CompareImages(Image(2, 2, 3), Image(2, 3, 3), 0.1f, 0.1f).error);
}

}  // namespace
}  // namespace zs
