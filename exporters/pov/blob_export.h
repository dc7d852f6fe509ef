// POV-Ray export of metaballs. The POV-Ray kernel with a sum blend and point, segment
// or ellipsoid components becomes a `blob` (exact: the same field); everything else becomes an
// `isosurface` of T − field with a max_gradient computed from the kernels' maximum slopes, so it
// is a true Lipschitz bound (POV-Ray leaves holes where it is underestimated).
// Animated blobs write their tracks as SDL over `clock` (= the native time in seconds).
#pragma once

#include <functional>
#include <string>

#include "core/model/scene.h"

namespace zs {

// The object's opening text ("blob {" or the declarations and "isosurface {") and its body,
// each line indented by `indent` levels; the caller writes the modifiers and the closing brace.
// `scale` bounds the object's transform stretch (for the isosurface accuracy); `exposed` says
// the interior may show (CSG, clipping: all_intersections). `id` keeps declared names unique.
// `sturm`: POV-Ray's Sturm solver for a blob written as a POV-Ray blob (ObjectDesc::povSturm).
// `textureText` writes a component's own material (its texture statements, in the blob's space);
// an isosurface cannot hold them, and says so in a comment.
std::string ExportBlobPov(const BlobDesc &blob, const FileLoc &loc, int indent, double scale,
                          bool exposed, int id, bool sturm = true,
                          const std::function<std::string(const Material &)> &textureText = {});
std::string ExportBlobTreePov(const BlobTreeDesc &tree, const FileLoc &loc, int indent,
                              double scale, bool exposed, int id);

// Safe Lipschitz bound of the exported isosurface function (object units) over its container, and
// that function (threshold − the blended, possibly clamped terms) evaluated natively; for tests.
double BlobMaxGradient(const BlobDesc &blob);
double BlobExportField(const BlobDesc &blob, const Point3 &p);

}  // namespace zs
