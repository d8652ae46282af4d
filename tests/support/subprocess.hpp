// Running the real fsq binary from a test: arguments without a shell, standard output and error
// to files, and the child's exit status and peak resident memory (getrusage of the child).
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern char** environ;

namespace fsq_test {

/// A path in the test's temporary folder, unique to this process (ctest runs tests in parallel).
inline std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/fsq_" + std::to_string(getpid()) + "_" + name;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// Starts FSQ_BINARY with `args`, standard output to `out`, error to `err`; `env` entries
/// ("NAME=value") are set in its environment.
inline pid_t spawn_fsq(const std::vector<std::string>& args, const std::string& out,
                       const std::string& err, const std::vector<std::string>& env = {}) {
  std::vector<std::string> all{FSQ_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text(env);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  for (char** e = environ; *e != nullptr; ++e) {  // less the variables overridden
    const std::string entry = *e;
    bool overridden = false;
    for (const auto& o : env)
      overridden = overridden || entry.starts_with(o.substr(0, o.find('=') + 1));
    if (!overridden) envp.push_back(*e);
  }
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, FSQ_BINARY, &actions, nullptr, argv.data(), envp.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

struct Exit {
  bool exited = false;  ///< ended by exit(), not by a signal
  int code = -1;        ///< the exit code, or the signal
  long max_rss_kb = 0;  ///< peak resident set of the child (ru_maxrss, KiB)
};

inline Exit wait_fsq(pid_t pid) {
  int status = 0;
  rusage usage{};
  Exit e;
  if (pid <= 0 || wait4(pid, &status, 0, &usage) != pid) return e;
  e.exited = WIFEXITED(status);
  e.code = e.exited ? WEXITSTATUS(status) : WTERMSIG(status);
  e.max_rss_kb = usage.ru_maxrss;
  return e;
}

struct Run {
  Exit exit;
  std::string out, err;
};

/// Runs FSQ_BINARY with `args` to completion.
inline Run run_fsq_args(const std::vector<std::string>& args, const std::string& name,
                        const std::vector<std::string>& env = {}) {
  const std::string out = temp_path(name + ".out"), err = temp_path(name + ".err");
  Run r{wait_fsq(spawn_fsq(args, out, err, env)), {}, {}};
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

}  // namespace fsq_test
