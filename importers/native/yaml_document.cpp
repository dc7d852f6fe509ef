#include "importers/native/yaml_document.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <vector>

namespace zs {

namespace {

// yaml-cpp 0.7 (Debian 12) never returns from LoadAll, allocating all the while, when a document
// is only a stray flow indicator ("," or "{a: 1},"): the parser reports an empty document without
// consuming the token, forever (yaml-cpp issue 1040, fixed upstream in 2024 by pull request 1319,
// after 0.7). An event pass first: a document that starts where the previous one did is that
// loop, reported at the token.
void CheckDocumentsEnd(std::string_view text, const std::string &file) {
    struct Stuck {
        YAML::Mark mark;
    };
    struct Starts final : YAML::EventHandler {
        std::vector<YAML::Mark> marks;
        void OnDocumentStart(const YAML::Mark &m) override {
            if (!marks.empty() && m.pos == marks.back().pos) throw Stuck{m};
            marks.push_back(m);
        }
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
        void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
        void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t,
                      const std::string &) override {}
        void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                             YAML::EmitterStyle::value) override {}
        void OnSequenceEnd() override {}
        void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                        YAML::EmitterStyle::value) override {}
        void OnMapEnd() override {}
    };
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    Starts starts;
    try {
        while (parser.HandleNextDocument(starts)) {
        }
    } catch (const Stuck &s) {
        const char c = s.mark.pos >= 0 && size_t(s.mark.pos) < text.size() ? text[s.mark.pos] : '?';
        throw SceneError(YamlLoc(file, s.mark), std::string("unexpected '") + c +
                                                    "' (expected a key, a value or a list item)");
    }
}

}  // namespace

FileLoc YamlLoc(const std::string &file, const YAML::Mark &m) {
    if (m.line < 0) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
}

YAML::Node LoadYamlDocument(std::string_view text, const std::string &file,
                            const std::string &what,
                            const std::function<std::string(int)> &depthNote) {
    std::vector<YAML::Node> docs;
    try {
        CheckDocumentsEnd(text, file);
        docs = YAML::LoadAll(std::string(text));
    } catch (const YAML::DeepRecursion &e) {
        // yaml-cpp's own, fixed bound (it says only "bad file").
        std::string message = "maps and lists nested deeper than " + std::to_string(e.depth()) +
                              " levels, the YAML parser's limit";
        if (depthNote) message += " (" + depthNote(e.depth()) + ")";
        throw SceneError(YamlLoc(file, e.mark), message);
    } catch (const YAML::ParserException &e) {
        throw SceneError(YamlLoc(file, e.mark), e.msg);
    }
    if (docs.size() > 1)
        throw SceneError(YamlLoc(file, docs[1].Mark()),
                         what + " holds one YAML document; found " + std::to_string(docs.size()));
    return docs.empty() ? YAML::Node() : docs[0];
}

}  // namespace zs
