// The POV-Ray sample corpus (Debian's povray-examples): every scene with an implicit or quadric
// object, imported from the original file and cross-rendered against POV-Ray's render of that
// same file (`zeroset compare scene.pov`). tests/corpus/expected.txt says, per scene, whether it
// passes or which error it stops at today (the SDL still missing); a change either way fails
// here until the list is updated, so the corpus table of docs/pov-import.md stays true.
// With ZEROSET_CORPUS_OUT=DIR each scene also writes DIR/<scene>.tsv, one row of that table
// (tests/corpus/corpus_table.sh DIR assembles it), at ZEROSET_CORPUS_SIZE (default 160x120).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "exporters/native/native_exporter.h"
#include "importers/native/native_importer.h"
#include "importers/pov/pov_importer.h"
#include "tests/povray_available.h"
#include "validate/compare.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

const char *kExamples = "/usr/share/doc/povray/examples";

struct Expected {
    // pass: imports and passes. error: stops at an error containing `note`. skip: stops at that
    // error, and with --skip-unsupported imports without the objects named and passes.
    std::string path, status, note;
};

void PrintTo(const Expected &e, std::ostream *os) { *os << e.path; }

std::vector<Expected> ReadExpected() {
    std::vector<Expected> out;
    std::ifstream in(ZEROSET_SOURCE_DIR "/tests/corpus/expected.txt");
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        Expected e;
        std::getline(ls, e.path, '\t');
        std::getline(ls, e.status, '\t');
        std::getline(ls, e.note);
        out.push_back(e);
    }
    return out;
}

std::string TestName(const std::string &path) {
    std::string n;
    for (char c : path) n += std::isalnum((unsigned char)c) ? c : '_';
    return n;
}

using testing_util::HavePovray;

// The corpus rule: a scene that writes an implicit or quadric object itself (comments removed),
// every scene of objects/quartic, and every scene that includes shapesq.inc's quartics.
std::set<std::string> CorpusByRule() {
    std::set<std::string> out;
    std::error_code ec;
    if (!fs::is_directory(kExamples, ec)) return out;
    const std::regex object(
        R"(\b(isosurface|blob|quartic|quadric|poly|cubic|torus|superellipsoid|polynomial)\s*\{)");
    const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/)");
    for (const auto &e : fs::recursive_directory_iterator(kExamples, ec)) {
        if (e.path().extension() != ".pov") continue;
        std::ifstream f(e.path());
        std::stringstream ss;
        ss << f.rdbuf();
        std::string text = std::regex_replace(ss.str(), comments, " ");
        std::string rel = fs::relative(e.path(), kExamples).string();
        if (std::regex_search(text, object) || rel.rfind("objects/quartic/", 0) == 0 ||
            text.find("shapesq.inc") != std::string::npos)
            out.insert(rel);
    }
    return out;
}

TEST(PovCorpus, ExpectedListMatchesTheRule) {
    std::set<std::string> rule = CorpusByRule();
    if (rule.empty())
        GTEST_SKIP() << "povray-examples is not installed (apt-get install povray-examples)";
    std::set<std::string> listed;
    for (const Expected &e : ReadExpected()) listed.insert(e.path);
    for (const std::string &p : rule)
        EXPECT_TRUE(listed.count(p)) << p << " qualifies for the corpus but is not in expected.txt";
    for (const std::string &p : listed)
        EXPECT_TRUE(rule.count(p)) << p << " is in expected.txt but does not qualify (or is gone)";
}

class PovCorpus : public testing::TestWithParam<Expected> {};

TEST_P(PovCorpus, ImportsAndCompares) {
    const Expected &e = GetParam();
    const std::string path = std::string(kExamples) + "/" + e.path;
    if (!fs::exists(path)) GTEST_SKIP() << "povray-examples is not installed";
    int width = 160, height = 120;
    if (const char *size = std::getenv("ZEROSET_CORPUS_SIZE"))
        std::sscanf(size, "%dx%d", &width, &height);
    PovImportOptions po;
    po.width = width;
    po.height = height;
    po.debugOut = [](const std::string &) {};

    // One table row: scene, imported, rendered, compare, beauty, pov-wrong, ratio, reason.
    std::string imported = "no", rendered = "no", result = "-", beauty = "-", reason,
                povWrong = "-", ratio = "-";
    PovImportResult imp;
    std::string error;
    try {
        imp = LoadPovScene(path, po);
        imported = "yes";
    } catch (const SceneError &err) {
        error = err.what();
    }
    if (e.status == "skip") {
        EXPECT_EQ(imported, "no") << e.path << " now imports in full: update expected.txt";
        EXPECT_NE(error.find(e.note), std::string::npos) << e.path << ": got: " << error;
        po.skipUnsupported = true;
        imp = LoadPovScene(path, po);
        imported = "yes, without " + std::to_string(imp.skipped.size()) + " object(s)";
        for (const std::string &s : imp.skipped)
            reason += (reason.empty() ? "left out: " : "; ") + s;
        size_t at;
        while ((at = reason.find(std::string(kExamples) + "/")) != std::string::npos)
            reason.erase(at, std::string(kExamples).size() + 1);
    }
    const bool isImported = imported.rfind("yes", 0) == 0;
    if (isImported) {
        // `zeroset import`'s output reads back to the same scene (written twice, same text).
        std::string yaml = WriteNativeScene(imp.scene, {false});
        EXPECT_EQ(WriteNativeScene(ParseNativeScene(yaml, e.path + ".yaml"), {false}), yaml)
            << e.path << ": the native export of the import does not read back the same";
    }
    if (isImported && HavePovray()) {
        CompareOptions opt;
        opt.width = width;
        opt.height = height;
        UseOriginal(opt, path, {}, 0, imp);
        opt.reportDir = std::string(ZEROSET_BINARY_DIR) + "/test-output/corpus/" + TestName(e.path);
        CompareOutcome out = CompareWithPovray(imp.scene, opt);
        std::printf("%s", FormatCompareSummary(e.path, out).c_str());
        // The geometry of the ORIGINAL: no scene may fall back to the re-export silently.
        EXPECT_NE(out.geometrySource.find("original"), std::string::npos)
            << e.path << ": " << out.geometrySource;
        const bool passed = out.verdict == CompareVerdict::kPassed ||
                            out.verdict == CompareVerdict::kPassedGeometryOnly;
        std::string failed;  // the counted checks that fail
        if (out.verdict == CompareVerdict::kError || out.verdict == CompareVerdict::kIncomplete) {
            reason = out.message;
        } else {
            rendered = "yes";

            int wrong = 0;
            for (const ImageCheck &c : out.checks) {
                wrong += c.arbitration.povrayWrong;
                if (c.counted && !c.pass) failed += (failed.empty() ? "" : ", ") + c.name;
            }
            // The geometry compare: every counted check but the beauty image.
            result = passed || failed == "beauty" ? "pass" : "FAIL";
            povWrong = std::to_string(wrong);
            if (out.nativeSeconds > 0 && out.povTraceSeconds >= 0) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "%.2f", out.povTraceSeconds / out.nativeSeconds);
                ratio = buf;
            }
            beauty = out.verdict == CompareVerdict::kPassed       ? "counted: pass"
                     : failed.find("beauty") != std::string::npos ? "counted: FAIL"
                                                                  : "not counted";
            if (!failed.empty())
                reason = "fails: " + failed + (e.status == "beauty" ? " (" + e.note + ")" : "");
            else if (out.verdict == CompareVerdict::kPassedGeometryOnly && reason.empty())
                reason = "beauty not counted: " + std::to_string(imp.approximations.size()) +
                         " appearance approximation(s)";
        }
        if (e.status == "pass" || e.status == "skip") {
            EXPECT_TRUE(passed) << e.path << ": " << CompareVerdictLine(out);
            // Beauty counts exactly when nothing was approximated or left out.
            EXPECT_EQ(out.verdict == CompareVerdict::kPassed,
                      imp.approximations.empty() && imp.skipped.empty())
                << e.path << ": " << CompareVerdictLine(out);
            for (const ImageCheck &c : out.checks)
                if (c.counted) EXPECT_TRUE(c.pass) << e.path << " " << c.name << ": " << c.detail;
        } else if (e.status == "beauty") {
            // Imported in full, the beauty counted and failing for the reason the note gives,
            // every other check passing.
            EXPECT_TRUE(imp.approximations.empty() && imp.skipped.empty()) << e.path;
            EXPECT_EQ(failed, "beauty")
                << e.path << " (update tests/corpus/expected.txt): " << CompareVerdictLine(out);
        }
    } else if (isImported) {
        reason = "povray is not installed";
    } else {
        // The first line of the message, without the examples' folder or the advice after it.
        reason = error.substr(0, error.find('\n'));
        size_t at = reason.find(kExamples);
        if (at != std::string::npos) reason.erase(at, std::string(kExamples).size() + 1);
        for (const char *cut : {" (implicit surfaces", "; --skip-unsupported", " (POV-Ray's I/O"})
            if (size_t c = reason.find(cut); c != std::string::npos) reason.resize(c);
    }
    if (e.status == "pass") {
        EXPECT_EQ(imported, "yes") << e.path << ": " << error;
    } else if (e.status == "error") {
        EXPECT_EQ(imported, "no") << e.path << " now imports: update tests/corpus/expected.txt";
        EXPECT_NE(error.find(e.note), std::string::npos)
            << e.path << ": expected an error containing \"" << e.note << "\", got: " << error;
    }
    if (const char *dir = std::getenv("ZEROSET_CORPUS_OUT")) {
        fs::create_directories(dir);
        std::ofstream row(fs::path(dir) / (TestName(e.path) + ".tsv"));
        row << e.path << '\t' << imported << '\t' << rendered << '\t' << result << '\t' << beauty
            << '\t' << povWrong << '\t' << ratio << '\t' << reason << '\n';
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PovCorpus, testing::ValuesIn(ReadExpected()),
                         [](const auto &info) { return TestName(info.param.path); });

}  // namespace
}  // namespace zs
