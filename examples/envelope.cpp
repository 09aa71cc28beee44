// envelope: the strength envelope of the bonded sediment for one (T, sigma_w). Runs the sibling
// `biaxial` program at several confining pressures, as parallel processes (one OpenMP thread
// each), reads each summary.json, fits Mohr-Coulomb to the peak and to the residual states
// (spec section 9), and writes envelope.json and envelope.svg/.png.
//
// Why processes and not threads: each run is a whole biaxial test with its own output folder and
// log; a crash or a refused input in one run is reported with its confining pressure and exit code
// and does not take the others down.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "common/arguments.hpp"
#include "common/run_main.hpp"
#include "mhbs/io/png.hpp"
#include "mhbs/measure/result_folder.hpp"
#include "mhbs/measure/strength_envelope.hpp"

extern char** environ;

namespace {

using mhbs_examples::arguments;
using mhbs_examples::usage_error;
namespace fs = std::filesystem;

arguments make_arguments() {
    return arguments(
        "envelope",
        "Strength envelope (Mohr-Coulomb, peak and residual) of the MH-bonded specimen for one (T, sigma_w):\n"
        "runs `biaxial` at each confining pressure in parallel processes and fits the failure states.",
        {
            {"confining-list", "P1,P2,..", "effective confining pressures in Pa (default 0.5e6,1e6,2e6)", false},
            {"temperature", "K", "temperature T (passed to biaxial; its default 274)", false},
            {"water-pressure", "Pa", "pore water pressure sigma_w (passed to biaxial; its default 10e6)", false},
            {"particles", "N", "number of discs (passed to biaxial)", false},
            {"strain-rate", "1/s", "axial strain rate (passed to biaxial)", false},
            {"max-strain", "eps", "axial strain at which shearing stops (passed to biaxial)", false},
            {"seed", "n", "specimen seed (passed to biaxial; the same specimen for every pressure)", false},
            {"phase", "paper|signed", "phase-distance policy (passed to biaxial)", false},
            {"jobs", "N", "biaxial runs at a time (default: number of cores); each runs with --threads 1", false},
            {"out", "DIR", "results folder; run k goes to DIR/sigma3_<kPa>kPa (default out/envelope)", false},
            {"biaxial", "PATH", "the biaxial program (default: next to this program)", false},
            {"reuse", "", "do not rerun a pressure whose folder already has summary.json", true},
        });
}

std::vector<double> parse_list(const std::string& s) {
    std::vector<double> out;
    std::size_t from = 0;
    while (from <= s.size()) {
        const std::size_t comma = std::min(s.find(',', from), s.size());
        const std::string token = s.substr(from, comma - from);
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (token.empty() || *end != '\0' || !(v > 0))
            throw usage_error(fmt::format("--confining-list: '{}' is not a positive number (Pa)", token));
        out.push_back(v);
        from = comma + 1;
    }
    std::sort(out.begin(), out.end());
    if (std::adjacent_find(out.begin(), out.end()) != out.end())
        throw usage_error("--confining-list: a pressure is given twice");
    return out;
}

std::string folder_name(double sigma_3) { return fmt::format("sigma3_{:g}kPa", sigma_3 / 1e3); }

fs::path sibling_biaxial(const char* argv0) {
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec || self.empty()) self = fs::absolute(argv0, ec);
    return self.parent_path() / "biaxial";
}

struct run {
    double sigma_3 = 0;
    fs::path folder{}, log{};
    pid_t pid = -1;
    int status = 0;
    bool started = false, done = false, reused = false;
    std::string error{};
};

/// Starts biaxial with stdout and stderr into the run's log file.
void start(run& r, const fs::path& program, const std::vector<std::string>& common) {
    std::vector<std::string> args{program.string()};
    args.insert(args.end(), common.begin(), common.end());
    for (const std::string& a : {std::string("--confining"), fmt::format("{:.17g}", r.sigma_3), std::string("--out"),
                                 r.folder.string(), std::string("--threads"), std::string("1")})
        args.push_back(a);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, r.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    // One OpenMP thread: several runs share the cores.
    std::vector<std::string> env_text;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env_text.emplace_back(*e);
    env_text.emplace_back("OMP_NUM_THREADS=1");
    std::vector<char*> envp;
    for (auto& e : env_text) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int rc = posix_spawn(&r.pid, program.c_str(), &fa, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    r.started = true;
    if (rc != 0) {
        r.done = true;
        r.error = fmt::format("could not start {}: {}", program.string(), std::strerror(rc));
    }
}

std::string describe_exit(int status) {
    if (WIFEXITED(status)) return fmt::format("exit code {}", WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
    return "stopped abnormally";
}

}  // namespace

int main(int argc, char** argv) {
    return mhbs_examples::run_main("envelope", [&] {
        arguments args = make_arguments();
        std::vector<double> pressures;
        std::string out;
        int jobs = 1;
        fs::path program;
        std::vector<std::string> common;
        args.parse(argc, argv);
        if (args.help()) {
            fmt::print("{}", args.usage());
            return 0;
        }
        pressures = parse_list(args.text("confining-list", "0.5e6,1e6,2e6"));
        if (pressures.size() < 2) throw usage_error("--confining-list needs at least two pressures for a fit");
        out = args.text("out", "out/envelope");
        const long long hw = std::max(1u, std::thread::hardware_concurrency());
        jobs = int(args.integer("jobs", hw));
        if (jobs < 1) throw usage_error("--jobs must be at least 1");
        program = args.has("biaxial") ? fs::path(args.text("biaxial", "")) : sibling_biaxial(argv[0]);
        if (!fs::exists(program)) throw usage_error(fmt::format("the biaxial program is not at '{}' (see --biaxial)", program.string()));
        for (const char* name : {"temperature", "water-pressure", "particles", "strain-rate", "max-strain", "seed", "phase"})
            if (args.has(name)) {
                if (std::string(name) != "phase") (void)args.number(name, 0);  // a bad number is a usage error here
                common.push_back(fmt::format("--{}", name));
                common.push_back(args.text(name, ""));
            }
        common.push_back("--quiet");

        fs::create_directories(out);
        std::vector<run> runs;
        for (double p : pressures) {
            run r;
            r.sigma_3 = p;
            r.folder = fs::path(out) / folder_name(p);
            r.log = fs::path(out) / (folder_name(p) + ".log");
            if (args.has("reuse") && fs::exists(r.folder / "summary.json")) r.started = r.done = r.reused = true;
            runs.push_back(std::move(r));
        }
        fmt::print(stderr, "envelope: {} runs of {} ({} at a time){}\n", runs.size(), program.string(), jobs,
                   common.size() > 1 ? fmt::format(", options: {}", fmt::join(common, " ")) : "");
        const auto t0 = std::chrono::steady_clock::now();
        int running = 0;
        std::map<pid_t, std::size_t> by_pid;
        std::size_t next = 0;
        while (true) {
            while (running < jobs && next < runs.size()) {
                run& r = runs[next++];
                if (r.started) continue;
                start(r, program, common);
                if (!r.done) {
                    by_pid[r.pid] = std::size_t(&r - runs.data());
                    ++running;
                    fmt::print(stderr, "  started sigma_3 = {:g} kPa -> {}\n", r.sigma_3 / 1e3, r.folder.string());
                }
            }
            if (running == 0) break;
            int status = 0;
            const pid_t pid = waitpid(-1, &status, 0);
            if (pid < 0) {
                if (errno == EINTR) continue;
                throw std::runtime_error(fmt::format("waitpid failed: {}", std::strerror(errno)));
            }
            auto it = by_pid.find(pid);
            if (it == by_pid.end()) continue;
            run& r = runs[it->second];
            by_pid.erase(it);
            --running;
            r.done = true;
            r.status = status;
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
                r.error = fmt::format("biaxial {} (log: {})", describe_exit(status), r.log.string());
            fmt::print(stderr, "  finished sigma_3 = {:g} kPa after {:.1f} s{}\n", r.sigma_3 / 1e3, s,
                       r.error.empty() ? "" : ": " + r.error);
        }

        std::vector<mhbs::measure::envelope_point> points;
        int failures = 0;
        for (const run& r : runs) {
            if (r.error.empty()) {
                try {
                    const auto s = mhbs::measure::read_biaxial_summary(r.folder.string());
                    if (std::abs(s.confining - r.sigma_3) > 1e-9 * r.sigma_3)
                        throw mhbs::invalid_parameter("summary", fmt::format("'{}' was run at sigma_3 = {} Pa",
                                                                             r.folder.string(), s.confining));
                    points.push_back({s.confining, s.peak_q, s.residual_q, r.folder.string()});
                    continue;
                } catch (const mhbs::invalid_parameter& e) {
                    fmt::print(stderr, "envelope: sigma_3 = {:g} Pa: {}\n", r.sigma_3, e.what());
                }
            } else {
                fmt::print(stderr, "envelope: sigma_3 = {:g} Pa: {}\n", r.sigma_3, r.error);
            }
            ++failures;
        }
        if (points.size() < 2) {
            fmt::print(stderr, "envelope: {} of {} runs succeeded; a fit needs two\n", points.size(), runs.size());
            return 1;
        }
        const auto env = mhbs::measure::fit_strength_envelope(points);
        mhbs::io::json_object inputs;
        for (const char* name : {"temperature", "water-pressure", "particles", "strain-rate", "max-strain", "seed", "phase"})
            if (args.has(name)) inputs.string(name, args.text(name, ""));
        inputs.string("biaxial", program.string()).integer("failed_runs", failures);
        mhbs::measure::envelope_json(env, inputs).save(out + "/envelope.json");
        const auto first = mhbs::measure::read_biaxial_summary(points.front().source);
        const std::string title = fmt::format("Mohr-Coulomb envelope, T = {:g} K, sigma_w = {:g} MPa", first.temperature,
                                              first.water_pressure / 1e6);
        mhbs::measure::write_envelope_chart_svg(env, out + "/envelope.svg", title);
        const bool png = mhbs::io::svg_to_png(out + "/envelope.svg", out + "/envelope.png");

        fmt::print("{:>12} {:>12} {:>12} {:>14} {:>14}\n", "sigma_3 kPa", "peak q kPa", "resid q kPa", "peak s1 kPa",
                   "resid s1 kPa");
        for (const auto& p : env.points)
            fmt::print("{:12.1f} {:12.1f} {:12.1f} {:14.1f} {:14.1f}\n", p.sigma_3 / 1e3, p.peak_q / 1e3, p.residual_q / 1e3,
                       p.peak_sigma_1() / 1e3, p.residual_sigma_1() / 1e3);
        auto line = [](const char* name, const auto& f, const std::string& why) {
            if (f) fmt::print("{:<9} c = {:9.1f} kPa  phi = {:5.1f} deg  R2 = {:.4f}\n", name, f->cohesion / 1e3, f->phi_deg,
                              f->r_squared);
            else fmt::print("{:<9} no fit: {}\n", name, why);
        };
        line("peak", env.peak, env.peak_error);
        line("residual", env.residual, env.residual_error);
        fmt::print("results in {}/ (envelope.json, envelope.svg{})\n", out, png ? ", envelope.png" : "");
        return failures ? 1 : 0;
    });
}
