// The process pool of adem sweep and adem figure (sweep_runner.hpp).
#include "workflow/sweep_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"

extern char** environ;

namespace adem::workflow {

namespace fs = std::filesystem;

namespace {
// The launcher's rank and size, if any (mpirun sets these for every process it starts).
}  // namespace

Rank launcher_rank() {
  auto read = [](const char* r, const char* s) -> std::optional<Rank> {
    const char* a = std::getenv(r);
    const char* b = std::getenv(s);
    if (!a || !b) return std::nullopt;
    Rank k{std::atoi(a), std::atoi(b)};
    if (k.size < 1 || k.rank < 0 || k.rank >= k.size) return std::nullopt;
    return k;
  };
  if (auto k = read("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE")) return *k;
  if (auto k = read("PMI_RANK", "PMI_SIZE")) return *k;
  return {};
}

namespace {

// The cases run the very binary of the sweep: spawning /proc/self/exe (resolved in the child, which shares the
// parent's executable until its exec) works even when the file on disk has been rebuilt or deleted meanwhile, so
// one sweep never mixes two builds. The readable path is only the child's argv[0] and the name in messages.
const char* const self_exe = "/proc/self/exe";

fs::path self_executable() {
  std::error_code ec;
  std::string p = fs::read_symlink(self_exe, ec).string();
  if (ec) throw std::runtime_error("cannot locate the adem executable (/proc/self/exe)");
  const std::string deleted = " (deleted)";
  if (p.size() > deleted.size() && p.ends_with(deleted)) p.resize(p.size() - deleted.size());
  return p;
}

// Starts `adem deposit` for one case with its output in the case folder's deposit.log.
pid_t start_case(const fs::path& exe, const SweepCase& c, const fs::path& out) {
  const fs::path dir = case_dir(out, c.index);
  fs::create_directories(dir);
  io::write_text_atomically(dir / "case.toml", scene::to_toml(c.config));
  std::vector<std::string> args{exe.string(), "deposit", "--config", (dir / "case.toml").string(),
                                "--out",      dir.string(), "--quiet"};
  if (fs::exists(dir / "checkpoint.bin")) args.push_back("--resume");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (dir / "deposit.log").string();
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self_exe, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + exe.string() + " for case " + std::to_string(c.index));
  return pid;
}

std::string last_line(const fs::path& f) {
  std::ifstream in(f);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

void report_case(const SweepCase& c, const fs::path& out, const std::string& prefix, int done,
                 int total) {
  std::ifstream in(case_dir(out, c.index) / "summary.json");
  nlohmann::json s;
  in >> s;
  std::printf("%s[%d/%d] case %s%s%s seed %lld: phi %.4f  Z %.3f  Ad %.3g  %.1f s%s\n", prefix.c_str(), done, total,
              case_folder(c.index).c_str(), c.label.empty() ? "" : " ", c.label.c_str(),
              static_cast<long long>(c.seed), s.value("volume_fraction", 0.0), s.value("coordination_number", 0.0),
              s.value("adhesion_parameter", 0.0), s.value("wall_time_s", 0.0),
              s.value("converged", true) ? "" : "  NOT at rest (time limit)");
  std::fflush(stdout);
}

}  // namespace

void print_table(const SweepPlan& plan, const fs::path& out) {
  const auto rows = merge_rows(plan, out, nullptr);
  std::printf("%-5s %-8s %5s", "case", "label", "seed");
  for (const auto& k : plan.varied_keys) std::printf(" %24s", k.c_str());
  std::printf(" %9s %7s %6s %8s\n", "Ad", "phi", "Z", "wall s");
  for (const auto& r : rows) {
    std::printf("%-5s %-8s %5lld", case_folder(r["index"].get<int>()).c_str(),
                r["label"].get<std::string>().c_str(), static_cast<long long>(r["seed"].get<std::int64_t>()));
    for (const auto& k : plan.varied_keys) std::printf(" %24s", r[k].get<std::string>().c_str());
    // A case stopped before anything landed has no packing: its φ and Z are null in the merged row (shown as nan).
    auto number = [&](const char* k) {
      return r.contains(k) && r[k].is_number() ? r[k].get<double>() : std::numeric_limits<double>::quiet_NaN();
    };
    std::printf(" %9.3g %7.4f %6.3f %8.1f\n", number("adhesion_parameter"), number("volume_fraction"),
                number("coordination_number"), number("wall_time_s"));
  }
}

CaseRun run_cases(const SweepPlan& plan, const std::vector<const SweepCase*>& cases,
                  const fs::path& out, int jobs, const std::string& prefix, bool announce, const CostRecord* costs) {
  CaseRun r;
  std::vector<const SweepCase*> todo;
  for (const auto* c : cases) {
    if (case_finished(out, *c)) {
      ++r.finished_before;
      if (!case_at_rest(out, c->index)) r.not_at_rest.push_back(c->index);
    } else {
      todo.push_back(c);
    }
  }
  if (announce)
    std::printf("%splan %s: %zu cases, %zu here, %d already finished, %zu to run on %d job%s\n", prefix.c_str(),
                plan.name.c_str(), plan.cases.size(), cases.size(), r.finished_before, todo.size(), jobs,
                jobs == 1 ? "" : "s");
  if (announce && costs != nullptr && !todo.empty()) {
    const Estimate e = estimate(todo, *costs, jobs);
    if (worth_saying(e))
      std::printf("%s  %s\n", prefix.c_str(), describe(e, jobs).c_str());
  }
  std::fflush(stdout);
  const fs::path exe = self_executable();
  using clock = std::chrono::steady_clock;
  std::map<pid_t, const SweepCase*> running;
  std::map<pid_t, clock::time_point> started;
  std::size_t next = 0;
  int done = 0;
  // A line for every case that ends, and while none ends for a minute, one naming the running cases and how long
  // they have run (a case of the random-close corner takes half an hour; a log should not fall silent).
  constexpr double quiet_report_s = 60.0;
  clock::time_point last_report = clock::now();
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const auto* c = todo[next++];
      const pid_t child = start_case(exe, *c, out);
      running[child] = c;
      started[child] = clock::now();
    }
    int status = 0;
    pid_t pid = 0;
    while ((pid = ::waitpid(-1, &status, WNOHANG)) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // a case that ends is seen within 50 ms
      const auto now = clock::now();
      if (std::chrono::duration<double>(now - last_report).count() < quiet_report_s) continue;
      std::string list;
      for (const auto& [p, c] : running)
        list += (list.empty() ? " " : ", ") + std::string("case ") + case_folder(c->index) + " (" +
                std::to_string(static_cast<long long>(std::chrono::duration<double>(now - started[p]).count() / 60.0)) +
                " min)";
      std::printf("%s  running:%s; %d of %zu done\n", prefix.c_str(), list.c_str(), done, todo.size());
      std::fflush(stdout);
      last_report = now;
    }
    if (pid < 0) throw std::runtime_error("waitpid failed while running the sweep");
    last_report = clock::now();
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto* c = it->second;
    running.erase(it);
    ++done;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if ((code == 0 || code == exit_incomplete) && case_finished(out, c->index)) {
      report_case(*c, out, prefix, done, static_cast<int>(todo.size()));
      if (code == exit_incomplete) r.not_at_rest.push_back(c->index);
    } else {
      r.failed.push_back(c->index);
      const fs::path log = case_dir(out, c->index) / "deposit.log";
      std::fprintf(stderr, "%scase %s failed: %s (log: %s)\n", prefix.c_str(), case_folder(c->index).c_str(),
                   last_line(log).c_str(), log.c_str());
    }
  }

  r.ran = done;
  return r;
}

}  // namespace adem::workflow
