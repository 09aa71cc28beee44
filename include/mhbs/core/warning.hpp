// One-time warnings of mhbs.
//
// Some inputs are legal but deserve a note (e.g. the paper's phase policy used beyond its own
// equilibrium line). Such a note must not flood a log when a scene is rebuilt in a loop, so each
// warning carries a key and is emitted at most once per process. Output goes to a sink that
// defaults to stderr; tests and embedding programs replace it (`scoped_warning_sink`).
#pragma once

#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

namespace mhbs {

/// Receives the text of a warning (no trailing newline).
using warning_sink = std::function<void(std::string_view)>;

namespace detail {

struct warning_state {
    std::mutex mutex;
    warning_sink sink;  // empty: stderr
    std::set<std::string, std::less<>> fired;
};

inline warning_state& warnings() {
    static warning_state state;
    return state;
}

inline void emit_locked(warning_state& s, std::string_view message) {
    if (s.sink)
        s.sink(message);
    else
        fmt::print(stderr, "mhbs warning: {}\n", message);
}

}  // namespace detail

/// Replaces the sink; an empty sink restores stderr. Returns the previous sink.
inline warning_sink set_warning_sink(warning_sink sink) {
    auto& s = detail::warnings();
    std::lock_guard lock(s.mutex);
    return std::exchange(s.sink, std::move(sink));
}

/// Emits `message` unless a warning with the same key was emitted before. True if emitted.
inline bool warn_once(std::string_view key, std::string_view message) {
    auto& s = detail::warnings();
    std::lock_guard lock(s.mutex);
    if (!s.fired.emplace(key).second) return false;
    detail::emit_locked(s, message);
    return true;
}

/// Forgets which warnings were emitted, so they fire again (for tests).
inline void reset_warnings() {
    auto& s = detail::warnings();
    std::lock_guard lock(s.mutex);
    s.fired.clear();
}

/// Installs a sink for the lifetime of the guard, then restores the previous one.
class scoped_warning_sink {
public:
    explicit scoped_warning_sink(warning_sink sink) : previous_(set_warning_sink(std::move(sink))) {}
    ~scoped_warning_sink() { set_warning_sink(std::move(previous_)); }
    scoped_warning_sink(const scoped_warning_sink&) = delete;
    scoped_warning_sink& operator=(const scoped_warning_sink&) = delete;

private:
    warning_sink previous_;
};

}  // namespace mhbs
