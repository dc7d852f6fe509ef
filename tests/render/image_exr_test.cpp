// The lean EXR writer (image_exr.cpp) against the image module's reader: the beauty in half float
// and the layered (Blender) file in float read back through OpenImageIO with the values written.
#include "core/render/image_exr.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/render/image_io.h"
#include "core/render/image_module.h"
#include "core/render/image_png.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

fs::path Dir() { return TestOutputDir("image_exr"); }

// Values EXR must keep: negative, above 1, tiny, and a depth-like large number.
Image Values(int channels) {
    Image img(23, 4, channels);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = std::sin(0.7f * float(i)) * (i % 5 == 0 ? 1e4f : i % 3 == 0 ? 1e-3f : 2.f);
    return img;
}

TEST(ImageExr, BeautyReadsBackAsHalf) {
    for (int channels : {1, 3, 4}) {
        SCOPED_TRACE(channels);
        const Image img = Values(channels);
        // A name per case: the module's reader caches files by name (OIIO's ImageCache).
        const std::string path = (Dir() / ("beauty" + std::to_string(channels) + ".exr")).string();
        ASSERT_FALSE(ImageWriteNeedsModule(path));
        ASSERT_EQ(WriteImage(path, img, {}), "");
        Image back;
        std::vector<std::string> names;
        std::string err;
        ASSERT_TRUE(ReadImageChannels(path, &back, &names, &err)) << err;
        ASSERT_EQ(back.width, img.width);
        ASSERT_EQ(back.height, img.height);
        ASSERT_EQ(back.channels, channels);
        const std::vector<std::string> want = channels == 1 ? std::vector<std::string>{"Y"}
                                              : channels == 3
                                                  ? std::vector<std::string>{"R", "G", "B"}
                                                  : std::vector<std::string>{"R", "G", "B", "A"};
        EXPECT_EQ(names, want);
        // Half float: 11 significant bits, and subnormal below 6.1e-5.
        for (size_t i = 0; i < img.pixels.size(); ++i)
            ASSERT_NEAR(back.pixels[i], img.pixels[i],
                        std::max(std::abs(img.pixels[i]) / 2048, 3e-8f))
                << i;
        // And against OpenImageIO's own EXR writer (the module's): every value the same.
        const std::string oiioPath = path.substr(0, path.size() - 4) + "-oiio.exr";
        ASSERT_EQ(ImageModule().writeImage(oiioPath, img, {}), "");
        Image ref;
        ASSERT_TRUE(ReadImage(oiioPath, &ref, &err)) << err;
        ASSERT_EQ(ref.pixels.size(), back.pixels.size());
        for (size_t i = 0; i < ref.pixels.size(); ++i)
            ASSERT_EQ(back.pixels[i], ref.pixels[i]) << i;
        EXPECT_FALSE(fs::exists(TemporaryImagePath(path)));
    }
}

TEST(ImageExr, LayeredChannelsReadBackExactly) {
    const Image rgba = Values(4), z = Values(1);
    // Longer than EXR 1's 31 characters, as Blender view layers make them.
    const std::string layer = "A view layer with a long name.001.";
    const std::vector<ExrChannel> channels = {{layer + "Combined.R", &rgba, 0},
                                              {layer + "Combined.G", &rgba, 1},
                                              {layer + "Combined.B", &rgba, 2},
                                              {layer + "Combined.A", &rgba, 3},
                                              {layer + "Depth.Z", &z, 0}};
    const std::string path = (Dir() / "layered.exr").string();
    ASSERT_EQ(WriteLayeredExr(path, channels), "");
    Image back;
    std::vector<std::string> names;
    std::string err;
    ASSERT_TRUE(ReadImageChannels(path, &back, &names, &err)) << err;
    ASSERT_EQ(back.channels, int(channels.size()));
    for (size_t k = 0; k < channels.size(); ++k) {
        // The reader's order is its own: find each channel by name.
        auto at = std::find(names.begin(), names.end(), channels[k].name);
        ASSERT_NE(at, names.end()) << channels[k].name;
        const int c = int(at - names.begin());
        const Image &src = *channels[k].image;
        for (int p = 0; p < back.width * back.height; ++p)
            ASSERT_EQ(back.pixels[size_t(p) * back.channels + c],
                      src.pixels[size_t(p) * src.channels + channels[k].channel])
                << channels[k].name << " pixel " << p;
    }
}

TEST(ImageExr, FailureLeavesNoFile) {
    const fs::path path = Dir() / "no-such-folder" / "x.exr";
    const std::string err = WriteImage(path.string(), Values(3), {});
    EXPECT_NE(err.find("cannot open '" + path.string() + "' for writing"), std::string::npos)
        << err;
    EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace zs
