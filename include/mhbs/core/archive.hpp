// Binary archives for checkpoints: one `serialize(Ar&)` member per type lists its fields once, and
// the same function writes (archive_writer) and reads (archive_reader) them, so save and load can
// never disagree on the order. Values are stored as their bytes (the build that wrote a checkpoint
// reads it back bit for bit); the reader checks every length against what is left, so a damaged or
// hostile file ends in an error naming the checkpoint, never in a crash or a huge allocation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs {

/// FNV-1a, 64 bits: the checksum of a checkpoint's body.
[[nodiscard]] inline std::uint64_t fnv1a64(std::string_view bytes) noexcept {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char b : bytes) {
        h ^= b;
        h *= 1099511628211ull;
    }
    return h;
}

namespace detail {
template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};
template <class T>
struct is_array : std::false_type {};
template <class T, std::size_t N>
struct is_array<std::array<T, N>> : std::true_type {};
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_pair : std::false_type {};
template <class A, class B>
struct is_pair<std::pair<A, B>> : std::true_type {};
}  // namespace detail

class archive_writer {
public:
    static constexpr bool reading = false;

    template <class T>
    archive_writer& operator()(const T& v) {
        using U = std::remove_cv_t<T>;
        if constexpr (std::is_same_v<U, std::string>) {
            (*this)(std::uint64_t(v.size()));
            bytes_.append(v);
        } else if constexpr (detail::is_vector<U>::value) {
            (*this)(std::uint64_t(v.size()));
            if constexpr (std::is_trivially_copyable_v<typename U::value_type> &&
                          !std::is_same_v<typename U::value_type, bool>)
                raw(v.data(), v.size() * sizeof(typename U::value_type));
            else
                for (const auto& e : v) (*this)(e);
        } else if constexpr (detail::is_optional<U>::value) {
            (*this)(std::uint8_t(v.has_value()));
            if (v) (*this)(*v);
        } else if constexpr (detail::is_pair<U>::value) {
            (*this)(v.first);
            (*this)(v.second);
        } else if constexpr (requires(U& u) { u.serialize(*this); }) {
            const_cast<U&>(v).serialize(*this);  // the writer only reads the fields
        } else if constexpr (detail::is_array<U>::value && !std::is_trivially_copyable_v<U>) {
            for (const auto& e : v) (*this)(e);
        } else {
            static_assert(std::is_trivially_copyable_v<U>, "archive: give this type a serialize(Ar&) member");
            raw(&v, sizeof(U));
        }
        return *this;
    }

    [[nodiscard]] const std::string& bytes() const noexcept { return bytes_; }

private:
    std::string bytes_;
    void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
};

class archive_reader {
public:
    static constexpr bool reading = true;

    /// `what` names the source in errors (e.g. the checkpoint's path).
    archive_reader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

    template <class T>
    archive_reader& operator()(T& v) {
        using U = std::remove_cv_t<T>;
        if constexpr (std::is_same_v<U, std::string>) {
            const auto n = length(1);
            v.assign(bytes_.data() + at_, n);
            at_ += n;
        } else if constexpr (detail::is_vector<U>::value) {
            using E = typename U::value_type;
            if constexpr (std::is_trivially_copyable_v<E> && !std::is_same_v<E, bool>) {
                const auto n = length(sizeof(E));
                v.resize(n);
                if (n) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(E));
                at_ += n * sizeof(E);
            } else {
                const auto n = length(1);  // each element takes at least one byte
                v.clear();
                v.resize(n);
                for (auto& e : v) (*this)(e);
            }
        } else if constexpr (std::is_same_v<U, bool>) {
            // Any byte but 0 or 1 is no bool: reading it as one is undefined (found by fuzzing).
            std::uint8_t b = 0;
            (*this)(b);
            if (b > 1) fail(fmt::format("a flag holds {}, neither 0 nor 1", int(b)));
            v = b == 1;
        } else if constexpr (detail::is_optional<U>::value) {
            std::uint8_t present = 0;
            (*this)(present);
            if (present > 1) fail("an optional's flag is neither 0 nor 1");
            if (present) {
                typename U::value_type value{};
                (*this)(value);
                v = std::move(value);
            } else {
                v.reset();
            }
        } else if constexpr (detail::is_pair<U>::value) {
            (*this)(v.first);
            (*this)(v.second);
        } else if constexpr (requires(U& u) { u.serialize(*this); }) {
            v.serialize(*this);
        } else if constexpr (detail::is_array<U>::value && !std::is_trivially_copyable_v<U>) {
            for (auto& e : v) (*this)(e);
        } else {
            static_assert(std::is_trivially_copyable_v<U>, "archive: give this type a serialize(Ar&) member");
            need(sizeof(U));
            std::memcpy(&v, bytes_.data() + at_, sizeof(U));
            at_ += sizeof(U);
        }
        return *this;
    }

    [[nodiscard]] bool done() const noexcept { return at_ == bytes_.size(); }
    [[nodiscard]] std::size_t position() const noexcept { return at_; }
    [[noreturn]] void fail(const std::string& why) const {
        throw invalid_parameter(what_, fmt::format("is damaged or not a checkpoint of this build: {} (at byte {})", why, at_));
    }

private:
    std::string_view bytes_;
    std::string what_;
    std::size_t at_ = 0;

    void need(std::size_t n) const {
        if (n > bytes_.size() - at_) fail(fmt::format("{} bytes needed, {} left", n, bytes_.size() - at_));
    }
    /// A stored element count, checked against the bytes left (each element at least `unit` bytes).
    std::size_t length(std::size_t unit) {
        std::uint64_t n = 0;
        (*this)(n);
        if (n > (bytes_.size() - at_) / unit) fail(fmt::format("a count of {} exceeds the {} bytes left", n, bytes_.size() - at_));
        return std::size_t(n);
    }
};

}  // namespace mhbs
