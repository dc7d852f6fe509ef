#include "validate/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace zs {

std::string LogLogSvg(const std::vector<PlotPanel> &panels) {
    const double pw = 560, ph = 420, ml = 80, mr = 20, mt = 40, mb = 60;
    const double W = pw * panels.size();
    static const char *kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                     "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
    std::ostringstream o;  // the body; the header follows once the legend's height is known
    std::vector<std::string> names;
    std::vector<bool> dashedNames;
    for (size_t pi = 0; pi < panels.size(); ++pi) {
        const PlotPanel &p = panels[pi];
        double x0 = pi * pw + ml, x1 = (pi + 1) * pw - mr, y0 = mt, y1 = ph - mb;
        double lxMin = 1e300, lxMax = -1e300, lyMin = 1e300, lyMax = -1e300;
        for (const PlotSeries &s : p.series)
            for (const PlotPoint &q : s.points) {
                if (!(q.x > 0)) continue;
                double y = std::max(q.y, p.yFloor);
                lxMin = std::min(lxMin, std::log10(q.x));
                lxMax = std::max(lxMax, std::log10(q.x));
                lyMin = std::min(lyMin, std::log10(y));
                lyMax = std::max(lyMax, std::log10(y));
            }
        if (lxMin > lxMax) lxMin = 0, lxMax = 1, lyMin = 0, lyMax = 1;
        lxMin = std::floor(lxMin), lxMax = std::max(std::ceil(lxMax), lxMin + 1);
        lyMin = std::floor(lyMin), lyMax = std::max(std::ceil(lyMax), lyMin + 1);
        auto X = [&](double v) {
            return x0 + (std::log10(v) - lxMin) / (lxMax - lxMin) * (x1 - x0);
        };
        auto Y = [&](double v) {
            return y1 - (std::log10(std::max(v, p.yFloor)) - lyMin) / (lyMax - lyMin) * (y1 - y0);
        };
        o << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">"
          << p.title << "</text>\n";
        o << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << x1 - x0 << "\" height=\""
          << y1 - y0 << "\" fill=\"none\" stroke=\"black\"/>\n";
        for (int e = int(lxMin); e <= int(lxMax); ++e) {
            double x = X(std::pow(10.0, e));
            o << "<line x1=\"" << x << "\" y1=\"" << y0 << "\" x2=\"" << x << "\" y2=\"" << y1
              << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\"" << y1 + 15
              << "\" text-anchor=\"middle\">1e" << e << "</text>\n";
        }
        int step = std::max(1, int((lyMax - lyMin) / 10));
        for (int e = int(lyMin); e <= int(lyMax); e += step) {
            double y = Y(std::pow(10.0, e));
            o << "<line x1=\"" << x0 << "\" y1=\"" << y << "\" x2=\"" << x1 << "\" y2=\"" << y
              << "\" stroke=\"#ddd\"/><text x=\"" << x0 - 5 << "\" y=\"" << y + 4
              << "\" text-anchor=\"end\">1e" << e << "</text>\n";
        }
        o << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << y1 + 35 << "\" text-anchor=\"middle\">"
          << p.xLabel << "</text>\n";
        o << "<text transform=\"translate(" << x0 - 55 << "," << (y0 + y1) / 2
          << ") rotate(-90)\" text-anchor=\"middle\">" << p.yLabel << "</text>\n";
        o << "<text x=\"" << x1 - 4 << "\" y=\"" << y1 - 4
          << "\" text-anchor=\"end\" font-size=\"9\" fill=\"#666\">values below " << p.yFloor
          << " (zero) are drawn on the lower edge</text>\n";
        for (const PlotSeries &s : p.series) {
            auto it = std::find(names.begin(), names.end(), s.name);
            if (it == names.end()) {
                names.push_back(s.name);
                dashedNames.push_back(s.dashed);
                it = names.end() - 1;
            }
            const char *colour = kColours[(it - names.begin()) % 10];
            if (p.connect) {
                o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\""
                  << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"";
                for (const PlotPoint &q : s.points)
                    if (q.x > 0) o << X(q.x) << "," << Y(q.y) << " ";
                o << "\"/>\n";
            }
            for (const PlotPoint &q : s.points) {
                if (!(q.x > 0)) continue;
                o << "<circle cx=\"" << X(q.x) << "\" cy=\"" << Y(q.y) << "\" r=\""
                  << (s.dashed ? "5\" fill=\"none\" stroke=\"" : "3.5\" fill=\"") << colour
                  << "\" fill-opacity=\"0.8\"><title>" << s.name << " " << q.label << ": " << q.x
                  << ", " << q.y << "</title></circle>\n";
                o << "<text x=\"" << X(q.x) + 5 << "\" y=\"" << Y(q.y) - 3
                  << "\" font-size=\"7\" fill=\"" << colour << "\">" << q.label << "</text>\n";
            }
        }
    }
    // Legend along the bottom, wrapped into rows as wide as the plot.
    double lx = ml, ly = ph + 18;
    for (size_t i = 0; i < names.size(); ++i) {
        const double itemWidth = 20 + 6.5 * names[i].size();
        if (lx > ml && lx + itemWidth > W) lx = ml, ly += 18;
        o << "<circle cx=\"" << lx << "\" cy=\"" << ly - 4 << "\" r=\"5\" "
          << (dashedNames[i] ? "fill=\"none\" stroke=\"" : "fill=\"") << kColours[i % 10]
          << "\"/><text x=\"" << lx + 9 << "\" y=\"" << ly << "\">" << names[i] << "</text>\n";
        lx += itemWidth;
    }
    const double H = ly + 12;
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
        << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" "
           "height=\"100%\" fill=\"white\"/>\n"
        << o.str() << "</svg>\n";
    return svg.str();
}

}  // namespace zs
