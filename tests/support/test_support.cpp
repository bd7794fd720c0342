// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/test_support.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace choreoseg::test {

namespace fs = std::filesystem;

std::optional<fs::path> shared_data_dir() {
    if (const char* env = std::getenv("CHOREOSEG_SHARED_DATA"); env && *env) {
        if (fs::is_directory(env)) return fs::path(env);
        return std::nullopt;
    }
    const fs::path beside = fs::path(CHOREOSEG_SOURCE_DIR).parent_path() / "shared" / "data";
    if (fs::is_directory(beside)) return beside;
    return std::nullopt;
}

fs::path source_dir() { return fs::path(CHOREOSEG_SOURCE_DIR); }
fs::path sample_dir() { return source_dir() / "data" / "sample"; }

bool is_one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }
std::string choreoseg_binary() { return CHOREOSEG_BINARY; }

TempDir::TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "choreoseg-test-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_file(const fs::path& p, const std::string& content) {
    std::ofstream out(p, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write " + p.string());
}

int spawn_process(const std::vector<std::string>& argv_in, const std::string& out_path,
                  const std::string& err_path) {
    if (argv_in.empty()) throw std::invalid_argument("spawn_process: empty argv");
    const std::string out = out_path.empty() ? "/dev/null" : out_path;
    const std::string err = err_path.empty() ? "/dev/null" : err_path;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> args = argv_in;
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
    return pid;
}

int wait_process(int pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int spawn_cli(const std::vector<std::string>& args, const std::string& out_path,
              const std::string& err_path) {
    std::vector<std::string> argv{CHOREOSEG_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    return spawn_process(argv, out_path, err_path);
}

CliResult run_cli(const std::vector<std::string>& args) {
    TempDir tmp;
    const std::string out_path = (tmp.path() / "out").string();
    const std::string err_path = (tmp.path() / "err").string();
    CliResult r;
    r.exit_code = wait_process(spawn_cli(args, out_path, err_path));
    r.out = read_file(out_path);
    r.err = read_file(err_path);
    return r;
}

void write_wav_pcm16(const fs::path& p, const std::vector<float>& samples, int rate) {
    std::ofstream out(p, std::ios::binary);
    auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
    const auto bytes = static_cast<std::uint32_t>(samples.size() * 2);
    out.write("RIFF", 4);
    u32(36 + bytes);
    out.write("WAVEfmt ", 8);
    u32(16);                                    // fmt chunk size
    u16(1);                                     // PCM
    u16(1);                                     // mono
    u32(static_cast<std::uint32_t>(rate));
    u32(static_cast<std::uint32_t>(rate * 2));  // bytes per second
    u16(2);                                     // block align
    u16(16);                                    // bits per sample
    out.write("data", 4);
    u32(bytes);
    for (float x : samples) {
        const float c = x > 1.0f ? 1.0f : (x < -1.0f ? -1.0f : x);
        const auto v = static_cast<std::int16_t>(c * 32767.0f);
        out.write(reinterpret_cast<const char*>(&v), 2);
    }
    if (!out) throw std::runtime_error("cannot write " + p.string());
}

}  // namespace choreoseg::test
