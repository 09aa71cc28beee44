// Cache-line aligned storage for the structure-of-arrays columns.
//
// Every column starts on a 64-byte boundary and is padded to a whole number of cache lines, so a
// vectorised loop over a column never splits a load across lines and can run its last iteration
// on the padding instead of a scalar remainder.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace mhbs {

inline constexpr std::size_t column_alignment = 64;

template <class T>
struct aligned_allocator {
    using value_type = T;
    aligned_allocator() noexcept = default;
    template <class U>
    aligned_allocator(const aligned_allocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{column_alignment}));
    }
    void deallocate(T* p, std::size_t) noexcept {
        ::operator delete(p, std::align_val_t{column_alignment});
    }
    template <class U>
    bool operator==(const aligned_allocator<U>&) const noexcept { return true; }
};

template <class T>
using aligned_vector = std::vector<T, aligned_allocator<T>>;

/// Number of elements rounded up to whole cache lines.
template <class T>
constexpr std::size_t padded_size(std::size_t n) noexcept {
    constexpr std::size_t per_line = column_alignment / sizeof(T) > 0 ? column_alignment / sizeof(T) : 1;
    return (n + per_line - 1) / per_line * per_line;
}

}  // namespace mhbs
