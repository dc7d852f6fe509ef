// Stitching windows of an image back together (stitch.h). The samples are moved as bytes, in the
// files' own type, so nothing is decoded to float and encoded again: a stitched image has exactly
// the bits of a whole render, whatever the transfer function, bit depth or alpha.
#include "core/render/stitch.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/render/image_exr.h"
#include "core/render/image_io.h"
#include "core/render/image_png.h"

namespace zs {

namespace {

namespace fs = std::filesystem;

std::string Lower(std::string s) {
    for (char &c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The OIIO format name a file of this extension has, or "" for none that stitch writes.
std::string FormatOfExtension(const std::string &path) {
    const std::string ext = Lower(fs::path(path).extension().string());
    if (ext == ".png") return "png";
    if (ext == ".exr") return "openexr";
    return "";  // TIFF and JPEG keep no window (WriteImage drops the text), so no tiles of theirs
}

std::string WindowText(const PixelWindow &w) {
    return std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," +
           std::to_string(w.y1);
}

// "3", "3-7": a range of rows.
std::string RowRange(int first, int last) {
    return first == last ? std::to_string(first)
                         : std::to_string(first) + "-" + std::to_string(last);
}

struct Tile {
    std::string path;
    StoredImage image;
    PixelWindow window;
};

// Why `tiles` (checked to be of one w x h image, none overlapping) do not cover it, or "".
std::string MissingPixels(const std::vector<Tile> &tiles, int w, int h) {
    std::vector<std::string> ranges;  // rows with a gap, as ranges
    long long missing = 0;
    int firstX = -1, firstY = -1, rangeStart = -1;
    std::vector<std::pair<int, int>> spans;
    for (int y = 0; y <= h; ++y) {
        bool gap = false;
        if (y < h) {
            spans.clear();
            for (const Tile &t : tiles)
                if (t.window.y0 <= y && y < t.window.y1)
                    spans.emplace_back(t.window.x0, t.window.x1);
            std::sort(spans.begin(), spans.end());
            int x = 0;  // the first pixel of the row not yet seen covered
            for (auto [x0, x1] : spans) {
                if (x0 > x) {
                    gap = true;
                    missing += x0 - x;
                    if (firstY < 0) firstX = x, firstY = y;
                }
                x = x1;
            }
            if (x < w) {
                gap = true;
                missing += w - x;
                if (firstY < 0) firstX = x, firstY = y;
            }
        }
        if (gap && rangeStart < 0) rangeStart = y;
        if (!gap && rangeStart >= 0) {
            ranges.push_back(RowRange(rangeStart, y - 1));
            rangeStart = -1;
        }
    }
    if (missing == 0) return "";
    std::string rows;
    for (size_t i = 0; i < ranges.size() && i < 8; ++i) rows += (i ? ", " : "") + ranges[i];
    if (ranges.size() > 8) rows += ", ...";
    return "the tiles do not cover the " + std::to_string(w) + "x" + std::to_string(h) +
           " image: " + std::to_string(missing) + " pixel" + (missing == 1 ? "" : "s") + " in row" +
           (rows.find_first_of(",-") == std::string::npos ? " " : "s ") + rows +
           " belong to no tile (the first at x=" + std::to_string(firstX) +
           ", y=" + std::to_string(firstY) + ")";
}

}  // namespace

std::string FormatWindow(const PixelWindow &window, int width, int height) {
    return WindowText(window) + "," + std::to_string(width) + "," + std::to_string(height);
}

bool ParseWindow(const std::string &text, PixelWindow *window, int *width, int *height) {
    PixelWindow w;
    int fw = 0, fh = 0, used = -1;
    if (std::sscanf(text.c_str(), "%d,%d,%d,%d,%d,%d%n", &w.x0, &w.y0, &w.x1, &w.y1, &fw, &fh,
                    &used) != 6 ||
        used != int(text.size()))
        return false;
    *window = w;
    *width = fw;
    *height = fh;
    return true;
}

PixelWindow TileWindow(int index, int count, int width, int height) {
    const int rows = height / count, taller = height % count;
    // Bands before `index`: `index` of them have `rows` rows, min(index, taller) one more.
    const int y0 = index * rows + std::min(index, taller);
    return PixelWindow{0, y0, width, y0 + rows + (index < taller ? 1 : 0)};
}

std::string StitchTiles(const std::vector<std::string> &paths, const std::string &out) {
    if (paths.empty()) return "no tiles to stitch";
    const std::string outFormat = FormatOfExtension(out);
    if (outFormat.empty())
        return "the output '" + out + "' must end in .png or .exr (the tiles' format)";
    std::error_code ec;
    for (const std::string &p : paths)
        if (fs::equivalent(p, out, ec))
            return "refusing to overwrite the tile '" + p + "' with the output '" + out + "'";
    if (fs::is_directory(out, ec)) return "the output '" + out + "' is a folder, not a file";

    std::vector<Tile> tiles(paths.size());
    int fullW = 0, fullH = 0;
    for (size_t i = 0; i < paths.size(); ++i) {
        Tile &t = tiles[i];
        t.path = paths[i];
        std::string err;
        if (!ReadStoredImage(t.path, &t.image, &err))
            return "cannot read the tile '" + t.path + "': " + err;
        std::string text;
        for (const auto &[key, value] : t.image.text)
            if (key == kWindowKey) text = value;
        int w = 0, h = 0;
        if (text.empty())
            return "'" + t.path + "' has no " + kWindowKey +
                   " metadata (render --region and --tile record it in the .png and .exr files "
                   "they write)";
        if (!ParseWindow(text, &t.window, &w, &h))
            return "'" + t.path + "': malformed " + kWindowKey + " '" + text +
                   "' (expected X0,Y0,X1,Y1,W,H)";
        const PixelWindow &win = t.window;
        if (w < 1 || h < 1 || win.x0 < 0 || win.y0 < 0 || win.x1 > w || win.y1 > h ||
            win.x0 >= win.x1 || win.y0 >= win.y1)
            return "'" + t.path + "': the window " + text + " is not inside its " +
                   std::to_string(w) + "x" + std::to_string(h) + " image";
        if (win.Width() != t.image.width || win.Height() != t.image.height)
            return "'" + t.path + "' is " + std::to_string(t.image.width) + "x" +
                   std::to_string(t.image.height) + " but its window " + WindowText(win) + " is " +
                   std::to_string(win.Width()) + "x" + std::to_string(win.Height());
        if (i == 0) {
            fullW = w, fullH = h;
            continue;
        }
        const Tile &first = tiles[0];
        const StoredImage &a = first.image, &b = t.image;
        auto differ = [&](const std::string &what, const std::string &va, const std::string &vb) {
            return "'" + t.path + "' and '" + first.path + "' are not tiles of one image: " + what +
                   " " + vb + " against " + va;
        };
        if (w != fullW || h != fullH)
            return differ("full size", std::to_string(fullW) + "x" + std::to_string(fullH),
                          std::to_string(w) + "x" + std::to_string(h));
        if (b.channels != a.channels || b.channelNames != a.channelNames)
            return differ("channels", std::to_string(a.channels), std::to_string(b.channels));
        if (b.sampleType != a.sampleType) return differ("samples", a.sampleType, b.sampleType);
        if (b.format != a.format) return differ("format", a.format, b.format);
        if (b.colorSpace != a.colorSpace) return differ("colour space", a.colorSpace, b.colorSpace);
    }
    const StoredImage &proto = tiles[0].image;
    if (proto.format != outFormat)
        return "the tiles are " + proto.format + " files but the output '" + out +
               "' names another format: stitch copies samples, it does not convert them";

    for (size_t i = 0; i < tiles.size(); ++i)
        for (size_t j = i + 1; j < tiles.size(); ++j) {
            const PixelWindow &a = tiles[i].window, &b = tiles[j].window;
            const PixelWindow both{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                                   std::min(a.y1, b.y1)};
            if (both.x0 < both.x1 && both.y0 < both.y1)
                return "the tiles '" + tiles[i].path + "' (" + WindowText(a) + ") and '" +
                       tiles[j].path + "' (" + WindowText(b) + ") overlap in " + WindowText(both);
        }
    if (std::string err = MissingPixels(tiles, fullW, fullH); !err.empty()) return err;

    StoredImage full = proto;
    full.width = fullW;
    full.height = fullH;
    full.text.clear();  // the whole image is no window
    const size_t pixelBytes = size_t(proto.channels) * proto.sampleBytes;
    full.bytes.assign(size_t(fullW) * fullH * pixelBytes, 0);
    for (const Tile &t : tiles) {
        const size_t rowBytes = size_t(t.window.Width()) * pixelBytes;
        for (int y = 0; y < t.window.Height(); ++y)
            std::memcpy(
                full.bytes.data() + (size_t(t.window.y0 + y) * fullW + t.window.x0) * pixelBytes,
                t.image.bytes.data() + size_t(y) * rowBytes, rowBytes);
    }
    // PNG and EXR through the program's own writers, which a whole render uses: the same bytes.
    if (full.format == "png") return WriteStoredPng(out, full);
    if (full.format == "openexr") return WriteStoredExr(out, full);
    return WriteStoredImage(out, full);
}

}  // namespace zs
