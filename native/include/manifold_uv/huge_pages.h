#pragma once
/// \file For the command-line tool and the benchmarks: page faults on fresh memory cost more
/// than the algorithms on a virtual machine (a third of a 400k-face map, measured with perf).
/// glibc backs its heap with transparent huge pages only when its tunable is set before the
/// process starts, so a program restarts itself once with it. Results do not change, only
/// the speed. MANIFOLD_UV_NO_HUGE_PAGES=1 turns this off.
#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace manifold_uv {

/// The heap policy alone (use_huge_pages calls it): every block from the one heap, none
/// mapped on its own (glibc maps blocks over 32 MB and unmaps them on free, so each large
/// array of the next stage was fresh zeroed pages again), and freed memory kept for the
/// next stage instead of handed back to the kernel. MANIFOLD_UV_MALLOC_DEFAULTS=1 leaves
/// glibc's defaults. Results do not change, only where blocks lie.
inline void keep_heap() {
  if (std::getenv("MANIFOLD_UV_MALLOC_DEFAULTS")) return;
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);  // fewer, larger heap extensions; untouched pad costs nothing
}

/// Call first thing in main(): restarts once with glibc's huge-page tunable, then keep_heap().
inline void use_huge_pages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!std::getenv("MANIFOLD_UV_NO_HUGE_PAGES") && !(tunables && std::strstr(tunables, "hugetlb"))) {
    std::string value = "glibc.malloc.hugetlb=1";
    if (tunables && *tunables) value = std::string(tunables) + ":" + value;
    setenv("GLIBC_TUNABLES", value.c_str(), 1);
    execv("/proc/self/exe", argv);  // returns only on failure: carry on without
    unsetenv("GLIBC_TUNABLES");
  }
  keep_heap();
}

}  // namespace manifold_uv
