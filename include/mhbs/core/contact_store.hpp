// Persistent contacts: structure-of-arrays history keyed by the ordered pair (i < j).
//
// Why this shape:
// - The contact list is the neighbour list. Every candidate pair within the search margin has a
//   row; rows out of touch simply produce zero force (and their particle-part history is dropped
//   by the law itself), so all neighbour policies give bit-identical forces.
// - Rows stay sorted by pair. A rebuild merges the old rows into the new candidate list with one
//   linear pass, carrying history across: deterministic, and O(contacts).
// - Forces are computed per row into columns (fully parallel, vectorisable), then gathered per
//   particle through a CSR incidence index built at each rebuild, in a fixed order, so the
//   result does not depend on the number of threads and no atomics are needed.
// - The number of history columns is the law's declaration; a law without rolling resistance
//   has no moment column at all.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/aligned_vector.hpp"
#include "mhbs/core/pair.hpp"

namespace mhbs {

template <class S, std::size_t HistorySize>
class contact_store {
public:
    static constexpr std::size_t history_size = HistorySize;

    aligned_vector<std::uint32_t> i, j;
    std::array<aligned_vector<S>, HistorySize> history;
    // Results of the last force evaluation.
    aligned_vector<S> fn, fs, m;   // contact frame (spec sign convention)
    aligned_vector<S> fx, fy;      // world-frame force on i
    // No torque columns: the moment on a disc, fs r + m on i and fs r - m on j, is formed in the
    // per-particle gather from fs and m, which saves two stores per row in the force loop.

    // CSR incidence: entries of particle p are incidence[offsets[p] .. offsets[p+1]),
    // each encoded as 2 * contact + side (side 0: p is i, side 1: p is j).
    std::vector<std::uint32_t> offsets, incidence;

    [[nodiscard]] std::size_t size() const noexcept { return count_; }

    [[nodiscard]] particle_pair pair(std::size_t c) const noexcept { return {i[c], j[c]}; }
    /// Moment of contact c on its disc i (radius ri) and on its disc j (radius rj).
    [[nodiscard]] S torque_on_i(std::size_t c, S ri) const noexcept { return fs[c] * ri + m[c]; }
    [[nodiscard]] S torque_on_j(std::size_t c, S rj) const noexcept { return fs[c] * rj - m[c]; }

    std::array<S*, HistorySize> history_columns() noexcept {
        std::array<S*, HistorySize> h{};
        for (std::size_t f = 0; f < HistorySize; ++f) h[f] = history[f].data();
        return h;
    }
    std::array<const S*, HistorySize> history_columns() const noexcept {
        std::array<const S*, HistorySize> h{};
        for (std::size_t f = 0; f < HistorySize; ++f) h[f] = history[f].data();
        return h;
    }

    /// Rows, history, the last forces and the incidence index, for checkpoints (core/archive.hpp).
    template <class Ar>
    void serialize(Ar& ar) {
        ar(i)(j)(history)(fn)(fs)(m)(fx)(fy)(offsets)(incidence)(count_);
        if constexpr (Ar::reading) {
            // The force loop runs over padded rows: every column must hold them.
            const std::size_t rows = padded_size<S>(count_);
            bool ok = i.size() >= rows && j.size() >= rows && incidence.size() == 2 * count_;
            for (const auto* col : {&fn, &fs, &m, &fx, &fy}) ok = ok && col->size() >= rows;
            for (const auto& col : history) ok = ok && col.size() >= rows;
            if (!ok) ar.fail("a contact column does not hold the contact count");
            for (std::size_t c = 0; c < count_; ++c)
                if (!(i[c] < j[c])) ar.fail(fmt::format("contact {} is not an ordered pair", c));
            for (std::uint32_t e : incidence)
                if (e >= 2 * count_) ar.fail("an incidence entry points past the contacts");
        }
    }

    /// With the particle count known: pairs and the incidence index fit it (checkpoint reading).
    [[nodiscard]] bool fits(std::size_t particle_count) const noexcept {
        if (offsets.size() != particle_count + 1 || offsets.front() != 0 || offsets.back() != incidence.size()) return false;
        for (std::size_t p = 0; p + 1 < offsets.size(); ++p)
            if (offsets[p] > offsets[p + 1]) return false;
        for (std::size_t c = 0; c < count_; ++c)
            if (j[c] >= particle_count) return false;
        return true;
    }

    /// Replaces the rows by `candidates` (sorted, unique), carrying the history of pairs present
    /// before. Old rows for which keep(row) is true survive even when not a candidate.
    template <class KeepAlive>
    void rebuild(const std::vector<particle_pair>& candidates, std::size_t particle_count, KeepAlive&& keep) {
        const std::size_t old_count = count_;
        std::vector<particle_pair> merged;
        std::vector<std::int64_t> source;  // old row of each merged row, -1 when new
        merged.reserve(candidates.size() + 16);
        source.reserve(candidates.size() + 16);
        std::size_t a = 0, b = 0;
        while (a < candidates.size() || b < old_count) {
            const bool take_new = b >= old_count || (a < candidates.size() && !(pair(b) < candidates[a]));
            if (take_new) {
                const bool same = b < old_count && pair(b) == candidates[a];
                merged.push_back(candidates[a]);
                source.push_back(same ? std::int64_t(b) : -1);
                ++a;
                if (same) ++b;
            } else {
                if (keep(b)) {
                    merged.push_back(pair(b));
                    source.push_back(std::int64_t(b));
                }
                ++b;
            }
        }

        const std::size_t n = merged.size();
        const std::size_t padded = padded_size<S>(n);
        aligned_vector<std::uint32_t> new_i(padded, 0), new_j(padded, 0);
        for (std::size_t c = 0; c < n; ++c) {
            new_i[c] = merged[c].i;
            new_j[c] = merged[c].j;
        }
        for (std::size_t f = 0; f < HistorySize; ++f) {
            aligned_vector<S> column(padded, S(0));
            for (std::size_t c = 0; c < n; ++c)
                if (source[c] >= 0) column[c] = history[f][std::size_t(source[c])];
            history[f].swap(column);
        }
        i.swap(new_i);
        j.swap(new_j);
        count_ = n;
        for (auto* col : {&fn, &fs, &m, &fx, &fy}) col->assign(padded, S(0));
        build_incidence(particle_count);
    }

private:
    std::size_t count_ = 0;

    void build_incidence(std::size_t particle_count) {
        offsets.assign(particle_count + 1, 0);
        for (std::size_t c = 0; c < count_; ++c) {
            ++offsets[i[c] + 1];
            ++offsets[j[c] + 1];
        }
        for (std::size_t p = 0; p < particle_count; ++p) offsets[p + 1] += offsets[p];
        incidence.resize(2 * count_);
        std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
        // Rows are sorted by pair, so each particle's entries come in a fixed order.
        for (std::size_t c = 0; c < count_; ++c) {
            incidence[fill[i[c]]++] = std::uint32_t(2 * c);
            incidence[fill[j[c]]++] = std::uint32_t(2 * c + 1);
        }
    }
};

}  // namespace mhbs
