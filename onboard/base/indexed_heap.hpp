// A binary min-heap of vertex indices keyed by a caller-owned array, with a
// position per vertex so that decrease-key is O(log n). Storage is handed
// over once (setup); no allocation, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "glidepath/assert.hpp"

namespace glidepath {

class IndexedHeap {
public:
    static constexpr std::uint32_t kNotInHeap = 0xFFFFFFFFu;

    // heap_storage and positions each hold `capacity` entries; keys is read
    // through the pointer given to reset().
    void setup(std::uint32_t* heap_storage, std::uint32_t* positions, std::size_t capacity) {
        heap_ = heap_storage;
        positions_ = positions;
        capacity_ = capacity;
        size_ = 0;
    }
    // Empties the heap for vertices [0, vertex_count) keyed by keys[];
    // false (an assert) if vertex_count exceeds the capacity.
    [[nodiscard]] bool reset(const double* keys, std::size_t vertex_count) {
        GLIDEPATH_ASSERT(vertex_count <= capacity_, return false);
        vertex_count_ = vertex_count;
        keys_ = keys;
        size_ = 0;
        for (std::size_t v = 0; v < vertex_count; ++v) positions_[v] = kNotInHeap;
        return true;
    }
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    bool contains(std::uint32_t vertex) const { return positions_[vertex] != kNotInHeap; }
    std::uint32_t top() const { return heap_[0]; }

    // Inserts a vertex, or restores heap order after its key decreased;
    // false (an assert) for a vertex outside the reset() range.
    [[nodiscard]] bool push_or_decrease(std::uint32_t vertex) {
        GLIDEPATH_ASSERT(vertex < vertex_count_, return false);
        std::size_t position = positions_[vertex];
        if (position == kNotInHeap) {
            position = size_++;
            heap_[position] = vertex;
            positions_[vertex] = static_cast<std::uint32_t>(position);
        }
        sift_up(position);
        return true;
    }
    // Removes and returns the vertex with the smallest key.
    std::uint32_t pop() {
        const std::uint32_t top_vertex = heap_[0];
        positions_[top_vertex] = kNotInHeap;
        --size_;
        if (size_ > 0) {
            heap_[0] = heap_[size_];
            positions_[heap_[0]] = 0;
            sift_down(0);
        }
        return top_vertex;
    }

private:
    void place(std::size_t position, std::uint32_t vertex) {
        heap_[position] = vertex;
        positions_[vertex] = static_cast<std::uint32_t>(position);
    }
    void sift_up(std::size_t position) {
        const std::uint32_t vertex = heap_[position];
        const double key = keys_[vertex];
        while (position > 0) {
            const std::size_t parent = (position - 1) / 2;
            if (!(key < keys_[heap_[parent]])) break;
            place(position, heap_[parent]);
            position = parent;
        }
        place(position, vertex);
    }
    void sift_down(std::size_t position) {
        const std::uint32_t vertex = heap_[position];
        const double key = keys_[vertex];
        for (;;) {
            std::size_t child = 2 * position + 1;
            if (child >= size_) break;
            if (child + 1 < size_ && keys_[heap_[child + 1]] < keys_[heap_[child]]) ++child;
            if (!(keys_[heap_[child]] < key)) break;
            place(position, heap_[child]);
            position = child;
        }
        place(position, vertex);
    }

    std::size_t vertex_count_ = 0;
    std::uint32_t* heap_ = nullptr;
    std::uint32_t* positions_ = nullptr;
    const double* keys_ = nullptr;
    std::size_t capacity_ = 0;
    std::size_t size_ = 0;
};

}  // namespace glidepath
