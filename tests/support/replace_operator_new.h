#pragma once
// Replaces the global operator new/delete of a test executable so that the test can count allocations
// (the real-time tick must make none). Include it in exactly one file of the executable; that file then
// defines, in its anonymous namespace, the two functions declared below. rawAllocate() is the allocation
// itself, for allocate() to call once it has counted.

#include <cstddef>
#include <cstdlib>
#include <new>

namespace reachstim::testing {

// Any thread. malloc for the default alignment, aligned_alloc (size rounded up) for over-aligned types.
inline void* rawAllocate(std::size_t size, std::size_t alignment) {
  return alignment <= alignof(std::max_align_t)
             ? std::malloc(size == 0 ? 1 : size)
             : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
}

}  // namespace reachstim::testing

namespace {
// Defined by the including test. alignment 0: the default; nullptr on failure.
void* allocate(std::size_t size, std::size_t alignment);
void release(void* p) noexcept;
}  // namespace

// clang-format off
void* operator new(std::size_t n) { if (void* p = allocate(n, 0)) return p; throw std::bad_alloc(); }
void* operator new[](std::size_t n) { if (void* p = allocate(n, 0)) return p; throw std::bad_alloc(); }
void* operator new(std::size_t n, std::align_val_t a) { if (void* p = allocate(n, std::size_t(a))) return p; throw std::bad_alloc(); }
void* operator new[](std::size_t n, std::align_val_t a) { if (void* p = allocate(n, std::size_t(a))) return p; throw std::bad_alloc(); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
// clang-format on
