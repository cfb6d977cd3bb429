// Heap bytes held by containers, counted from their capacities (not their sizes): what a run keeps
// allocated, by component, for the memory report of bench/memory.sh (docs/performance.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace disph {

template <class T>
std::size_t capacity_bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

template <class T>
std::size_t capacity_bytes(const std::vector<std::vector<T>>& vs) {
    std::size_t bytes = capacity_bytes<std::vector<T>>(vs);
    for (const auto& v : vs) bytes += capacity_bytes(v);
    return bytes;
}

template <class... Vectors>
std::size_t capacity_bytes_of(const Vectors&... vs) {
    return (capacity_bytes(vs) + ... + std::size_t{0});
}

struct MemoryItem {
    std::string component;
    std::size_t bytes = 0;
};

using MemoryUsage = std::vector<MemoryItem>;

}  // namespace disph
