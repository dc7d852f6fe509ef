// Work splitting end to end: render --region/--crop/--tile writes windows that stitch puts back
// into exactly the image a whole render writes, and every bad request is refused with no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/render/image_io.h"
#include "core/render/stitch.h"
#include "tests/cli/run_zeroset.h"
#include "tests/test_output.h"

namespace {

namespace fs = std::filesystem;

using zs::test::RunResult;
using zs::test::RunZeroset;

fs::path TempDir(const std::string &name) { return zs::FreshTestOutputDir("tiles", name); }

const std::string kScene = std::string(ZEROSET_SOURCE_DIR) + "/scenes/sphere_plane.yaml";
constexpr int kWidth = 64, kHeight = 48;

std::string Render(const fs::path &out, const std::string &extra) {
    return "render " + kScene + " --width " + std::to_string(kWidth) + " --height " +
           std::to_string(kHeight) + " -q -o " + out.string() + " " + extra;
}

// Renders or fails the test.
void MustRender(const fs::path &out, const std::string &extra) {
    RunResult r = RunZeroset(Render(out, extra));
    ASSERT_EQ(r.status, 0) << extra << ": " << r.output;
    ASSERT_TRUE(fs::exists(out)) << out;
}

std::string Stitch(const fs::path &out, const std::vector<fs::path> &tiles) {
    std::string cmd = "stitch -o " + out.string();
    for (const fs::path &t : tiles) cmd += " " + t.string();
    return cmd;
}

// The two files hold the same pixels: the same samples bit for bit, as stored and decoded.
void ExpectSamePixels(const fs::path &a, const fs::path &b) {
    zs::StoredImage sa, sb;
    std::string err;
    ASSERT_TRUE(zs::ReadStoredImage(a.string(), &sa, &err)) << err;
    ASSERT_TRUE(zs::ReadStoredImage(b.string(), &sb, &err)) << err;
    EXPECT_EQ(sa.width, sb.width);
    EXPECT_EQ(sa.height, sb.height);
    EXPECT_EQ(sa.channels, sb.channels);
    EXPECT_EQ(sa.sampleType, sb.sampleType);
    EXPECT_EQ(sa.format, sb.format);
    EXPECT_EQ(sa.channelNames, sb.channelNames);
    EXPECT_TRUE(sa.bytes == sb.bytes) << a << " and " << b << " differ in their samples";
    zs::Image ia, ib;
    ASSERT_TRUE(zs::ReadImage(a.string(), &ia, &err)) << err;
    ASSERT_TRUE(zs::ReadImage(b.string(), &ib, &err)) << err;
    ASSERT_EQ(ia.pixels.size(), ib.pixels.size());
    size_t differing = 0;
    for (size_t i = 0; i < ia.pixels.size(); ++i) differing += ia.pixels[i] != ib.pixels[i];
    EXPECT_EQ(differing, 0u) << a << " and " << b << " decode differently";
}

// The two files are the same bytes: stitch writes PNG and EXR with the encoder a whole render
// uses, so a stitched frame is indistinguishable from one rendered whole.
void ExpectSameBytes(const fs::path &a, const fs::path &b) {
    auto bytes = [](const fs::path &p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_TRUE(bytes(a) == bytes(b)) << a << " and " << b << " are not the same bytes";
}

TEST(Tile, WindowsPartitionTheImageIntoBands) {
    for (int h : {1, 2, 7, 47, 48, 100})
        for (int n = 1; n <= h; ++n) {
            int next = 0;
            for (int i = 0; i < n; ++i) {
                zs::PixelWindow w = zs::TileWindow(i, n, 64, h);
                EXPECT_EQ(w.x0, 0);
                EXPECT_EQ(w.x1, 64);
                EXPECT_EQ(w.y0, next) << i << "/" << n << " of " << h;
                EXPECT_EQ(w.Height(), h / n + (i < h % n ? 1 : 0)) << i << "/" << n << " of " << h;
                next = w.y1;
            }
            EXPECT_EQ(next, h) << n << " tiles of " << h;
        }
}

TEST(Tile, WindowMetadataRoundTrips) {
    zs::PixelWindow w{3, 4, 30, 40}, back;
    int fw = 0, fh = 0;
    const std::string text = zs::FormatWindow(w, 64, 48);
    EXPECT_EQ(text, "3,4,30,40,64,48");
    ASSERT_TRUE(zs::ParseWindow(text, &back, &fw, &fh));
    EXPECT_EQ(back.x0, 3);
    EXPECT_EQ(back.y1, 40);
    EXPECT_EQ(fw, 64);
    EXPECT_EQ(fh, 48);
    for (const char *bad : {"", "1,2,3,4,5", "1,2,3,4,5,6,7", "1,2,3,4,5,6x", "a,b,c,d,e,f"})
        EXPECT_FALSE(zs::ParseWindow(bad, &back, &fw, &fh)) << bad;
}

struct Format {
    const char *name, *ext, *args;
    int tiles;
};

class StitchFormats : public testing::TestWithParam<Format> {};

TEST_P(StitchFormats, TilesStitchToTheWholeRender) {
    const Format f = GetParam();
    fs::path d = TempDir(std::string("tiles-") + f.name);
    fs::path whole = d / (std::string("whole") + f.ext),
             stitched = d / (std::string("out") + f.ext);
    MustRender(whole, f.args);
    std::vector<fs::path> tiles;
    for (int i = f.tiles - 1; i >= 0; --i) {  // any order
        tiles.push_back(d / ("tile" + std::to_string(i) + f.ext));
        MustRender(tiles.back(), std::string(f.args) + " --tile " + std::to_string(i) + "/" +
                                     std::to_string(f.tiles));
    }
    RunResult r = RunZeroset(Stitch(stitched, tiles));
    ASSERT_EQ(r.status, 0) << r.output;
    ExpectSamePixels(whole, stitched);
    ExpectSameBytes(whole, stitched);
}

TEST_P(StitchFormats, RegionsStitchToTheWholeRender) {
    const Format f = GetParam();
    fs::path d = TempDir(std::string("regions-") + f.name);
    fs::path whole = d / (std::string("whole") + f.ext),
             stitched = d / (std::string("out") + f.ext);
    fs::path left = d / (std::string("left") + f.ext), right = d / (std::string("right") + f.ext);
    MustRender(whole, f.args);
    // Side by side, one through the old name.
    MustRender(left, std::string(f.args) + " --region 0,0,27,48");
    MustRender(right, std::string(f.args) + " --crop 27,0,64,48");
    RunResult r = RunZeroset(Stitch(stitched, {left, right}));
    ASSERT_EQ(r.status, 0) << r.output;
    ExpectSamePixels(whole, stitched);
    ExpectSameBytes(whole, stitched);
}

INSTANTIATE_TEST_SUITE_P(
    Stitch, StitchFormats,
    testing::Values(Format{"png8", ".png", "", 3}, Format{"png8_uneven", ".png", "", 5},
                    Format{"png16", ".png", "--bits 16", 3}, Format{"exr", ".exr", "", 3},
                    Format{"png_alpha", ".png", "--transparent --aa 2", 3},
                    Format{"exr_alpha", ".exr", "--transparent --aa 2", 3}),
    [](const testing::TestParamInfo<Format> &i) { return std::string(i.param.name); });

TEST(Tile, OneTileIsTheWholeRender) {
    fs::path d = TempDir("one");
    MustRender(d / "whole.png", "");
    MustRender(d / "tile.png", "--tile 0/1");
    ExpectSamePixels(d / "whole.png", d / "tile.png");
    RunResult r = RunZeroset(Stitch(d / "out.png", {d / "tile.png"}));
    ASSERT_EQ(r.status, 0) << r.output;
    ExpectSamePixels(d / "whole.png", d / "out.png");
}

TEST(Tile, TilesRecordTheirWindow) {
    fs::path d = TempDir("metadata");
    MustRender(d / "t.png", "--tile 1/3");
    MustRender(d / "t.exr", "--region 5,6,20,30");
    zs::StoredImage png, exr;
    std::string err;
    ASSERT_TRUE(zs::ReadStoredImage((d / "t.png").string(), &png, &err)) << err;
    ASSERT_TRUE(zs::ReadStoredImage((d / "t.exr").string(), &exr, &err)) << err;
    using Text = std::vector<std::pair<std::string, std::string>>;
    EXPECT_EQ(png.text, (Text{{"zeroset:window", "0,16,64,32,64,48"}}));
    EXPECT_EQ(exr.text, (Text{{"zeroset:window", "5,6,20,30,64,48"}}));
    EXPECT_EQ(png.height, 16);
}

TEST(Tile, HelpNamesTheOptionsAndWhatStitchLeavesOut) {
    RunResult r = RunZeroset("render --help");
    EXPECT_EQ(r.status, 0);
    for (const char *flag : {"--region", "--crop", "--tile"})
        EXPECT_NE(r.output.find(flag), std::string::npos) << flag << ": " << r.output;
    r = RunZeroset("stitch --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.output.find("--aov outputs are not stitched yet"), std::string::npos) << r.output;
}

TEST(Tile, BadTilesAreRefused) {
    fs::path d = TempDir("bad-tile");
    for (const char *bad : {"3/3", "0/0", "-1/3", "0/-2", "0/49", "a/b", "1/2x", "1", "1/", "/2",
                            "1/2/3", "+1/2", "1.5/3", "99999999999/2", "0/99999999999"}) {
        // --tile=VALUE: a value that starts with '-' is the option's, not an option of its own.
        RunResult r = RunZeroset(Render(d / "out.png", std::string("--tile='") + bad + "'"));
        EXPECT_NE(r.status, 0) << bad << ": " << r.output;
        EXPECT_NE(
            r.output.find("zeroset: error: --tile expects I/N with 0 <= I < N <= height, got '" +
                          std::string(bad) + "'"),
            std::string::npos)
            << bad << ": " << r.output;
        EXPECT_FALSE(fs::exists(d / "out.png")) << bad;
    }
    // The height is the one rendered: 48 tiles of 48 rows are fine.
    MustRender(d / "last.png", "--tile 47/48");
}

TEST(Tile, WindowOptionsAreExclusive) {
    fs::path d = TempDir("exclusive");
    struct Case {
        const char *args, *message;
    };
    for (const Case &c :
         {Case{"--tile 0/2 --region 0,0,8,8", "--tile cannot be combined with --region or --crop"},
          Case{"--tile 0/2 --crop 0,0,8,8", "--tile cannot be combined with --region or --crop"},
          Case{"--region 0,0,8,8 --crop 0,0,8,8", "--crop is the old name of --region"}}) {
        RunResult r = RunZeroset(Render(d / "out.png", c.args));
        EXPECT_NE(r.status, 0) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
        EXPECT_FALSE(fs::exists(d / "out.png")) << c.args;
    }
    for (const char *bad : {"0,0,65,48", "1,2,3", "5,5,5,10"}) {
        RunResult r = RunZeroset(Render(d / "out.png", std::string("--region ") + bad));
        EXPECT_NE(r.status, 0) << bad;
        EXPECT_NE(r.output.find("--region"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(d / "out.png")) << bad;
    }
}

// Each refusal names the problem and writes nothing. A folder per test, since ctest runs the
// tests of one suite in parallel processes.
class StitchErrors : public testing::Test {
  protected:
    void SetUp() override {
        dir = TempDir(std::string("stitch-errors-") +
                      testing::UnitTest::GetInstance()->current_test_info()->name());
        for (int i = 0; i < 3; ++i) MustRender(Tile(i), "--tile " + std::to_string(i) + "/3");
    }
    static fs::path Tile(int i) { return dir / ("tile" + std::to_string(i) + ".png"); }

    // Stitching `tiles` fails with `message` in the output and leaves no output file.
    static void ExpectRefused(const std::vector<fs::path> &tiles, const std::string &message,
                              const std::string &out = "out.png") {
        RunResult r = RunZeroset(Stitch(dir / out, tiles));
        EXPECT_NE(r.status, 0) << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(dir / out));
        for (const fs::directory_entry &e : fs::directory_iterator(dir))
            EXPECT_EQ(e.path().filename().string().find(".zeroset-tmp"), std::string::npos)
                << e.path();
    }
    static fs::path dir;
};
fs::path StitchErrors::dir;

TEST_F(StitchErrors, MissingRows) {
    ExpectRefused({Tile(0), Tile(2)},
                  "the tiles do not cover the 64x48 image: 1024 pixels in rows 16-31 belong to no "
                  "tile (the first at x=0, y=16)");
}

TEST_F(StitchErrors, MissingPixelsOfRows) {
    // A region leaves the right part of its rows uncovered.
    MustRender(dir / "part.png", "--region 0,16,40,32");
    ExpectRefused({Tile(0), dir / "part.png", Tile(2)},
                  "384 pixels in rows 16-31 belong to no tile (the first at x=40, y=16)");
    fs::remove(dir / "part.png");
}

TEST_F(StitchErrors, OverlappingTiles) {
    MustRender(dir / "band.png", "--region 0,10,64,20");
    ExpectRefused(
        {Tile(0), Tile(1), Tile(2), dir / "band.png"},
        "(0,0,64,16) and '" + (dir / "band.png").string() + "' (0,10,64,20) overlap in 0,10,64,16");
    ExpectRefused({Tile(0), Tile(0), Tile(1), Tile(2)}, "overlap in 0,0,64,16");
}

TEST_F(StitchErrors, TilesOfDifferentImages) {
    MustRender(dir / "t16.png", "--bits 16 --tile 1/3");
    MustRender(dir / "alpha.png", "--transparent --tile 1/3");
    MustRender(dir / "t1.exr", "--tile 1/3");
    RunResult r = RunZeroset("render " + kScene + " -q --width 64 --height 40 --tile 1/2 -o " +
                             (dir / "small.png").string());
    ASSERT_EQ(r.status, 0) << r.output;
    ExpectRefused({Tile(0), dir / "small.png", Tile(2)}, "full size 64x40 against 64x48");
    ExpectRefused({Tile(0), dir / "t16.png", Tile(2)}, "samples uint16 against uint8");
    ExpectRefused({Tile(0), dir / "alpha.png", Tile(2)}, "channels 4 against 3");
    ExpectRefused({Tile(0), dir / "t1.exr", Tile(2)}, "not tiles of one image");
}

TEST_F(StitchErrors, ImagesWithoutAWindow) {
    MustRender(dir / "whole.png", "");
    ExpectRefused({dir / "whole.png"}, "has no zeroset:window metadata");
    ExpectRefused({Tile(0), dir / "nonexistent.png"}, "cannot read the tile");
}

TEST_F(StitchErrors, OutputOfAnotherFormat) {
    ExpectRefused({Tile(0), Tile(1), Tile(2)}, "stitch copies samples, it does not convert them",
                  "out.exr");
    ExpectRefused({Tile(0), Tile(1), Tile(2)}, "must end in .png or .exr", "out.jpg");
}

TEST_F(StitchErrors, NoTilesIsAUsageError) {
    RunResult r = RunZeroset("stitch -o " + (dir / "out.png").string());
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

}  // namespace
