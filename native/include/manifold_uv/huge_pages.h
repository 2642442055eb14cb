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

/// Call first thing in main(). Also keeps freed memory in the heap for the next stage
/// instead of handing it back to the kernel.
inline void use_huge_pages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!std::getenv("MANIFOLD_UV_NO_HUGE_PAGES") && !(tunables && std::strstr(tunables, "hugetlb"))) {
    std::string value = "glibc.malloc.hugetlb=1";
    if (tunables && *tunables) value = std::string(tunables) + ":" + value;
    setenv("GLIBC_TUNABLES", value.c_str(), 1);
    execv("/proc/self/exe", argv);  // returns only on failure: carry on without
    unsetenv("GLIBC_TUNABLES");
  }
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace manifold_uv
