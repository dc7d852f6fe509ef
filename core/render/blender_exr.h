// Blender's multilayer OpenEXR layout, what RenderResult.load_from_file() reads (a single-layer EXR
// loads as black without an error). Channels are named <ViewLayer>.<Pass>.<channel>:
//   Combined.R/G/B/A  linear; premultiplied with alpha = coverage on a transparent film, else the
//                     background shows and alpha is 1
//   Depth.Z           planar camera depth (RenderResult::cameraDepth), kBlenderNoHitDepth where
//                     nothing is hit, as Blender writes for the background
//   Normal.X/Y/Z      the camera-facing shading normal in Blender's world axes, 0 where nothing is
//                     hit. Blender is right-handed z-up, zeroset (POV-Ray) left-handed y-up; the
//                     add-on converts points with (x, y, z)_blender = (x, z, y)_zeroset, a swap of
//                     y and z that also flips the handedness, so normals take the same swap.
// All channels are 32-bit float; rows are written top-down and OIIO/OpenEXR record the data window,
// so Blender's bottom-up rows come out right.
#pragma once

#include <string>

#include "core/render/render.h"

namespace zs {

constexpr float kBlenderNoHitDepth = 1e10f;

struct BlenderPasses {
    Image combined;  // RGBA
    Image depth;     // 1 channel
    Image normal;    // XYZ, Blender axes
};

// From a render made with options.geometry (and options.transparent for a transparent film).
BlenderPasses MakeBlenderPasses(const RenderResult &result);

// Writes the passes as `<viewLayer>.Combined.R`, ... Returns an empty string or the error.
std::string WriteBlenderExr(const std::string &path, const BlenderPasses &passes,
                            const std::string &viewLayer = "ViewLayer");

// Reads a multilayer EXR written by Blender (or by WriteBlenderExr): the Combined, Depth and, when
// present, Normal passes of `viewLayer`, or of the first layer that has a Combined.A channel when
// `viewLayer` is empty. A missing Normal pass (Workbench writes none) leaves `normal` empty (0x0);
// a missing Combined RGBA or Depth.Z is an error. Returns an empty string or the error.
std::string ReadBlenderExr(const std::string &path, BlenderPasses *passes,
                           const std::string &viewLayer = "");

}  // namespace zs
