// A monotone priority queue of vertex indices, Dial's buckets: a key goes to
// bucket floor(key / width), and pop() takes any vertex of the lowest
// non-empty bucket. When every edge weighs at least `width`, a Dijkstra
// with it is exact (a vertex cannot lower another in its own bucket), with
// O(1) pushes, decreases and pops instead of a heap's O(log n). The buckets
// are circular: a key pushed must lie less than bucket_count - 1 widths
// beyond the last popped one. Storage is handed over once (setup); no
// allocation, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "glidepath/assert.hpp"

namespace glidepath {

class BucketQueue {
public:
    // next and prev each hold vertex_capacity entries, heads bucket_count.
    void setup(std::uint32_t* next, std::uint32_t* prev, std::uint32_t* heads, std::size_t vertex_capacity,
               std::size_t bucket_count) {
        next_ = next;
        prev_ = prev;
        heads_ = heads;
        capacity_ = vertex_capacity;
        bucket_count_ = bucket_count;
        size_ = 0;
    }
    std::size_t bucket_count() const { return bucket_count_; }
    // Empties the queue for vertices [0, vertex_count) keyed by keys[] (all
    // at least zero), buckets `width` wide; false (an assert) if it cannot.
    [[nodiscard]] bool reset(const double* keys, std::size_t vertex_count, double width) {
        GLIDEPATH_ASSERT(vertex_count <= capacity_ && bucket_count_ >= 2 && width > 0.0, return false);
        keys_ = keys;
        vertex_count_ = vertex_count;
        width_ = width;
        size_ = 0;
        cursor_ = 0;
        for (std::size_t v = 0; v < vertex_count; ++v) prev_[v] = kNotQueued;
        for (std::size_t b = 0; b < bucket_count_; ++b) heads_[b] = kEnd;
        return true;
    }
    bool empty() const { return size_ == 0; }
    // Inserts a vertex, or moves it after its key decreased; false (an
    // assert) for a vertex outside the reset() range or a key too far ahead.
    [[nodiscard]] bool push_or_decrease(std::uint32_t vertex) {
        GLIDEPATH_ASSERT(vertex < vertex_count_, return false);
        const double bucket = keys_[vertex] / width_;
        GLIDEPATH_ASSERT(bucket >= static_cast<double>(cursor_) - 1.0 &&
                             bucket < static_cast<double>(cursor_ + bucket_count_ - 1),
                         return false);
        const std::uint64_t absolute = bucket < static_cast<double>(cursor_) ? cursor_ : static_cast<std::uint64_t>(bucket);
        if (prev_[vertex] != kNotQueued) unlink(vertex);
        else ++size_;
        const std::uint32_t b = static_cast<std::uint32_t>(absolute % bucket_count_);
        next_[vertex] = heads_[b];
        if (heads_[b] != kEnd) prev_[heads_[b]] = vertex;
        prev_[vertex] = kHeadMark | b;
        heads_[b] = vertex;
        return true;
    }
    // Removes and returns a vertex of the lowest non-empty bucket; call only
    // when not empty().
    std::uint32_t pop() {
        while (heads_[cursor_ % bucket_count_] == kEnd) ++cursor_;
        const std::uint32_t vertex = heads_[cursor_ % bucket_count_];
        unlink(vertex);
        prev_[vertex] = kNotQueued;
        --size_;
        return vertex;
    }

private:
    static constexpr std::uint32_t kNotQueued = 0xFFFFFFFFu;
    static constexpr std::uint32_t kEnd = 0xFFFFFFFFu;
    static constexpr std::uint32_t kHeadMark = 0x80000000u;  // prev of a bucket's head: the mark and the bucket

    void unlink(std::uint32_t vertex) {
        const std::uint32_t before = prev_[vertex], after = next_[vertex];
        if (before & kHeadMark) {
            heads_[before & ~kHeadMark] = after;
        } else {
            next_[before] = after;
        }
        if (after != kEnd) prev_[after] = before;
    }

    std::uint32_t* next_ = nullptr;
    std::uint32_t* prev_ = nullptr;
    std::uint32_t* heads_ = nullptr;
    const double* keys_ = nullptr;
    std::size_t capacity_ = 0, bucket_count_ = 0, vertex_count_ = 0, size_ = 0;
    double width_ = 1.0;
    std::uint64_t cursor_ = 0;  // the lowest bucket that may hold a vertex (absolute)
};

}  // namespace glidepath
