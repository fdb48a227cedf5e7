#pragma once
// Counts the heap allocations of the test binary (alloc_counter.cpp replaces the global
// operator new), for the "no allocation in a warm solve" tests.

namespace landsite::test {

/// Allocations made through operator new since the program started.
long allocation_count() noexcept;

}  // namespace landsite::test
