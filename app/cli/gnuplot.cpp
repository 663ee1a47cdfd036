// SPDX-License-Identifier: Apache-2.0
// Running gnuplot on a temporary script with posix_spawn, its errors turned into sentences.
#include "app/cli/gnuplot.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h> // environ (GNU)

#include "base/core/errno_text.h"
#include "base/core/regular_file.h"

namespace rangefinder::cli::gnuplot {
namespace {

// A temporary file `stem` + six random characters + `suffix`, removed again unless kept;
// path() is empty when it could not be made.
class TempFile {
public:
    TempFile(const std::string& stem, const std::string& suffix, mode_t mode = 0600) {
        std::string name = stem + "XXXXXX" + suffix;
        const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
        if (fd >= 0) {
            ::fchmod(fd, mode);
            ::close(fd);
            path_ = name;
        }
    }
    static TempFile inTmp(const std::string& suffix) {
        return TempFile((std::filesystem::temp_directory_path() / "rangefinder-plot-").string(),
                        suffix);
    }
    // Renames the file to `target`; it is then not removed.
    bool renameTo(const std::string& target) {
        if (::rename(path_.c_str(), target.c_str()) != 0)
            return false;
        path_.clear();
        return true;
    }
    ~TempFile() {
        if (!path_.empty())
            std::remove(path_.c_str());
    }
    TempFile(TempFile&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `program script` with stderr to `log`; the exit status, or -errno if it did not start.
int run(const std::string& program, const std::string& script, const std::string& log) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_TRUNC, 0);
    std::string arg0 = program, arg1 = script;
    char* argv[] = {arg0.data(), arg1.data(), nullptr};
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        return -rc;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return -errno;
    if (WIFEXITED(status))
        return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

} // namespace

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (const char c : s)
        q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
}

std::string pngTerminal(const std::string& output, int width, int height) {
    return "set encoding utf8\nset terminal pngcairo size " + std::to_string(width) + "," +
           std::to_string(height) + " font 'DejaVu Sans,11' noenhanced\nset output " +
           quoted(output) + "\n";
}

std::optional<std::string> targetError(const std::string& output) {
    if (auto why = core::notRegularFile(output))
        return "cannot write " + output + ": it " + *why;
    std::filesystem::path dir = std::filesystem::path(output).parent_path();
    if (dir.empty())
        dir = ".";
    if (::access(dir.c_str(), W_OK) != 0)
        return "cannot write " + output + ": " + core::errnoText(errno);
    return std::nullopt;
}

std::optional<std::string> draw(const std::string& program, const Script& script,
                                const std::string& output) {
    if (auto why = targetError(output))
        return why;
    TempFile file = TempFile::inTmp(".gp"), log = TempFile::inTmp(".log");
    TempFile png(output + ".", ".tmp",
                 0644); // beside the target: the rename stays in one file system
    if (file.path().empty() || log.path().empty())
        return std::string("cannot create a temporary file in " +
                           std::filesystem::temp_directory_path().string() + ": " +
                           core::errnoText(errno));
    if (png.path().empty())
        return std::string("cannot write " + output + ": " + core::errnoText(errno));
    {
        std::ofstream out(file.path());
        out << script(png.path());
        if (!out)
            return std::string("cannot write " + file.path());
    }
    const int rc = run(program, file.path(), log.path());
    if (rc < 0)
        return std::string(
            "cannot run " + program + ": " + core::errnoText(-rc) +
            (rc == -ENOENT ? " (install gnuplot-nox: apt-get install gnuplot-nox)" : ""));
    if (rc != 0) {
        std::string why = readAll(log.path());
        while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
            why.pop_back();
        return std::string(program + " failed (exit " + std::to_string(rc) + ") drawing " + output +
                           (why.empty() ? "" : ": ") + why);
    }
    std::error_code ec;
    if (std::filesystem::file_size(png.path(), ec) == 0 || ec)
        return std::string(program + " wrote nothing to " + output);
    if (!png.renameTo(output))
        return std::string("cannot write " + output + ": " + core::errnoText(errno));
    return std::nullopt;
}

} // namespace rangefinder::cli::gnuplot
