// Image comparison with OpenImageIO's ImageBufAlgo::compare's numbers, computed in the program (not
// in the image module, image_module.h, so that compare does not load OpenImageIO), plus the heat
// map the compare report shows.
#pragma once

#include <cstddef>
#include <string>

#include "core/render/image_io.h"

namespace zs {

// OIIO's CompareResults' numbers.
struct CompareStats {
    double meanError = 0, rmsError = 0, psnr = 0, maxError = 0;
    int maxX = 0, maxY = 0, maxC = 0;
    size_t nWarn = 0, nFail = 0;
    bool error = false;  // the images could not be compared (sizes or channel counts differ)
};

CompareStats CompareImages(const Image &a, const Image &b, float failThreshold,
                           float warnThreshold);

// |a - b| per pixel, the largest channel difference mapped through a black-red-yellow-white ramp
// that saturates at `saturate`.
Image DifferenceHeatMap(const Image &a, const Image &b, float saturate);

// The first `channels` channels of img (e.g. drop POV-Ray's alpha, or take one of a grey image).
Image TakeChannels(const Image &img, int channels);

}  // namespace zs
