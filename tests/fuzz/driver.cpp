// The deterministic fuzz driver: the suite's way of running a fuzz target (tests/fuzz/run.sh).
// It links the same LLVMFuzzerTestOneInput as the libFuzzer build of the target, without
// libFuzzer: first every file of the given folders, in byte order of their names (seeds, the
// committed corpus, the regressions), then a fixed number of mutations drawn from a seeded
// generator over that pool. The inputs depend on the folders' contents, the seed and the count
// only: not on coverage feedback, timing, the machine or the order a file system lists files in,
// so two runs of one commit execute the same inputs, and the 64-bit hash of all of them (FNV-1a
// over each input's length and bytes) printed at the end shows it. Coverage-guided, open-ended
// exploration is tests/fuzz/campaign.sh (libFuzzer), whose findings become regressions and whose
// corpus is replayed here.
//
//   TARGET_replay [--runs N] [--seed S] [--max-len L] [--dict FILE] [--artifacts DIR]
//                 [--hash-out FILE] [--timeout SECONDS] [--dry-run] DIR...
//
// A failing input (a sanitizer report, an abort, a signal, a timeout) is written to
// ARTIFACTS/<kind>-<hash> before the process dies, with its origin printed. With LeakSanitizer
// on, leaks are checked after every batch of inputs and pinned to the input that leaked.
// --dry-run generates and hashes the inputs without running the target (for the test that
// compares two runs).
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

// Sanitizer hooks, when the sanitizers are linked (the weak declarations are null otherwise).
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));
extern "C" int __lsan_do_recoverable_leak_check(void) __attribute__((weak));

namespace {

namespace fs = std::filesystem;

using Bytes = std::vector<uint8_t>;

// SplitMix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014):
// the same sequence on every machine and compiler.
struct Rng {
    uint64_t s;
    uint64_t Next() {
        uint64_t z = (s += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, n), n > 0 (the slight modulo bias does not matter here).
    size_t Below(size_t n) { return size_t(Next() % n); }
};

// FNV-1a, 64 bits.
struct Hash {
    uint64_t h = 0xcbf29ce484222325ull;
    void Add(const uint8_t *p, size_t n) {
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    }
    void AddInput(const Bytes &b) {
        uint64_t n = b.size();
        uint8_t len[8];
        for (int i = 0; i < 8; ++i) len[i] = uint8_t(n >> (8 * i));
        Add(len, 8);
        Add(b.data(), b.size());
    }
};

std::string Hex(uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

// ---- the input being run, for the death callback and the signal handlers ----
const Bytes *gCurrent = nullptr;
std::string gArtifacts;
std::string gOrigin;  // "file NAME" or "mutation K of POOL ITEM"
const char *gKind = "crash";

// Writes the current input to ARTIFACTS/<kind>-<hash> with async-signal-safe calls only.
volatile sig_atomic_t gSaved = 0;
void SaveCurrent() {
    if (!gCurrent || gArtifacts.empty() || gSaved) return;
    gSaved = 1;
    Hash h;
    h.AddInput(*gCurrent);
    // Built before any signal: only the hex digits are formatted here.
    char path[4096];
    size_t n = 0;
    auto put = [&](const char *s) {
        while (*s && n + 1 < sizeof path) path[n++] = *s++;
    };
    put(gArtifacts.c_str());
    put("/");
    put(gKind);
    put("-");
    char hex[17];
    for (int i = 0; i < 16; ++i) hex[i] = "0123456789abcdef"[(h.h >> (60 - 4 * i)) & 15];
    hex[16] = 0;
    put(hex);
    path[n] = 0;
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
        size_t done = 0;
        while (done < gCurrent->size()) {
            ssize_t w = write(fd, gCurrent->data() + done, gCurrent->size() - done);
            if (w <= 0) break;
            done += size_t(w);
        }
        close(fd);
    }
    const char *msg1 = "\n== fuzz driver: the failing input is ";
    (void)!write(2, msg1, std::strlen(msg1));
    (void)!write(2, path, n);
    const char *msg2 = " (";
    (void)!write(2, msg2, 2);
    (void)!write(2, gOrigin.data(), gOrigin.size());
    (void)!write(2, ")\n", 2);
}

void OnDeath() { SaveCurrent(); }

void OnSignal(int sig) {
    if (sig == SIGALRM) gKind = "timeout";
    SaveCurrent();
    signal(sig, SIG_DFL);
    if (sig == SIGALRM) {
        const char *msg = "== fuzz driver: an input ran past the timeout\n";
        (void)!write(2, msg, std::strlen(msg));
        _exit(70);
    }
    raise(sig);
}

// ---- mutations ----

// Tokens of a libFuzzer dictionary file: lines `"text"` or `name="text"`, with \\, \" and \xHH.
std::vector<Bytes> ReadDictionary(const std::string &path) {
    std::vector<Bytes> out;
    std::ifstream f(path);
    if (!f) {
        std::fprintf(stderr, "fuzz driver: cannot read the dictionary '%s'\n", path.c_str());
        std::exit(2);
    }
    std::string line;
    while (std::getline(f, line)) {
        size_t q = line.find('"');
        if (line.empty() || line[0] == '#' || q == std::string::npos) continue;
        size_t e = line.rfind('"');
        if (e <= q) continue;
        Bytes tok;
        for (size_t i = q + 1; i < e; ++i) {
            if (line[i] == '\\' && i + 1 < e) {
                char c = line[++i];
                if (c == 'x' && i + 2 < e) {
                    tok.push_back(uint8_t(std::stoi(line.substr(i + 1, 2), nullptr, 16)));
                    i += 2;
                } else {
                    tok.push_back(uint8_t(c));
                }
            } else {
                tok.push_back(uint8_t(line[i]));
            }
        }
        if (!tok.empty()) out.push_back(tok);
    }
    return out;
}

const char *const kNumbers[] = {"0",      "-1",       "1",     "2",      "0.5",  "-0",   "1e308",
                                "1e-320", "4.9e-324", "65536", "1e7",    "-1e9", "3.99", "nan",
                                "inf",    "1e-9",     "360",   "0.0001", "255",  "16"};

const uint64_t kInterestingWords[] = {
    0,
    1,
    0xff,
    0x7f,
    0x80,
    0xffff,
    0x7fff,
    0x8000,
    0x7ff0000000000000ull,  // +inf
    0xfff0000000000000ull,  // -inf
    0x7ff8000000000000ull,  // NaN
    0x0000000000000001ull,  // the smallest subnormal
    0x000fffffffffffffull,  // the largest subnormal
    0x0010000000000000ull,  // the smallest normal
    0x7fefffffffffffffull,  // the largest double
    0x8000000000000000ull,  // -0
    0x3ff0000000000000ull,  // 1
    0xbff0000000000000ull,  // -1
};

void Mutate(Bytes &b, const std::vector<Bytes> &pool, const std::vector<Bytes> &dict, Rng &rng,
            size_t maxLen) {
    const int steps = 1 + int(rng.Below(4));
    for (int s = 0; s < steps; ++s) {
        const size_t n = b.size();
        switch (rng.Below(11)) {
            case 0:  // flip a bit
                if (n) b[rng.Below(n)] ^= uint8_t(1u << rng.Below(8));
                break;
            case 1:  // a random byte
                if (n) b[rng.Below(n)] = uint8_t(rng.Next());
                break;
            case 2: {  // an interesting value, 1, 2 or 8 bytes wide, either byte order
                if (!n) break;
                uint64_t w = kInterestingWords[rng.Below(std::size(kInterestingWords))];
                static const size_t kWidths[] = {1, 2, 8};
                size_t width = kWidths[rng.Below(3)], at = rng.Below(n);
                bool big = rng.Below(2);
                for (size_t i = 0; i < width && at + i < n; ++i)
                    b[at + i] = uint8_t(w >> (8 * (big ? width - 1 - i : i)));
                break;
            }
            case 3: {  // insert random bytes
                size_t k = 1 + rng.Below(8), at = rng.Below(n + 1);
                Bytes ins(k);
                for (uint8_t &c : ins) c = uint8_t(rng.Next());
                b.insert(b.begin() + long(at), ins.begin(), ins.end());
                break;
            }
            case 4: {  // erase a range
                if (!n) break;
                size_t at = rng.Below(n), k = 1 + rng.Below(std::min<size_t>(16, n - at));
                b.erase(b.begin() + long(at), b.begin() + long(at + k));
                break;
            }
            case 5: {  // duplicate a range
                if (!n) break;
                size_t at = rng.Below(n), k = 1 + rng.Below(std::min<size_t>(32, n - at));
                Bytes chunk(b.begin() + long(at), b.begin() + long(at + k));
                b.insert(b.begin() + long(rng.Below(n + 1)), chunk.begin(), chunk.end());
                break;
            }
            case 6: {  // crossover: a piece of another pool input, inserted or written over
                const Bytes &o = pool[rng.Below(pool.size())];
                if (o.empty()) break;
                size_t from = rng.Below(o.size()),
                       k = 1 + rng.Below(std::min<size_t>(64, o.size() - from));
                size_t at = rng.Below(n + 1);
                if (rng.Below(2) || at + k > n) {
                    b.insert(b.begin() + long(at), o.begin() + long(from),
                             o.begin() + long(from + k));
                } else {
                    std::copy(o.begin() + long(from), o.begin() + long(from + k),
                              b.begin() + long(at));
                }
                break;
            }
            case 7:
            case 8: {  // a dictionary token, inserted or written over
                if (dict.empty()) break;
                const Bytes &t = dict[rng.Below(dict.size())];
                size_t at = rng.Below(n + 1);
                if (rng.Below(2) || at + t.size() > n)
                    b.insert(b.begin() + long(at), t.begin(), t.end());
                else
                    std::copy(t.begin(), t.end(), b.begin() + long(at));
                break;
            }
            case 9: {  // a number written in text replaced by an interesting one
                if (!n) break;
                size_t at = rng.Below(n), i = at;
                while (i < n && !(b[i] >= '0' && b[i] <= '9')) ++i;
                if (i == n) break;
                size_t j = i;
                while (j < n && ((b[j] >= '0' && b[j] <= '9') || b[j] == '.' || b[j] == 'e')) ++j;
                std::string_view num = kNumbers[rng.Below(std::size(kNumbers))];
                b.erase(b.begin() + long(i), b.begin() + long(j));
                b.insert(b.begin() + long(i), num.begin(), num.end());
                break;
            }
            default: {  // swap two bytes
                if (n < 2) break;
                std::swap(b[rng.Below(n)], b[rng.Below(n)]);
                break;
            }
        }
        if (b.size() > maxLen) b.resize(maxLen);
    }
}

[[noreturn]] void Usage(const char *why) {
    std::fprintf(stderr,
                 "fuzz driver: %s\nusage: TARGET_replay [--runs N] [--seed S] [--max-len L] "
                 "[--dict FILE] [--artifacts DIR] [--hash-out FILE] [--timeout SECONDS] "
                 "[--dry-run] DIR...\n",
                 why);
    std::exit(2);
}

struct Options {
    long long runs = 0;
    uint64_t seed = 1;
    size_t maxLen = 4096;
    int timeout = 60;
    bool dryRun = false;
    std::string dictPath, hashOut;
    std::vector<std::string> dirs;
};

Options ParseArgs(int argc, char **argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) Usage(("missing value after " + a).c_str());
            return argv[++i];
        };
        if (a == "--runs")
            o.runs = std::stoll(value());
        else if (a == "--seed")
            o.seed = std::stoull(value());
        else if (a == "--max-len")
            o.maxLen = std::stoul(value());
        else if (a == "--dict")
            o.dictPath = value();
        else if (a == "--artifacts")
            gArtifacts = value();
        else if (a == "--hash-out")
            o.hashOut = value();
        else if (a == "--timeout")
            o.timeout = std::stoi(value());
        else if (a == "--dry-run")
            o.dryRun = true;
        else if (a.rfind("--", 0) == 0)
            Usage(("unknown option " + a).c_str());
        else
            o.dirs.push_back(a);
    }
    if (o.dirs.empty()) Usage("no input folder");
    return o;
}

// The pool: every regular file of each folder (recursively), in byte order of the path
// relative to the folder; the folders in the order given. `names` gets each one's path.
std::vector<Bytes> LoadPool(const std::vector<std::string> &dirs, std::vector<std::string> &names) {
    std::vector<Bytes> pool;
    for (const std::string &d : dirs) {
        std::error_code ec;
        if (!fs::is_directory(d, ec)) continue;  // a target may have no regressions yet
        std::vector<std::string> rel;
        for (auto it = fs::recursive_directory_iterator(d, ec); !ec && it != fs::end(it);
             it.increment(ec))
            if (it->is_regular_file()) rel.push_back(fs::relative(it->path(), d).string());
        std::sort(rel.begin(), rel.end());  // std::string compares bytes
        for (const std::string &r : rel) {
            if (r == "README.md") continue;
            std::ifstream f(fs::path(d) / r, std::ios::binary);
            pool.emplace_back(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
            names.push_back(d + "/" + r);
        }
    }
    return pool;
}

}  // namespace

int main(int argc, char **argv) {
    const Options opt = ParseArgs(argc, argv);
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    std::vector<std::string> names;
    std::vector<Bytes> pool = LoadPool(opt.dirs, names);
    if (pool.empty()) pool.emplace_back();
    const std::vector<Bytes> dict =
        opt.dictPath.empty() ? std::vector<Bytes>{} : ReadDictionary(opt.dictPath);

    if (!gArtifacts.empty()) {
        std::error_code ec;
        fs::create_directories(gArtifacts, ec);
    }
    if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(OnDeath);
    // With AddressSanitizer, memory faults are its to report (it calls the death callback);
    // aborts (a target's property failure) and the timeout are ours either way.
    for (int sig : {SIGABRT, SIGALRM, SIGILL}) signal(sig, OnSignal);
    if (!__sanitizer_set_death_callback)
        for (int sig : {SIGSEGV, SIGBUS, SIGFPE}) signal(sig, OnSignal);

    Hash all;
    long long executed = 0;
    const auto start = std::chrono::steady_clock::now();
    // Leaks are checked every kLeakBatch inputs; the batch is then replayed one by one with a
    // check after each, so that the report names the input that leaked.
    constexpr int kLeakBatch = 512;
    const bool leakChecks = !opt.dryRun && __lsan_do_recoverable_leak_check != nullptr &&
                            std::getenv("ZEROSET_FUZZ_NO_LEAK_BATCHES") == nullptr;
    std::vector<std::pair<Bytes, std::string>> batch;
    auto runOne = [&](const Bytes &in, const std::string &origin) {
        gCurrent = &in;
        gOrigin = origin;
        gKind = "crash";
        alarm(unsigned(opt.timeout));
        LLVMFuzzerTestOneInput(in.data(), in.size());
        alarm(0);
        gCurrent = nullptr;
    };
    auto checkLeaks = [&]() {
        if (!leakChecks || batch.empty()) return;
        if (__lsan_do_recoverable_leak_check() == 0) {
            batch.clear();
            return;
        }
        std::fprintf(stderr,
                     "== fuzz driver: a leak in the last %zu inputs; replaying them one "
                     "by one\n",
                     batch.size());
        for (auto &[in, origin] : batch) {
            runOne(in, origin);
            if (__lsan_do_recoverable_leak_check() != 0) {
                gSaved = 0;
                gCurrent = &in;
                gOrigin = origin;
                gKind = "leak";
                SaveCurrent();
                std::exit(1);
            }
        }
        std::fprintf(stderr, "== fuzz driver: the leak did not come back input by input\n");
        std::exit(1);
    };
    auto execute = [&](const Bytes &in, std::string origin) {
        all.AddInput(in);
        ++executed;
        if (opt.dryRun) return;
        runOne(in, origin);
        if (leakChecks) {
            batch.emplace_back(in, std::move(origin));
            if (int(batch.size()) >= kLeakBatch) checkLeaks();
        }
    };
    for (size_t i = 0; i < pool.size(); ++i)
        execute(pool[i], i < names.size() ? "file " + names[i] : "the empty input");
    Rng rng{opt.seed};
    for (long long k = 0; k < opt.runs; ++k) {
        const size_t base = rng.Below(pool.size());
        Bytes in = pool[base];
        Mutate(in, pool, dict, rng, opt.maxLen);
        execute(in, "mutation " + std::to_string(k) + " of " +
                        (base < names.size() ? names[base] : std::string("the empty input")));
    }
    checkLeaks();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string line = "inputs " + std::to_string(executed) + " (" +
                             std::to_string(pool.size()) + " files, " + std::to_string(opt.runs) +
                             " mutations, seed " + std::to_string(opt.seed) + ") hash " +
                             Hex(all.h);
    std::printf("%s%s, %.1f s\n", opt.dryRun ? "dry run: " : "", line.c_str(), seconds);
    if (!opt.hashOut.empty()) {
        std::ofstream f(opt.hashOut);
        f << line << "\n";
        if (!f) {
            std::fprintf(stderr, "fuzz driver: cannot write '%s'\n", opt.hashOut.c_str());
            return 2;
        }
    }
    return 0;
}
