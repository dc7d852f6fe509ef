// A log-log scatter plot written by hand as SVG (no plotting dependency): panels side by side, one
// colour per series across all panels, a label beside each point, a legend along the bottom.
// Used by `zeroset bench` and the Blender polygonisation study.
#pragma once

#include <string>
#include <vector>

namespace zs {

struct PlotPoint {
    double x, y;
    std::string label;
};
struct PlotSeries {
    std::string name;
    std::vector<PlotPoint> points;
    bool dashed = false;  // dashed line, hollow markers: shows a series lying on top of another
};
struct PlotPanel {
    std::string title, xLabel, yLabel;
    double yFloor = 1e-17;  // values below (zero errors) are drawn on the floor
    std::vector<PlotSeries> series;
    bool connect = false;  // join each series' points in order (a curve, not a scatter)
};
std::string LogLogSvg(const std::vector<PlotPanel> &panels);

}  // namespace zs
