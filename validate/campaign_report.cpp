// The campaign summary: summary.csv and report.html, made from the result files alone, so the
// same summary comes out of a local run, a Slurm array or a mix of both.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "system/atomic_file.h"
#include "validate/campaign.h"

namespace zs {

namespace fs = std::filesystem;

namespace {

std::string Fmt(const char *fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string Csv(const std::string &s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string o = "\"";
    for (char c : s)
        o += c == '"' ? std::string("\"\"") : c == '\n' ? std::string(" ") : std::string(1, c);
    return o + "\"";
}

std::string Seconds(double s) { return s >= 0 ? Fmt("%.3f", s) : ""; }

// Seconds since the epoch of "YYYY-MM-DDTHH:MM:SSZ" (-1 if unreadable).
double ParseUtc(const std::string &s) {
    std::tm tm{};
    if (!strptime(s.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm)) return -1;
    return double(timegm(&tm));
}

struct Row {
    const CampaignTask *task;
    TaskResult result;
    std::string status;  // pass, fail, error, missing
    int over = 0, zerosetWrong = 0, povrayWrong = 0, withinTolerance = 0;
    double Ratio() const {
        return result.zerosetSeconds > 0 && result.povraySeconds > 0
                   ? result.povraySeconds / result.zerosetSeconds
                   : -1;
    }
};

std::string SizeOf(const CampaignTask &t) {
    return t.width > 0 ? std::to_string(t.width) + "x" + std::to_string(t.height) : "scene's";
}

std::string CsvText(const std::vector<Row> &rows) {
    std::ostringstream o;
    o << "index,id,kind,scene,frame,width,height,solver,status,disputed_pixels,zeroset_wrong,"
         "povray_wrong,within_tolerance,zeroset_seconds,povray_seconds,povray_over_zeroset,node,"
         "slurm_job,started,task_seconds,message\n";
    for (const Row &r : rows) {
        const CampaignTask &t = *r.task;
        o << t.index << "," << Csv(t.id) << "," << TaskKindName(t.kind) << "," << Csv(t.sceneName)
          << "," << t.frame << "," << t.width << "," << t.height << "," << Csv(t.solver) << ","
          << r.status << "," << r.over << "," << r.zerosetWrong << "," << r.povrayWrong << ","
          << r.withinTolerance << "," << Seconds(r.result.zerosetSeconds) << ","
          << Seconds(r.result.povraySeconds) << "," << (r.Ratio() > 0 ? Fmt("%.3f", r.Ratio()) : "")
          << "," << Csv(r.result.node) << "," << Csv(r.result.slurmJob) << "," << r.result.started
          << "," << (r.result.present ? Seconds(r.result.seconds) : "") << ","
          << Csv(r.result.message) << "\n";
    }
    return o.str();
}

// One image with the disputed pixels marked by numbered circles (an SVG laid over it).
std::string MarkedImage(const std::string &src, const std::string &caption, int w, int h,
                        const std::vector<std::pair<int, int>> &marks) {
    std::ostringstream o;
    const double r = std::max(2.0, std::max(w, h) / 60.0);
    o << "<figure><div class='marked'><img src='" << HtmlEscape(src) << "' alt='"
      << HtmlEscape(caption) << "'><svg viewBox='0 0 " << w << " " << h
      << "' preserveAspectRatio='none'>";
    for (size_t i = 0; i < marks.size(); ++i) {
        const double x = marks[i].first + 0.5, y = marks[i].second + 0.5;
        o << "<circle cx='" << x << "' cy='" << y << "' r='" << r << "'/><text x='" << x + r
          << "' y='" << y - r << "' font-size='" << 2.2 * r << "'>" << i + 1 << "</text>";
    }
    o << "</svg></div><figcaption>" << HtmlEscape(caption) << "</figcaption></figure>";
    return o.str();
}

std::string Distance(double t) { return std::isnan(t) ? "miss" : Fmt("%.9g", t); }

std::string HtmlText(const Campaign &c, const std::vector<Row> &rows, const CampaignSummary &s) {
    std::ostringstream h;
    h << "<!doctype html><html><head><meta charset='utf-8'><title>zeroset campaign: "
      << HtmlEscape(c.name) << "</title><style>"
      << "body{font-family:sans-serif;margin:2em;background:#fafafa;color:#222}"
      << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 7px;"
      << "text-align:right;font-size:90%}th{background:#eee}"
      << "#tasks th{cursor:pointer;user-select:none}#tasks th:after{content:' \\2195';color:#999}"
      << "td.l{text-align:left}"
      << ".pass{color:#070;font-weight:bold}.fail,.error{color:#b00;font-weight:bold}"
      << ".missing{color:#a60;font-weight:bold}img.thumb{width:72px;image-rendering:pixelated;"
      << "border:1px solid #999;display:block}.totals td{font-size:100%}"
      << "figure{display:inline-block;margin:0 1em 1em 0}.marked{position:relative;width:480px}"
      << ".marked img{width:100%;display:block;image-rendering:pixelated;border:1px solid #999}"
      << ".marked svg{position:absolute;left:0;top:0;width:100%;height:100%}"
      << ".marked circle{fill:none;stroke:#f0f;stroke-width:2;vector-effect:non-scaling-stroke}"
      << ".marked text{fill:#f0f;font-weight:bold}</style></head><body>";
    h << "<h1>zeroset campaign: " << HtmlEscape(c.name) << "</h1><p>" << HtmlEscape(c.file)
      << " &rarr; " << HtmlEscape(c.output) << "</p>";

    // Totals: tasks by status, time, nodes.
    double taskSeconds = 0, first = -1, last = -1;
    std::map<std::string, int> nodes;
    for (const Row &r : rows) {
        if (!r.result.present) continue;
        taskSeconds += r.result.seconds;
        ++nodes[r.result.node.empty() ? "?" : r.result.node];
        const double start = ParseUtc(r.result.started);
        if (start < 0) continue;
        first = first < 0 ? start : std::min(first, start);
        last = std::max(last, start + r.result.seconds);
    }
    h << "<table class='totals'><tr><th>tasks</th><th>passed</th><th>failed</th><th>errors</th>"
         "<th>missing</th><th>task time, s (sum)</th><th>first start to last end, s</th>"
         "<th>nodes</th></tr><tr><td>"
      << s.total << "</td><td class='pass'>" << s.passed << "</td><td class='fail'>" << s.failed
      << "</td><td class='error'>" << s.errors << "</td><td class='missing'>" << s.missing
      << "</td><td>" << Fmt("%.1f", taskSeconds) << "</td><td>"
      << (first >= 0 ? Fmt("%.0f", last - first) : "") << "</td><td class='l'>";
    for (const auto &[node, n] : nodes) h << HtmlEscape(node) << " (" << n << ") ";
    h << "</td></tr></table>";

    h << "<p>Click a column to sort. <i>disputed</i>: pixels where the renderers disagree on "
         "coverage, depth or normal beyond the thresholds; each was re-traced with the reference "
         "solver, which shows zeroset wrong, POV-Ray wrong, or both within tolerance (a "
         "silhouette). Times are trace times; POV-Ray / zeroset above 1 means zeroset is "
         "faster.</p>";
    h << "<table id='tasks'><thead><tr><th>#</th><th>image</th><th>task</th><th>kind</th>"
         "<th>scene</th><th>frame</th><th>size</th><th>solver</th><th>status</th>"
         "<th>disputed</th><th>zeroset wrong</th><th>POV-Ray wrong</th><th>within tol.</th>"
         "<th>zeroset s</th><th>POV-Ray s</th><th>POV-Ray / zeroset</th><th>node</th>"
         "<th>Slurm job</th><th>task s</th><th>message</th></tr></thead><tbody>";
    auto num = [](double v, const std::string &text) {
        return "<td data-v='" + Fmt("%.9g", v) + "'>" + text + "</td>";
    };
    for (const Row &r : rows) {
        const CampaignTask &t = *r.task;
        const TaskResult &x = r.result;
        h << "<tr>" << num(t.index, std::to_string(t.index)) << "<td>";
        std::error_code ec;
        if (!x.image.empty() && fs::exists(fs::path(c.output) / x.image, ec)) {
            const std::string link = x.report.empty() ? x.image : x.report;
            h << "<a href='" << HtmlEscape(link) << "'><img class='thumb' loading='lazy' src='"
              << HtmlEscape(x.image) << "' alt=''></a>";
        }
        h << "</td><td class='l'>";
        if (!x.report.empty())
            h << "<a href='" << HtmlEscape(x.report) << "'>" << HtmlEscape(t.id) << "</a>";
        else
            h << HtmlEscape(t.id);
        const bool compare = t.kind == TaskKind::Compare && x.present && x.status != "error";
        h << "</td><td class='l'>" << TaskKindName(t.kind) << "</td><td class='l'>"
          << HtmlEscape(t.sceneName) << "</td>"
          << num(t.frame, t.frame >= 0 ? std::to_string(t.frame) : "")
          << num(double(t.width) * t.height, SizeOf(t)) << "<td class='l'>"
          << HtmlEscape(t.solver.empty() ? "scene's" : t.solver) << "</td><td class='l " << r.status
          << "'>" << r.status << "</td>" << num(r.over, compare ? std::to_string(r.over) : "")
          << num(r.zerosetWrong, compare ? std::to_string(r.zerosetWrong) : "")
          << num(r.povrayWrong, compare ? std::to_string(r.povrayWrong) : "")
          << num(r.withinTolerance, compare ? std::to_string(r.withinTolerance) : "")
          << num(x.zerosetSeconds, Seconds(x.zerosetSeconds))
          << num(x.povraySeconds, Seconds(x.povraySeconds))
          << num(r.Ratio(), r.Ratio() > 0 ? Fmt("%.2f", r.Ratio()) : "") << "<td class='l'>"
          << HtmlEscape(x.node) << "</td><td class='l'>" << HtmlEscape(x.slurmJob) << "</td>"
          << num(x.present ? x.seconds : -1, x.present ? Seconds(x.seconds) : "")
          << "<td class='l'>" << HtmlEscape(x.message) << "</td></tr>";
    }
    h << "</tbody></table>";

    // Every failing compare: its worst disputed pixels, marked on both renderers' images.
    bool header = false;
    for (const Row &r : rows) {
        const CampaignTask &t = *r.task;
        if (t.kind != TaskKind::Compare || r.status != "fail") continue;
        if (!header) h << "<h2>Failing compares: the worst disputed pixels</h2>";
        header = true;
        const int w = t.width > 0 ? t.width : 160, ht = t.width > 0 ? t.height : 120;
        std::vector<std::pair<int, int>> marks;
        std::ostringstream table;
        table << "<table><tr><th>mark</th><th>check</th><th>x</th><th>y</th><th>verdict</th>"
                 "<th>zeroset t</th><th>POV-Ray t</th><th>reference t</th><th>difference (depth: "
                 "relative; normal: degrees)</th></tr>";
        for (const ImageCheck &k : r.result.checks)
            for (const DisputedPixel &d : k.disputed) {
                marks.emplace_back(d.x, d.y);
                table << "<tr><td>" << marks.size() << "</td><td class='l'>" << k.name
                      << "</td><td>" << d.x << "</td><td>" << d.y << "</td><td class='l'>"
                      << d.verdict << "</td><td>" << Distance(d.zerosetDepth) << "</td><td>"
                      << Distance(d.povrayDepth) << "</td><td>" << Distance(d.referenceDepth)
                      << "</td><td>" << Fmt("%.3g", d.difference) << "</td></tr>";
            }
        table << "</table>";
        const std::string dir = "tasks/" + t.id + "/";
        h << "<h3 id='" << HtmlEscape(t.id) << "'>" << HtmlEscape(t.id) << "</h3><p>"
          << HtmlEscape(r.result.message)
          << (r.result.report.empty()
                  ? ""
                  : " &mdash; <a href='" + HtmlEscape(r.result.report) + "'>the compare report</a>")
          << "</p>";
        h << MarkedImage(dir + "zeroset.beauty.png", "zeroset", w, ht, marks)
          << MarkedImage(dir + "povray.beauty.png", "POV-Ray", w, ht, marks)
          << MarkedImage(dir + "diff.mask.png", "coverage difference", w, ht, marks);
        h << (marks.empty() ? "<p>No geometry disputes: the beauty image failed (see the compare "
                              "report).</p>"
                            : table.str());
    }
    h << "<script>for(const th of document.querySelectorAll('#tasks th')){th.onclick=()=>{"
         "const tb=th.closest('table').tBodies[0],i=th.cellIndex,asc=th.dataset.asc!='1';"
         "th.dataset.asc=asc?'1':'0';const key=r=>{const c=r.cells[i],v=c.dataset.v;"
         "return v!==undefined?parseFloat(v):c.textContent.toLowerCase()};"
         "[...tb.rows].sort((a,b)=>{const x=key(a),y=key(b);return (x<y?-1:x>y?1:0)*(asc?1:-1)})"
         ".forEach(r=>tb.appendChild(r))}}</script></body></html>\n";
    return h.str();
}

// A task without a result that ran under Slurm: its newest log and what stopped it (Slurm's
// "CANCELLED" or "DUE TO TIME LIMIT" line, else the log's last line, the task's own error).
std::string MissingTaskNote(const Campaign &c, const CampaignTask &t) {
    // Logs are task-JOB_I.out, or task-JOB_BASE+I.out for the arrays past MaxArraySize.
    const fs::path logs = fs::path(c.output) / "slurm" / "logs";
    auto taskOf = [](const std::string &name) {
        const size_t us = name.rfind('_'), dot = name.rfind(".out");
        if (name.rfind("task-", 0) != 0 || us == std::string::npos || dot != name.size() - 4)
            return -1;
        const std::string tail = name.substr(us + 1, dot - us - 1);
        int base = 0, offset = 0;
        char extra = 0;
        if (std::sscanf(tail.c_str(), "%d+%d%c", &base, &offset, &extra) == 2) return base + offset;
        if (std::sscanf(tail.c_str(), "%d%c", &offset, &extra) == 1) return offset;
        return -1;
    };
    fs::path newest;
    fs::file_time_type newestTime{};
    std::error_code ec;
    for (const fs::directory_entry &e : fs::directory_iterator(logs, ec)) {
        if (taskOf(e.path().filename().string()) != t.index) continue;
        const auto when = e.last_write_time(ec);
        if (newest.empty() || when > newestTime) newest = e.path(), newestTime = when;
    }
    if (newest.empty()) return "no result";
    // Slurm's own verdict ("*** JOB 12 ON node CANCELLED AT ...") if it wrote one, else the last
    // line: the task's and slurmstepd's lines come in either order.
    std::ifstream in(newest);
    std::string line, last, verdict;
    while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
        if (line.find("*** JOB") != std::string::npos || line.find("*** STEP") != std::string::npos)
            verdict = line;
    }
    if (!verdict.empty()) last = verdict;
    return "no result; " + fs::relative(newest, c.output).string() +
           (last.empty() ? std::string(" is empty") : ": " + last);
}

}  // namespace

CampaignSummary WriteCampaignSummary(const Campaign &c) {
    std::vector<Row> rows;
    CampaignSummary s;
    for (const CampaignTask &t : c.tasks) {
        Row r{&t, ReadTaskResult(c, t), "missing"};
        if (r.result.present)
            r.status = r.result.status;
        else
            r.result.message = MissingTaskNote(c, t);
        for (const ImageCheck &k : r.result.checks) {
            if (k.name != "mask" && k.name != "depth" && k.name != "normal") continue;
            r.over += k.pixelsOver;
            r.zerosetWrong += k.arbitration.zerosetWrong;
            r.povrayWrong += k.arbitration.povrayWrong;
            r.withinTolerance += k.arbitration.withinTolerance;
        }
        ++s.total;
        if (TaskPassed(r.status)) ++s.passed;
        if (r.status == "geometry-only")
            ++s.geometryOnly;
        else if (r.status == "fail")
            ++s.failed;
        else if (r.status == "missing")
            ++s.missing;
        else
            ++s.errors;
        rows.push_back(std::move(r));
    }
    std::error_code ec;
    fs::create_directories(c.output, ec);
    s.csvPath = (fs::path(c.output) / "summary.csv").string();
    s.htmlPath = (fs::path(c.output) / "report.html").string();
    if (std::string err = WriteFileAtomically(s.csvPath, CsvText(rows)); !err.empty())
        throw std::runtime_error(err);
    if (std::string err = WriteFileAtomically(s.htmlPath, HtmlText(c, rows, s)); !err.empty())
        throw std::runtime_error(err);
    return s;
}

}  // namespace zs
