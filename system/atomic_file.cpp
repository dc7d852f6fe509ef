#include "system/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace zs {

namespace fs = std::filesystem;

std::string WriteFileAtomically(const std::string &path, const std::string &text, bool executable) {
    // The process id in the name: two processes writing one summary do not share a temporary.
    const fs::path tmp = path + ".tmp" + std::to_string(getpid());
    std::error_code ec;
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            fs::remove(tmp, ec);
            return "cannot write '" + tmp.string() + "'";
        }
    }
    if (executable)
        fs::permissions(tmp, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                        fs::perm_options::add, ec);
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        return "cannot write '" + path + "': " + ec.message();
    }
    return "";
}

}  // namespace zs
